// SPDX-License-Identifier: Apache-2.0
#pragma once
// The time-averaged picture of a simulation, as the GranuDrum's publishers make it from their
// trajectories: every recorded frame's particles projected onto the camera's picture as filled
// discs (the x-z plane, the camera's geometry and orientation), the frames' discs counted per
// pixel and scaled to 0-255 (255: covered in every frame). Powder is bright, as in the inverted
// photograph it is compared with (ImageDifference.h).
#include <vector>

#include <opencv2/core.hpp>

#include "libanalysis/drum/DrumCamera.h"

namespace powdertwin::drum {

class ResidencePicture {
 public:
  explicit ResidencePicture(const DrumCamera& camera);
  // Adds one frame's particles (positions in m, as the camera sees them).
  void add(const std::vector<DrumParticle>& particles);
  long frames() const { return frames_; }
  // CV_8U, the camera's picture size: round(255 x frames covered / frames); empty before add().
  cv::Mat picture() const;
  const DrumCamera& camera() const { return camera_; }

 private:
  DrumCamera camera_;
  cv::Mat counts_;  // CV_32S
  cv::Mat disc_;    // CV_8U, one frame's discs (reused)
  long frames_ = 0;
};

}  // namespace powdertwin::drum
