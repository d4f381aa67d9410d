// SPDX-License-Identifier: Apache-2.0
#pragma once
// A calibration or diagnosis config small enough for a test: one bundled video, the small drum,
// a short recording, six candidates.
#include <filesystem>
#include <fstream>

namespace powdertwin::testconfig {

inline std::filesystem::path smallDrumConfig(const std::filesystem::path& dir) {
  const std::filesystem::path video = std::filesystem::path(POWDERTWIN_SOURCE_DIR) / "data/drum/lab-c_44rpm.mp4";
  const std::filesystem::path file = dir / "config.json";
  std::ofstream(file) << R"({
  "drum": {"videos": [{"file": ")" << video.string() << R"(", "rpm": 44}],
           "spin_up_s": 1.0, "record_s": 0.4,
           "scene": {"radius": "12 mm", "length": "4 mm", "fill": 0.4, "settle_time": "0.1 s"}},
  "free": {"rolling_friction": [0.0, 0.3]},
  "budget": 6,
  "parallel": 1
})";
  return file;
}

}  // namespace powdertwin::testconfig
