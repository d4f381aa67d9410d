// SPDX-License-Identifier: Apache-2.0
#pragma once
// The closed loop: find the residual between the measurements and the starting model, trace it
// to the effect the model lacks, add that effect, and report the error before and after.
//
// 1. The measured conditions are simulated with the starting model; the residual features per
//    condition (centroid shift per axis, bed area, dynamic and flowing angle, S-shape,
//    avalanches) are computed with their noise.
// 2. The parameters the model already has ("existing", default the particle-particle friction)
//    are recalibrated. If that explains the measurements within their noise (the objective J
//    within the chi-square band N + 2 sqrt(2N) of N observations), the answer is "none": no
//    missing effect, with the recalibrated set.
// 3. Otherwise every effect of the library (EffectLibrary) has its parameter calibrated against
//    all conditions at once, so an effect whose signature across speeds does not match the
//    residual's (drag grows with speed; rolling resistance shifts every speed alike) cannot fit;
//    they are ranked by the share of the residual they remove, and the best is chosen only when
//    it beats the recalibrated existing model by more than the noise (2 sqrt(2N)).
// 4. The chosen model is simulated again; the error before and after is the RMS over conditions
//    of the centroid shift in % of the drum radius (the paper's Tables 5-7 report the same per
//    axis), with the per-condition table.
// All calibrations share one simulation cache: the starting model is simulated once.
#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "libanalysis/calibration/Calibration.h"
#include "libanalysis/diagnosis/EffectLibrary.h"

namespace powdertwin::diagnosis {

struct ResidualFeature {
  std::string condition;
  double speed = 0.0;     // rpm
  std::string name;       // "centroid_x_r", "fill", "angle_deg", ...
  double measured = 0.0, simulated = 0.0, noise = 0.0;
  double z() const { return noise > 0 ? (simulated - measured) / noise : 0.0; }
};

struct CandidateScore {
  std::string effect;     // "existing" for the recalibrated existing parameters
  std::vector<calibration::ParameterEstimate> estimates;
  double objective = 0.0; // at its calibrated value (the response surface's)
  double removed = 0.0;   // share of the starting model's objective removed
  int simulations = 0;
  std::vector<std::string> warnings;
};

struct ConditionError {
  std::string label;
  double speed = 0.0;
  double dxBefore = 0, dyBefore = 0, dxAfter = 0, dyAfter = 0;            // centroid shift, % of R
  double deviationXBefore = 0, deviationYBefore = 0, deviationXAfter = 0, deviationYAfter = 0;  // Tables 5-7 style, %
  double angleBefore = 0, angleAfter = 0;                                  // sim - exp, deg
  double mismatchBefore = 0, mismatchAfter = 0;                            // fraction of the disc
  double imageBefore = NAN, imageAfter = NAN;                              // image difference, mm^2
};

struct DiagnosisOptions {
  std::vector<calibration::FreeParameter> existing{{"static_friction", 0.2, 1.0}};
  std::vector<std::string> effects;  // empty: the whole library
  int candidatesPerEffect = 5;       // a calibration's budget, in candidates (x conditions)
  int parallel = 0;
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(const std::string&)> log;
  // Where each calibration of the diagnosis keeps its trials (NAME.jsonl): a diagnosis run
  // again after a stop or a kill takes them from there and simulates only what is missing.
  std::filesystem::path historyDir;
};

struct DiagnosisResult {
  std::string effect = "none";
  params::ParameterSet parameters;         // the final model
  std::vector<ResidualFeature> residual;   // of the starting model
  double startObjective = 0.0;
  int observations = 0;
  double noiseBand = 0.0;                  // N + 2 sqrt(2N)
  double noiseMargin = 0.0;                // 2 sqrt(2N)
  CandidateScore existing;
  std::vector<CandidateScore> candidates;  // ranked, best first
  std::vector<ConditionError> perCondition;
  double errorBefore = 0.0, errorAfter = 0.0;  // RMS centroid shift, % of R
  std::string verdict;                     // in words
  int simulations = 0;
  int resumed = 0;                         // trials its calibrations took from their histories
  int resumedSimulations = 0;              // and single simulations (of batches cut short)
  double wallSeconds = 0.0;
  bool cancelled = false;
  // The time-averaged analyses per condition: starting model and final model (for overlays).
  std::vector<std::optional<drum::DrumAnalysis>> before, after;
};

DiagnosisResult diagnose(const calibration::CalibrationProblem& problem, const DiagnosisOptions& options = {});

nlohmann::json toJson(const DiagnosisResult& r);

}  // namespace powdertwin::diagnosis
