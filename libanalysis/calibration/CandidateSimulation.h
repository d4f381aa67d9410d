// SPDX-License-Identifier: Apache-2.0
#pragma once
// Candidates simulated under every condition: the trials of a calibration.
#include <atomic>
#include <map>
#include <string>
#include <vector>

#include "libanalysis/calibration/CalibrationProblem.h"
#include "libanalysis/calibration/SimulationCache.h"

namespace powdertwin::calibration {

struct Trial {
  int index = 0;
  std::vector<double> x;                    // free parameters, physical units, config order
  std::vector<std::vector<double>> values;  // per condition, per observation
  std::vector<std::vector<double>> noise;
  double objective = 0.0;
  std::map<std::string, double> parts;      // per observation group
  double wallSeconds = 0.0;
  bool failed = false;                      // the twin refused or blew up (error says why)
  std::string error;
  std::string source = "simulated";         // or "history" when resumed
};

// Runs every candidate under every condition, `parallel` simulations at once (runTasks), each
// on one thread; results in input order. A simulation the cache or the journal holds is taken
// from there. Failures are recorded in the trial, not thrown; a cancelled trial says
// "cancelled". `simulated`: the simulations run now.
std::vector<Trial> simulateCandidates(const CalibrationProblem& p, const std::vector<std::vector<double>>& xs,
                                      int parallel, const std::atomic<bool>* cancel, SimulationCache* cache = nullptr,
                                      int* simulated = nullptr, SimulationJournal* journal = nullptr);

}  // namespace powdertwin::calibration
