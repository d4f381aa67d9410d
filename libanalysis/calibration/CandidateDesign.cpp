// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/CandidateDesign.h"

#include <algorithm>
#include <cmath>

namespace powdertwin::calibration {

namespace {

// u0 moved by +-0.3 along axis k; a point beyond the box is reflected to the other side, or put on the bound.
std::vector<double> axial(const std::vector<double>& u0, std::size_t k, double step) {
  std::vector<double> u = u0;
  u[k] += step;
  if (u[k] > 1.0) u[k] = u0[k] - 2.0 * std::fabs(step) > 0.0 ? u0[k] - 2.0 * std::fabs(step) : 0.0;
  if (u[k] < 0.0) u[k] = u0[k] + 2.0 * std::fabs(step) < 1.0 ? u0[k] + 2.0 * std::fabs(step) : 1.0;
  return u;
}

}  // namespace

std::vector<std::vector<double>> priorDesign(const std::vector<double>& best, const std::vector<bool>& varied, int budget,
                                             int perCandidate) {
  std::vector<std::vector<double>> design;
  for (std::size_t k = 0; k < best.size(); ++k)
    if (!varied[k])
      for (double step : {0.3, -0.3}) {
        const std::vector<double> u = axial(best, k, step);
        bool seen = std::fabs(u[k] - best[k]) < 1e-6;
        for (const auto& v : design) seen = seen || std::fabs(u[k] - v[k]) < 1e-6;
        if (!seen) design.push_back(u);
      }
  while (static_cast<int>(design.size()) * perCandidate > budget && design.size() > 1) design.pop_back();
  return design;
}

std::vector<std::vector<double>> startDesign(const std::vector<double>& u0, int budget, int perCandidate) {
  const std::size_t n = u0.size();
  std::vector<std::vector<double>> design{u0};
  for (std::size_t k = 0; k < n; ++k)
    for (double step : {0.3, -0.3}) design.push_back(axial(u0, k, step));
  std::vector<std::vector<double>> unique;
  for (const auto& u : design) {
    bool seen = false;
    for (const auto& v : unique) {
      double d = 0;
      for (std::size_t k = 0; k < n; ++k) d += (u[k] - v[k]) * (u[k] - v[k]);
      seen = seen || d < 1e-6;
    }
    if (!seen) unique.push_back(u);
  }
  while (static_cast<int>(unique.size()) * perCandidate > budget && unique.size() > n + 1) unique.pop_back();
  return unique;
}

std::vector<std::vector<double>> batchAround(const std::vector<double>& optimum, double radius, int size,
                                             const std::vector<std::vector<double>>& simulated) {
  const std::size_t n = optimum.size();
  const auto known = [&](const std::vector<double>& u, const std::vector<std::vector<double>>& more) {
    const auto near = [&](const std::vector<double>& v) {
      double d = 0;
      for (std::size_t k = 0; k < n; ++k) d = std::max(d, std::fabs(u[k] - v[k]));
      return d < 0.005;
    };
    return std::any_of(simulated.begin(), simulated.end(), near) || std::any_of(more.begin(), more.end(), near);
  };
  std::vector<std::vector<double>> batch;
  if (!known(optimum, {})) batch.push_back(optimum);
  for (int b = 0; static_cast<int>(batch.size()) < size && b < 4 * static_cast<int>(n); ++b) {
    std::vector<double> u = optimum;
    const std::size_t k = static_cast<std::size_t>(b) % n;
    const double sign = (b / static_cast<int>(n)) % 2 == 0 ? 1.0 : -1.0;
    const double reach = (b / static_cast<int>(2 * n)) == 0 ? 0.5 : 0.25;
    u[k] = std::clamp(u[k] + sign * reach * radius, 0.0, 1.0);
    if (!known(u, batch)) batch.push_back(u);
  }
  return batch;
}

}  // namespace powdertwin::calibration
