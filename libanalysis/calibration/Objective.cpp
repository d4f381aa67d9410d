// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/Objective.h"

#include <cmath>

namespace powdertwin::calibration {

double groupWeight(const std::map<std::string, double>& weights, const std::string& group) {
  const auto w = weights.find(group);
  return w == weights.end() ? 1.0 : w->second;
}

std::vector<double> conditionResiduals(const CalibrationProblem& p, std::size_t c, const std::vector<double>& values,
                                       const std::vector<double>& simNoise) {
  const auto& obs = p.conditions[c]->observations();
  const ConditionNoise* model = c < p.noise.size() ? &p.noise[c] : nullptr;
  std::vector<double> r(obs.size());
  for (std::size_t o = 0; o < obs.size(); ++o) {
    const double v = values[o];
    const double sw = std::sqrt(groupWeight(p.weights, obs[o].group));
    const double extra = model && o < model->extra().size() ? model->extra()[o] : 0.0;
    if (!std::isfinite(v)) {
      r[o] = sw * 10.0;  // nothing to measure (no bed, no surface): as bad as ten noise units
    } else if (obs[o].distance) {
      r[o] = sw * v / std::sqrt(obs[o].noise * obs[o].noise + extra * extra);
    } else {
      const double sim = simNoise.size() > o ? simNoise[o] : 0.0;
      r[o] = sw * (v - obs[o].measured) / std::sqrt(obs[o].noise * obs[o].noise + sim * sim + extra * extra);
    }
  }
  if (model) model->whiten(r);
  return r;
}

double objectiveOf(const CalibrationProblem& p, const std::vector<std::vector<double>>& values,
                   const std::vector<std::vector<double>>& noise, std::map<std::string, double>* parts) {
  double total = 0.0;
  if (parts) parts->clear();
  if (!p.noise.empty()) {
    for (std::size_t c = 0; c < p.conditions.size(); ++c) {
      const auto r = conditionResiduals(p, c, values[c], noise.empty() ? std::vector<double>{} : noise[c]);
      const auto& obs = p.conditions[c]->observations();
      for (std::size_t o = 0; o < r.size(); ++o) {
        total += r[o] * r[o];
        if (parts) (*parts)[obs[o].group] += r[o] * r[o];
      }
    }
    return total;
  }
  for (std::size_t c = 0; c < p.conditions.size(); ++c) {
    const auto& obs = p.conditions[c]->observations();
    for (std::size_t o = 0; o < obs.size(); ++o) {
      const double v = values[c][o];
      const double weight = groupWeight(p.weights, obs[o].group);
      double r2;
      if (!std::isfinite(v)) {
        r2 = 100.0;  // nothing to measure (no bed, no surface): as bad as ten noise units
      } else if (obs[o].distance) {
        r2 = (v / obs[o].noise) * (v / obs[o].noise);
      } else {
        const double sim = noise.empty() ? 0.0 : noise[c][o];
        const double s2 = obs[o].noise * obs[o].noise + sim * sim;
        r2 = (v - obs[o].measured) * (v - obs[o].measured) / s2;
      }
      total += weight * r2;
      if (parts) (*parts)[obs[o].group] += weight * r2;
    }
  }
  return total;
}

}  // namespace powdertwin::calibration
