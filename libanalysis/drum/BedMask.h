// SPDX-License-Identifier: Apache-2.0
#pragma once
// Segmentation of the powder bed inside the drum.
//
// What is fixed for one camera set-up (crop, working scale, polarity, the illumination-corrected
// threshold map) is estimated once from a reference frame (BedModel); each frame is then only
// reduced, thresholded against the map and cleaned, which keeps the per-frame cost far below
// the decoding cost.
#include <vector>

#include <opencv2/core.hpp>

#include "libanalysis/drum/BinaryMorphology.h"
#include "libanalysis/drum/DrumGeometry.h"

namespace powdertwin::drum {

enum class BedPolarity { Auto, DarkOnLight, LightOnDark };

struct BedMaskOptions {
  BedPolarity polarity = BedPolarity::Auto;
  // Frames whose drum is wider than this are reduced by an integer factor first (INTER_AREA).
  int maxWorkingDiameter = 420;
  // Radius of the morphological opening/closing that removes sensor specks and closes the gaps
  // between rendered particles, in drum radii.
  double cleanRadius = 0.012;
};

struct BedModel {
  DrumGeometry drum;       // full-image pixels
  cv::Rect roi;            // crop of the full image that holds the drum
  int factor = 1;          // working pixel = factor x factor full pixels
  bool darkBed = true;     // bed darker than the empty drum
  DrumGeometry workDrum;   // the drum in working-image pixels
  cv::Mat inside;          // CV_8U 255 inside the drum (working image)
  cv::Mat threshold;       // CV_8U per-pixel threshold (working image)
  cv::Mat kernel;          // cleaning structuring element
  long insidePixels = 0;
  // False when the drum's inside shows no two brightness classes (an empty drum, or one full to
  // the rim): no bed can be told from the background, so segmentBed finds none.
  bool contrast = true;
  // Derived by calibrateBed for the packed per-frame path: the kernel as centred rectangles
  // (empty when it is no such union) and the inside of the drum packed.
  std::vector<cv::Size> kernelParts;
  BitMask insideBits;
  // The inside's summed-area table ((H + 1) x (W + 1), CV_32S): the drum's share of any window,
  // for the free surface's density.
  cv::Mat insideSum;

  // Working pixel centre -> full-image coordinates (origin at the top-left pixel's centre).
  cv::Point2d toImage(double u, double v) const {
    return {roi.x + (u + 0.5) * factor - 0.5, roi.y + (v + 0.5) * factor - 0.5};
  }
};

// Estimates the bed model from one frame (8-bit gray): Otsu split inside the drum, then the light
// over the drum fitted to both classes at once, twice: log(1 + I) = a_class + q(x, y), q a
// quadratic, so that neither a gradient nor vignetting (a radial fall-off) moves the threshold
// across the bed.
BedModel calibrateBed(const cv::Mat& gray, const DrumGeometry& drum, const BedMaskOptions& options = {});

// The crop of a frame reduced to the working scale (blurred lightly against sensor noise).
cv::Mat workingImage(const cv::Mat& gray, const BedModel& model);

// Bed mask of one frame in working-image pixels: CV_8U, 255 = powder.
cv::Mat segmentBed(const cv::Mat& gray, const BedModel& model);

// Buffers kept from frame to frame so that segmenting a stream does not allocate per frame.
struct BedWorkspace {
  cv::Mat work;                 // working image
  cv::Mat reduced;              // the crop reduced, before the blur
  std::vector<uchar> line;      // one thresholded row before packing
  BitMask a, b, scratch;        // morphology intermediates
  BitMask inside;               // the model's inside, when the model does not carry it packed
  cv::Mat bytes, tmp;           // for kernels that are no union of rectangles
};
// Same result as segmentBed, packed 64 pixels a word (what the per-frame measurements read).
void segmentBed(const cv::Mat& gray, const BedModel& model, BedWorkspace& ws, BitMask& bed);
// Same result as segmentBed, written into bed (reused when it already has the working size).
void segmentBed(const cv::Mat& gray, const BedModel& model, BedWorkspace& ws, cv::Mat& bed);

// The mask in full-image pixels (nearest), for overlays and comparisons.
cv::Mat maskToImage(const cv::Mat& workMask, const BedModel& model, cv::Size image);

}  // namespace powdertwin::drum
