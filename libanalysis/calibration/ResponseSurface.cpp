// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/ResponseSurface.h"

#include <algorithm>
#include <cmath>

#include "libanalysis/calibration/Objective.h"

namespace powdertwin::calibration {

ResponseSurface ResponseSurface::fit(const CalibrationProblem& p, const std::vector<Trial>& trials,
                                     const ParameterScale& scale) {
  ResponseSurface s;
  std::vector<std::vector<double>> us;
  std::vector<const Trial*> ok;
  for (const auto& t : trials)
    if (!t.failed) {
      ok.push_back(&t);
      us.push_back(scale.toUnit(t.x));
    }
  const std::vector<double> weights(ok.size(), 1.0);
  for (std::size_t c = 0; c < p.conditions.size(); ++c) {
    const auto& obs = p.conditions[c]->observations();
    s.models_.emplace_back();
    s.simNoise_.emplace_back();
    for (std::size_t o = 0; o < obs.size(); ++o) {
      std::vector<double> y;
      double noise = 0.0;
      for (const Trial* t : ok) {
        double v = t->values[c][o];
        if (!std::isfinite(v)) v = obs[o].distance ? 10.0 * obs[o].noise : obs[o].measured + 10.0 * obs[o].noise;
        y.push_back(obs[o].distance ? v * v : v);
        noise += t->noise.empty() || t->noise[c].size() <= o ? 0.0 : t->noise[c][o];
      }
      s.models_.back().push_back(QuadraticModel::fit(us, y, weights));
      s.simNoise_.back().push_back(ok.empty() ? 0.0 : noise / static_cast<double>(ok.size()));
    }
  }
  return s;
}

std::vector<double> ResponseSurface::residuals(const CalibrationProblem& p, const std::vector<double>& u) const {
  std::vector<double> r;
  if (!p.noise.empty()) {
    for (std::size_t c = 0; c < p.conditions.size(); ++c) {
      const auto& obs = p.conditions[c]->observations();
      std::vector<double> v(obs.size());
      for (std::size_t o = 0; o < obs.size(); ++o) {
        v[o] = models_[c][o].value(u);
        if (obs[o].distance) v[o] = std::sqrt(std::max(0.0, v[o]));
      }
      const auto rc = conditionResiduals(p, c, v, simNoise_[c]);
      r.insert(r.end(), rc.begin(), rc.end());
    }
    return r;
  }
  for (std::size_t c = 0; c < p.conditions.size(); ++c) {
    const auto& obs = p.conditions[c]->observations();
    for (std::size_t o = 0; o < obs.size(); ++o) {
      const double sw = std::sqrt(groupWeight(p.weights, obs[o].group));
      const double v = models_[c][o].value(u);
      if (obs[o].distance) {
        r.push_back(sw * std::sqrt(std::max(0.0, v)) / obs[o].noise);
      } else {
        const double s = std::sqrt(obs[o].noise * obs[o].noise + simNoise_[c][o] * simNoise_[c][o]);
        r.push_back(sw * (v - obs[o].measured) / s);
      }
    }
  }
  return r;
}

double ResponseSurface::objective(const CalibrationProblem& p, const std::vector<double>& u) const {
  double j = 0.0;
  for (double r : residuals(p, u)) j += r * r;
  return j;
}

}  // namespace powdertwin::calibration
