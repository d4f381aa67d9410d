// SPDX-License-Identifier: Apache-2.0
#pragma once
// Calibration: the free parameters that bring the twin's simulated observations closest to the
// measured ones, in few simulations, with an interval for each and a warning where the
// measurements cannot tell two of them apart. The pieces, one file each:
//   CalibrationProblem   what is asked (start set, conditions, free parameters, weights, budget)
//   Objective            J = sum of w_group r^2 over the conditions' observations, in noise units
//   CandidateSimulation  candidates simulated under every condition side by side (the trials)
//   SimulationCache      simulations shared between calibrations, and the history's journal
//   CandidateDesign      the start design and each step's batch
//   ResponseSurface      the surrogate: a least-squares quadratic per observation
//   SurfaceMinimiser     its minimum within a box (grid scan, then NLopt Nelder-Mead)
//   ParameterIntervals   covariance, 95 % intervals, identifiability warnings
//   CalibrationHistory   the JSON-lines history a stopped calibration resumes from
//   CalibrationJson      the result's JSON
//
// Method (derivative-free, bounded, batch-parallel): the design of 2n + 1 candidates around the
// start; then, repeatedly, the response surface is fitted to every simulated candidate, its
// objective minimised within the bounds and a trust region around the best candidate so far,
// and a batch of candidates simulated side by side: the surface's minimum and points around it
// that keep the surface well posed. The trust region grows when the batch brings a better
// candidate and shrinks when it does not; the loop ends when the budget is spent, the region is
// small or the minimum stops moving. The estimate is the final surface's minimum over the whole
// box, or a simulated candidate that beats it. Common random numbers: every candidate fills its
// drum from the same placement seed, so differences between candidates are the parameters'
// doing, not the seed's.
#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "libanalysis/calibration/CalibrationProblem.h"
#include "libanalysis/calibration/CandidateSimulation.h"
#include "libanalysis/calibration/Objective.h"
#include "libanalysis/calibration/ParameterIntervals.h"
#include "libanalysis/calibration/SimulationCache.h"

namespace powdertwin::calibration {

struct CalibrationOptions {
  int parallel = 0;  // simulations at once (0: one per core)
  const std::atomic<bool>* cancel = nullptr;
  std::filesystem::path history;  // JSON lines, appended per trial; read back to resume
  std::function<void(const Trial&)> onTrial;
  std::function<void(const std::string&)> log;
  SimulationCache* cache = nullptr;  // shared simulations (not counted again)
  // Trials of an earlier calibration of the same conditions whose free parameters are among
  // this one's, the others at their start values (embedTrials): they start this calibration's
  // response surface at no cost, and its design adds only points along the parameters they did
  // not vary (a diagnosis fits an effect jointly with the existing parameters this way).
  std::vector<Trial> prior;
};

struct CalibrationResult {
  params::ParameterSet parameters;          // the start with the calibrated values
  std::vector<ParameterEstimate> estimates;
  std::vector<std::vector<double>> correlation;
  std::vector<std::string> warnings;        // identifiability, bounds, failed trials
  std::vector<Trial> trials;
  int simulations = 0;                      // run now (trials from a history not counted)
  int resumed = 0;                          // trials taken from the history
  int resumedSimulations = 0;               // single simulations taken from it (of a batch cut short)
  double wallSeconds = 0.0;
  double objective = 0.0;                   // at the optimum: the surface's value, or the
                                            // simulated one of a candidate that beat it
  std::string objectiveFrom = "surface";    // "surface" or "trial"
  std::map<std::string, double> parts;
  double startObjective = 0.0;              // of the first (start) candidate
  int observations = 0;
  int bestTrial = -1;                       // simulated trial nearest the optimum
  bool cancelled = false;
};

CalibrationResult calibrate(const CalibrationProblem& problem, const CalibrationOptions& options = {});

// The successful trials of an earlier calibration (of `earlier`) as trials of `now`: each whose
// parameter set `now` can express (the same set, the parameters `now` adds at their start
// values), its values per condition kept. Empty when the conditions differ.
std::vector<Trial> embedTrials(const CalibrationResult& result, const CalibrationProblem& earlier,
                               const CalibrationProblem& now);

nlohmann::json toJson(const CalibrationResult& r, const CalibrationProblem& p);

}  // namespace powdertwin::calibration
