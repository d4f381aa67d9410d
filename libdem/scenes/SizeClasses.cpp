// SPDX-License-Identifier: Apache-2.0
#include "libdem/scenes/SizeClasses.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace powdertwin::dem {

namespace {
double sphereVolume(double d) { return std::numbers::pi / 6.0 * d * d * d; }
}  // namespace

double meanClassVolume(const SizeClassList& classes) {
  double inverse = 0.0;
  for (const auto& [d, f] : classes) inverse += f / sphereVolume(d);
  return 1.0 / inverse;
}

std::vector<double> drawClassRadii(std::int64_t n, const SizeClassList& classes, const std::function<double()>& uniform) {
  std::vector<double> radius;
  if (classes.empty() || n <= 0) return radius;
  const double vMean = meanClassVolume(classes);
  double carried = 0.0;
  for (const auto& [d, f] : classes) {
    const double exact = f * vMean / sphereVolume(d) * static_cast<double>(n) + carried;
    const auto count = static_cast<std::int64_t>(std::llround(exact));
    carried = exact - static_cast<double>(count);
    for (std::int64_t k = 0; k < count && static_cast<std::int64_t>(radius.size()) < n; ++k) radius.push_back(0.5 * d);
  }
  while (static_cast<std::int64_t>(radius.size()) < n) radius.push_back(0.5 * classes.back().first);
  for (std::size_t k = radius.size() - 1; k > 0; --k) {
    const auto j = static_cast<std::size_t>(uniform() * static_cast<double>(k + 1));
    std::swap(radius[k], radius[std::min(j, k)]);
  }
  return radius;
}

}  // namespace powdertwin::dem
