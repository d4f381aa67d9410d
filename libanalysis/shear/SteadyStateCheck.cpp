// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/SteadyStateCheck.h"

#include <algorithm>

#include "libanalysis/common/Median.h"

namespace powdertwin::shear {

using stats::median;


SteadyStateCheck checkSteadyState(const std::vector<double>& time, const std::vector<double>& tau, std::size_t begin,
                                  std::size_t end, double sensorNoise, double tolerance) {
  SteadyStateCheck c;
  if (end > tau.size() || end < begin + 3) return c;  // too few samples to see a trend
  const std::size_t n = end - begin;
  double tm = 0, ym = 0;
  for (std::size_t i = begin; i < end; ++i) {
    tm += time[i];
    ym += tau[i];
  }
  tm /= static_cast<double>(n);
  ym /= static_cast<double>(n);
  double sxx = 0, sxy = 0;
  for (std::size_t i = begin; i < end; ++i) {
    sxx += (time[i] - tm) * (time[i] - tm);
    sxy += (time[i] - tm) * (tau[i] - ym);
  }
  c.tested = true;
  c.level = ym;
  c.begin = time[begin];
  c.end = time[end - 1];
  const double span = c.end - c.begin;
  const double slope = sxx > 0 ? sxy / sxx : 0.0;
  c.drift = slope * span;

  std::vector<double> r(n), dev(n);
  for (std::size_t i = 0; i < n; ++i) r[i] = tau[begin + i] - (ym + slope * (time[begin + i] - tm));
  const double mr = median(r);
  for (std::size_t i = 0; i < n; ++i) dev[i] = std::abs(r[i] - mr);
  c.noise = std::max(1.4826 * median(dev), sensorNoise);
  // Correlated scatter carries less information than as many independent samples.
  double lag = 0, zero = 0;
  for (std::size_t i = 0; i < n; ++i) {
    zero += r[i] * r[i];
    if (i + 1 < n) lag += r[i] * r[i + 1];
  }
  const double rho = zero > 0 ? std::clamp(lag / zero, 0.0, 0.98) : 0.0;
  const double slopeError = sxx > 0 ? c.noise / std::sqrt(sxx) * std::sqrt((1 + rho) / (1 - rho)) : INFINITY;
  c.limit = std::max(4.0 * slopeError * span, tolerance * std::abs(ym));
  c.reached = std::abs(c.drift) <= c.limit;
  return c;
}

}  // namespace powdertwin::shear
