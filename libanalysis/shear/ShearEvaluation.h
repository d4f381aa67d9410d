// SPDX-License-Identifier: Apache-2.0
#pragma once
// From a read export to its evaluated loci, and across files to the repeat statistics
// (mean ± standard deviation per sample and pre-shear stress, the paper's Table 1) and the
// flow function (σc over σ1 per sample).
#include <string>
#include <vector>

#include "libanalysis/shear/LocusEvaluation.h"
#include "libanalysis/shear/RepeatStatistics.h"
#include "libanalysis/shear/ShearExportReader.h"
#include "libanalysis/shear/ShearSegmentation.h"

namespace powdertwin::shear {

struct EvaluatedLocus {
  std::string source;          // file
  std::string sample;          // from the metadata ("" when the file names none)
  std::size_t index = 0;       // 0-based locus number within the file
  double nominalPreshear = 0;  // Pa: the declared value, or the measured one rounded to 0.1 kPa
  LocusEvaluation result;
};

// Segments (time series) or takes the typed points, then evaluates every locus. Problems
// with the content (no shear points, a locus that cannot be fitted) throw InputError naming
// the file.
std::vector<EvaluatedLocus> evaluateShearExport(const ShearExport& exported, const SegmentationOptions& options = {},
                                                const EvaluationOptions& evaluation = {});

// The loci of a file (segmented or typed) evaluated, numbered in order; the declared pre-shear
// stress names a file's only locus. Problems throw InputError naming the file and the locus.
std::vector<EvaluatedLocus> evaluateShearPoints(const std::vector<ShearPoints>& loci, const std::string& file,
                                                const ShearMetadata& metadata, const EvaluationOptions& evaluation = {});

// A series that came from no file (a twin's, an engine's run) evaluated as an export named
// `name` would be: the same segmentation and evaluation, the same InputError.
std::vector<EvaluatedLocus> evaluateShearSeries(const ShearSeries& series, const std::string& name,
                                                const SegmentationOptions& options = {},
                                                const EvaluationOptions& evaluation = {});

struct RepeatSummary {
  std::string sample;
  double nominalPreshear = 0;  // Pa
  std::size_t repeats = 0;     // valid loci
  MeanStd sigmaPre, tauPre, sigma1, sigma2, sigmaC, ffc, phiE, phiLin, phiSf, tauC, staticFriction, dynamicFriction;
};

// Groups valid loci by sample and nominal pre-shear stress, ordered by sample then stress.
std::vector<RepeatSummary> summarizeRepeats(const std::vector<EvaluatedLocus>& loci);

struct FlowFunctionPoint {
  double sigma1 = 0, sigmaC = 0;  // Pa
};
struct FlowFunction {
  std::string sample;
  std::vector<FlowFunctionPoint> points;  // ordered by σ1
  // Least-squares line σc = a + b σ1 through the points (NaN unless σ1 spans more than 20 %).
  double intercept = NAN, slope = NAN;
};

// Cohesionless loci (no σc) take no part.
std::vector<FlowFunction> flowFunctions(const std::vector<EvaluatedLocus>& loci);

}  // namespace powdertwin::shear
