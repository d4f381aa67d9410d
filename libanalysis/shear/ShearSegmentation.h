#pragma once
// Segmentation: finds in a ShearSeries each pre-shear (steady-state flow at the consolidation
// stress) and each shear to failure (a lower normal stress, a peak = incipient flow, then a
// steady value), and groups them into one ShearPoints per yield locus. Several loci in one
// series (pre-shear levels changing) and series with or without phase labels are handled.
#include <stdexcept>
#include <vector>

#include "libanalysis/shear/ShearPoints.h"
#include "libanalysis/shear/ShearSeries.h"

namespace powdertwin::shear {

struct SegmentationOptions {
  // Normal stress levels closer than this fraction are one level (the instrument holds σ to
  // well under 1 %; the protocol steps are ≥ 10 %).
  double levelTolerance = 0.04;
  // Shortest plateau (samples) that counts as a phase; shorter ones are load changes.
  std::size_t minPlateauSamples = 5;
  // The steady value is the mean over this final fraction of a phase's steady part.
  double steadyFraction = 0.25;
};

// Throws std::invalid_argument with what is missing (too few samples, no pre-shear, no
// shear points, a locus with fewer than two shear points).
std::vector<ShearPoints> segmentShearSeries(const ShearSeries& series, const SegmentationOptions& options = {});

}  // namespace powdertwin::shear
