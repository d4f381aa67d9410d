// SPDX-License-Identifier: Apache-2.0
#pragma once
// The closed loop: find the residual between the measurements and the starting model, trace it
// to the effect(s) the model lacks, add them, and report the error before and after, in-sample
// and held out.
//
// 1. Residual. The measured conditions are simulated with the starting model and compared on
//    every feature that carries information: per drum condition the centroid per axis, the
//    dynamic and flowing angle, the fill (bed area), the S-shape and, where avalanches occur,
//    their rate; per shear test tau_pre, the incipient-flow points, the whole curve's misfit and
//    the curve's shape (pre-shear overshoot, peak/steady ratio).
// 2. Noise model (NoiseModel): the measurement's noise as the data show it, the twin's own
//    bed-to-bed scatter from seed replicates of the starting model (cached in the history), the
//    correlation between the features of one condition, and the discrepancy between the twin
//    and the engine or instrument that made the data (ModelDiscrepancy). Under it J is a
//    chi-square of N degrees of freedom when the model is right.
// 3. Selection (DecisionRule): the existing parameters (default the particle-particle friction)
//    recalibrated; then greedy forward selection over the effect library, each effect's
//    parameter fitted jointly with the existing ones (and with the effect chosen before), an
//    effect ending at a bound of its range refitted over a wider one up to its physical limit;
//    an effect added when the likelihood-ratio drop in J passes the rule, the selection stopping
//    once a model explains the measurements within the noise or after two effects.
// 4. Verdict: "none" when the recalibrated existing model explains the measurements; one
//    effect; two joined with "+" in the library's order; "unexplained" when the best model still
//    leaves a residual above the noise (the best partial candidate reported).
// 5. Report: the final model simulated again; error before and after (RMS over conditions of the
//    centroid shift, % of R) and held out: each condition left out in turn, the final model
//    fitted on the others (on the response surfaces of its calibration) and simulated under it.
// All calibrations share one simulation cache: the starting model is simulated once.
#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "libanalysis/calibration/Calibration.h"
#include "libanalysis/diagnosis/DecisionRule.h"
#include "libanalysis/diagnosis/EffectLibrary.h"
#include "libanalysis/diagnosis/NoiseModel.h"

namespace powdertwin::diagnosis {

struct ResidualFeature {
  std::string condition;
  double speed = 0.0;     // rpm
  std::string name;       // "centroid_x_r", "fill", "angle_deg", ...
  double measured = 0.0, simulated = 0.0, noise = 0.0;  // noise: the whole noise model's sd
  double z() const { return noise > 0 ? (simulated - measured) / noise : 0.0; }
};

struct CandidateScore {
  std::string effect;     // "existing", an effect, or two joined with "+"
  std::vector<std::string> effects;        // the effects in it, library order
  std::vector<calibration::ParameterEstimate> estimates;
  double objective = 0.0; // at its calibrated value
  double removed = 0.0;   // share of the starting model's objective removed
  double drop = 0.0;      // objective of the model it extends less its own
  int parameters = 0;     // fitted
  int simulations = 0;
  std::vector<std::string> widened;  // parameters refitted over a wider range (at a bound of the first)
  std::vector<std::string> warnings;
};

// One step of the forward selection.
struct SelectionStep {
  std::string from;          // the model extended ("existing", or the effect chosen before)
  double objective = 0.0;    // of that model
  double threshold = 0.0;    // the drop an effect must exceed
  std::string best;          // the best extension tried
  double drop = 0.0;
  bool added = false;
};

struct ConditionError {
  std::string label;
  double speed = 0.0;
  double dxBefore = 0, dyBefore = 0, dxAfter = 0, dyAfter = 0;            // centroid shift, % of R
  double deviationXBefore = 0, deviationYBefore = 0, deviationXAfter = 0, deviationYAfter = 0;  // Tables 5-7 style, %
  double angleBefore = 0, angleAfter = 0;                                  // sim - exp, deg
  double mismatchBefore = 0, mismatchAfter = 0;                            // fraction of the disc
  double imageBefore = NAN, imageAfter = NAN;                              // image difference, mm^2
  double dxHeldOut = NAN, dyHeldOut = NAN;                                 // fitted without this condition
};

struct DiagnosisOptions {
  std::vector<calibration::FreeParameter> existing{{"static_friction", 0.2, 1.0}};
  std::vector<std::string> effects;  // empty: the whole library
  int candidatesPerEffect = 5;       // a one-parameter fit's budget, in candidates (x conditions)
  int parallel = 0;
  int replicates = 3;                // seeds of the starting model for its bed-to-bed scatter
  DecisionRule rule;
  ModelDiscrepancy discrepancy = ModelDiscrepancy::bundled();
  bool heldOut = true;               // the leave-one-condition-out check
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(const std::string&)> log;
  // Where each calibration of the diagnosis keeps its trials (NAME.jsonl) and the replicates
  // theirs: a diagnosis run again after a stop or a kill takes them from there and simulates
  // only what is missing.
  std::filesystem::path historyDir;
};

struct DiagnosisResult {
  std::string effect = "none";             // "none", an effect, "a+b", "unexplained"
  std::string bestPartial;                 // when unexplained: the best model tried ("existing" or effects)
  params::ParameterSet parameters;         // the final model
  std::vector<ResidualFeature> residual;   // of the starting model
  NoiseModel noise;
  double startObjective = 0.0;
  int observations = 0;
  double noiseBand = 0.0;                  // the final model's fit band (chi-square, DecisionRule)
  double noiseMargin = 0.0;                // the first step's threshold
  CandidateScore existing;
  std::vector<CandidateScore> candidates;  // every model tried beyond the existing one, best first
  std::vector<SelectionStep> selection;
  double alpha = 0.0;                      // the decision rule's
  std::vector<ConditionError> perCondition;
  double errorBefore = 0.0, errorAfter = 0.0;  // RMS centroid shift, % of R
  double errorHeldOut = NAN;                   // the same, each condition predicted by a fit on the others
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
