// SPDX-License-Identifier: Apache-2.0
#pragma once
// A calibration as `powdertwin calibrate CONFIG --out DIR` runs it, for every front end (the
// command line, the desktop application): the config read, its measurements analysed, the
// calibration run with its history in DIR/history.jsonl (so a run stopped and started again
// continues), and the result written atomically: DIR/calibrated.json (the calibrated set with its
// provenance), DIR/calibration.json (the result's JSON, as `--json` prints it) and DIR/trials.csv;
// with held-out measurements also DIR/report.html (every speed simulated with the calibrated set).
// Also the provenance stamp a calibrated or diagnosed set gets from its config.
#include <atomic>
#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "libanalysis/calibration/Calibration.h"
#include "libanalysis/calibration/CalibrationConfig.h"
#include "libanalysis/calibration/Validation.h"

namespace powdertwin::calibration {

struct CalibrationRunOptions {
  std::filesystem::path out;          // empty: the config's folder / "calibration"
  int parallel = 0;                   // 0: the config's
  exchange::Backend backend;          // where the simulations run (the embedded core by default)
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(const CalibrationProblem&)> onProblem;  // once the measurements are analysed
  std::function<void(const Trial&)> onTrial;  // each trial as it finishes (on the calibration's thread)
  std::function<void(const std::string&)> log;
};

struct CalibrationRun {
  CalibrationProblem problem;
  CalibrationResult result;
  // With held-out measurements in the config: every drum speed (fitted and held out) simulated
  // with the calibrated set, and DIR/report.html with their overlays.
  std::vector<ConditionCheck> speeds;
  nlohmann::json json;                // what calibration.json holds
  std::filesystem::path out;
};

// Throws InputError naming the config when it cannot run. Stopped through `cancel`, it returns
// with result.cancelled set, and the files hold the trials so far (the history keeps them too).
CalibrationRun runCalibrationConfig(const std::filesystem::path& config, const CalibrationRunOptions& options);

// The trials as CSV: the free parameters, the objective and its parts per group, the wall time.
std::string trialsCsv(const CalibrationResult& r, const CalibrationProblem& p);

// Names a set made from a config's measurements ("<start>, <suffix>") and records where it came
// from: the measurements, the objective in words, the program, the seed and the date (UTC).
void stampProvenance(params::ParameterSet& set, const CalibrationConfig& config, const std::string& suffix,
                     const std::string& objective);

}  // namespace powdertwin::calibration
