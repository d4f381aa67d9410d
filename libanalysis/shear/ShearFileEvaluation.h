// SPDX-License-Identifier: Apache-2.0
#pragma once
// A shear export from its file to its evaluated loci, as `shear analyze` takes it. A long time
// series (a flow function left running for a day and recorded at 100 Hz, millions of rows) is
// evaluated part by part while it is read: whenever the series read so far holds complete loci,
// they are segmented and evaluated and their samples dropped, so memory follows the length of a
// part, not of the file.
//
// A part ends just before a pre-shear that starts a new locus at a clearly different level (more
// than twice the segmentation's level tolerance away), at the sample where whole-series
// segmentation would start that phase, so both see the same phases. Each part estimates its own
// noise; the loci agree with whole-series evaluation to well within the measurement's noise (the
// tests hold them to 0.1 %). A series that repeats one pre-shear level throughout is never cut.
#include <cstddef>
#include <filesystem>
#include <vector>

#include "libanalysis/shear/ShearEvaluation.h"
#include "libanalysis/shear/ShearExportReader.h"

namespace powdertwin::shear {

// Samples read between looks for complete loci (about 16 MB of samples; 1.5 h of a 100 Hz
// series, six days of an instrument's 1 Hz one).
inline constexpr std::size_t kShearStreamBatch = std::size_t(1) << 19;

struct ShearFileEvaluation {
  ShearExport exported;              // the dialect and metadata; its series is not kept
  std::vector<EvaluatedLocus> loci;  // every locus of the file, numbered in order
  std::size_t parts = 1;             // the parts the series was evaluated in (1: at once)
};

// Reads and evaluates one export; errors as readShearExport and evaluateShearExport give them.
// `batch`: samples read between looks for complete loci (0: the whole series at once).
ShearFileEvaluation evaluateShearFile(const std::filesystem::path& path, const ReadOptions& read = {},
                                      const SegmentationOptions& segmentation = {},
                                      const EvaluationOptions& evaluation = {},
                                      std::size_t batch = kShearStreamBatch);

}  // namespace powdertwin::shear
