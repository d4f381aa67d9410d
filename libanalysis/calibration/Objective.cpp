// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/Objective.h"

#include <cmath>

namespace powdertwin::calibration {

double groupWeight(const std::map<std::string, double>& weights, const std::string& group) {
  const auto w = weights.find(group);
  return w == weights.end() ? 1.0 : w->second;
}

double objectiveOf(const CalibrationProblem& p, const std::vector<std::vector<double>>& values,
                   const std::vector<std::vector<double>>& noise, std::map<std::string, double>* parts) {
  double total = 0.0;
  if (parts) parts->clear();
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
