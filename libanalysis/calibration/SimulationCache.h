// SPDX-License-Identifier: Apache-2.0
#pragma once
// Simulations already run, by parameter set and condition. Calibrations of one diagnosis share
// a cache (every effect's calibration starts from the same start set), and a calibration's
// history keeps its simulations one by one in a journal, so that a kill in the middle of a batch
// loses only the simulations still running.
#include <atomic>
#include <functional>
#include <map>
#include <mutex>
#include <string>

#include "libanalysis/calibration/Condition.h"

namespace powdertwin::calibration {

// Thread-safe.
class SimulationCache {
 public:
  bool find(const std::string& key, Simulated& out) const;
  void store(const std::string& key, const Simulated& s);
  std::size_t size() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, Simulated> entries_;
};

// The cache's key of a parameter set under a condition.
std::string simulationKey(const params::ParameterSet& set, const Condition& condition);

// The simulations a calibration's history kept: taken instead of simulating again, and counted
// as spent, unlike a shared cache's.
struct SimulationJournal {
  SimulationCache kept;
  std::function<void(const std::string& key, const Simulated& s)> append;  // called under a lock
  std::atomic<int> taken{0};
};

}  // namespace powdertwin::calibration
