// SPDX-License-Identifier: Apache-2.0
#pragma once
// The standard error of the mean of a correlated series (frames of a drum video, whose
// neighbours are alike): the scatter of `blocks` block means over sqrt(blocks), so the
// correlation within a block is accounted for. NaN entries are skipped; a series too short for
// blocks gives the plain standard error (which underestimates correlated noise); fewer than two
// values give 0.
#include <cmath>
#include <cstddef>
#include <vector>

namespace powdertwin::stats {

inline double blockStandardError(const std::vector<double>& series, int blocks = 5) {
  std::vector<double> v;
  for (double x : series)
    if (std::isfinite(x)) v.push_back(x);
  const auto sem = [](const std::vector<double>& x) {
    double m = 0, s = 0;
    for (double e : x) m += e;
    m /= static_cast<double>(x.size());
    for (double e : x) s += (e - m) * (e - m);
    return std::sqrt(s / static_cast<double>(x.size() - 1) / static_cast<double>(x.size()));
  };
  if (blocks < 2 || v.size() < static_cast<std::size_t>(2 * blocks)) return v.size() < 2 ? 0.0 : sem(v);
  std::vector<double> means;
  const std::size_t n = v.size();
  for (int b = 0; b < blocks; ++b) {
    const std::size_t lo = n * static_cast<std::size_t>(b) / static_cast<std::size_t>(blocks);
    const std::size_t hi = n * static_cast<std::size_t>(b + 1) / static_cast<std::size_t>(blocks);
    double s = 0;
    for (std::size_t i = lo; i < hi; ++i) s += v[i];
    means.push_back(s / static_cast<double>(hi - lo));
  }
  return sem(means);
}

}  // namespace powdertwin::stats
