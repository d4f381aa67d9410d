// SPDX-License-Identifier: Apache-2.0
#pragma once
// A calibration's history (JSON lines, appended): a header naming the calibration, then a line
// per simulation as it finishes and a line per trial once its batch is complete. A calibration
// run again reads it back and takes what it holds instead of simulating: a header that differs
// (another start set, free parameters, weights, budget or any condition's set-up) starts the
// file afresh, and a line a kill cut short is dropped.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "libanalysis/calibration/CandidateSimulation.h"

namespace powdertwin::calibration {

// What a history is valid for.
nlohmann::json historyHeader(const CalibrationProblem& p);

class CalibrationHistory {
 public:
  // An empty path: no history (nothing read, nothing written).
  CalibrationHistory(const std::filesystem::path& file, const nlohmann::json& header);
  // The stored trial with this index and these parameters, if any (a line that parses but
  // lacks a field, edited by hand, is simulated again).
  bool take(int index, const std::vector<double>& x, Trial& t) const;
  // The single simulations kept, into a journal (those a cut line cannot give are skipped).
  void restore(SimulationJournal& journal) const;
  void appendSimulation(const std::string& key, const Simulated& s);
  void append(const Trial& t);

 private:
  bool takeStored(int index, const std::vector<double>& x, Trial& t) const;
  std::filesystem::path file_;
  std::vector<nlohmann::json> loaded_;       // trials, in index order
  std::vector<nlohmann::json> simulations_;  // single simulations
  bool matches_ = false;
};

}  // namespace powdertwin::calibration
