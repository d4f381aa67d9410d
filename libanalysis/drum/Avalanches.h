// SPDX-License-Identifier: Apache-2.0
#pragma once
// Avalanches from the time series of the dynamic angle: in the slumping/avalanching regime the
// surface steepens slowly and then drops suddenly. A drop of the angle from a running maximum by
// more than the threshold counts as one avalanche; the series must climb by the same threshold
// again before the next one is counted (hysteresis against noise).
#include <vector>

namespace powdertwin::drum {

struct Avalanche {
  std::size_t startFrame = 0;  // frame of the angle maximum before the drop
  std::size_t endFrame = 0;    // frame of the minimum after it
  double amplitudeDeg = 0.0;   // maximum minus minimum
};

struct AvalancheStats {
  std::vector<Avalanche> events;
  double thresholdDeg = 0.0;   // the drop that counted
  double frequencyHz = 0.0;    // events per second of footage (0 when fps unknown)
  double meanAmplitudeDeg = 0.0;
  std::size_t count() const { return events.size(); }
};

// threshold <= 0: automatic, max(1°, 4 x the robust frame-to-frame noise of the series).
// NaN entries (frames without a surface) are skipped.
AvalancheStats detectAvalanches(const std::vector<double>& angleDeg, double fps, double thresholdDeg = 0.0);

}  // namespace powdertwin::drum
