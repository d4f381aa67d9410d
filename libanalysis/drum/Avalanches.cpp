// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/drum/Avalanches.h"

#include <algorithm>
#include <cmath>

namespace powdertwin::drum {

AvalancheStats detectAvalanches(const std::vector<double>& angle, double fps, double thresholdDeg) {
  AvalancheStats st;
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < angle.size(); ++i)
    if (std::isfinite(angle[i])) idx.push_back(i);
  if (thresholdDeg <= 0.0) {
    std::vector<double> d;
    for (std::size_t k = 1; k < idx.size(); ++k) d.push_back(std::abs(angle[idx[k]] - angle[idx[k - 1]]));
    double mad = 0.0;
    if (!d.empty()) {
      std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
      mad = d[d.size() / 2];
    }
    // Median |difference| of white noise is about 0.95 sigma.
    thresholdDeg = std::max(1.0, 4.0 * mad / 0.95);
  }
  st.thresholdDeg = thresholdDeg;
  if (idx.size() < 3) return st;
  std::size_t maxAt = idx[0], minAt = idx[0];
  bool falling = false;
  for (std::size_t k = 1; k < idx.size(); ++k) {
    const std::size_t i = idx[k];
    const double a = angle[i];
    if (!falling) {
      if (a > angle[maxAt]) maxAt = i;
      if (angle[maxAt] - a >= thresholdDeg) {
        falling = true;
        minAt = i;
      }
    } else {
      if (a < angle[minAt]) minAt = i;
      if (a - angle[minAt] >= thresholdDeg) {  // climbing again: the avalanche is over
        st.events.push_back({maxAt, minAt, angle[maxAt] - angle[minAt]});
        falling = false;
        maxAt = i;
      }
    }
  }
  if (falling) st.events.push_back({maxAt, minAt, angle[maxAt] - angle[minAt]});
  double sum = 0;
  for (const auto& e : st.events) sum += e.amplitudeDeg;
  st.meanAmplitudeDeg = st.events.empty() ? 0.0 : sum / static_cast<double>(st.events.size());
  if (fps > 0 && angle.size() > 1) st.frequencyHz = static_cast<double>(st.events.size()) * fps / static_cast<double>(angle.size());
  return st;
}

}  // namespace powdertwin::drum
