// SPDX-License-Identifier: Apache-2.0
#pragma once
// How many frames each working pixel was bed, for the time-averaged mask. The counts are kept
// as the bit planes of one binary counter per pixel: adding a packed mask is a ripple carry
// through the planes, a few word operations per word that holds bed, instead of a float
// addition per pixel.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "libanalysis/drum/BinaryMorphology.h"

namespace powdertwin::drum {

class BedOccupancy {
 public:
  // Counts one more frame; every mask must have the size of the first.
  void add(const BitMask& bed);
  long frames() const { return frames_; }
  // Frames each pixel was set in (CV_32S, the masks' size; empty before the first add).
  cv::Mat counts() const;
  // The counts times scale, as CV_32F, into out: its own pixels when it already has the masks'
  // size and type (e.g. a view into a larger image), so no count image is made on the way.
  // Equal to counts() converted with that scale while count * scale stays below 2^24.
  void scaledCounts(float scale, cv::Mat& out) const;
  // The pixels set in at least `minimum` frames, packed (the masks' size; empty before the first add).
  void atLeast(long minimum, BitMask& out) const;

 private:
  int rows_ = 0, cols_ = 0, words_ = 0;
  long frames_ = 0;
  std::vector<std::vector<std::uint64_t>> planes_;  // planes_[k]: bit k of every pixel's count
};

}  // namespace powdertwin::drum
