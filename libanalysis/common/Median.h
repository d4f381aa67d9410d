// SPDX-License-Identifier: Apache-2.0
#pragma once
// The median of a sample: the robust level and scatter (median absolute deviation) estimates of
// the shear segmentation, the steady-state check and the drum circle fit. An even count gives the
// upper of the two middle values; an empty sample gives 0.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace powdertwin::stats {

inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace powdertwin::stats
