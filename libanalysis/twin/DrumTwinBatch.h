// SPDX-License-Identifier: Apache-2.0
#pragma once
// Several drum-twin conditions side by side (a speed series, the candidates of a calibration
// step): one condition per worker, each on one engine thread. A 1,968-sphere drum keeps one
// core busy with little to share, so conditions in parallel use the cores better than one
// condition split across them. Results come back in the order of the jobs.
#include <atomic>
#include <cstddef>
#include <functional>
#include <vector>

#include "libanalysis/twin/DrumTwin.h"

namespace powdertwin::twin {

struct DrumTwinJob {
  params::ParameterSet set;
  DrumConditions conditions;  // threads is set to 1 for the run
  drum::DrumCamera camera = defaultTwinCamera();
};

struct DrumTwinBatchOptions {
  int workers = 0;  // conditions run at once; 0 = one per core
  const std::atomic<bool>* cancel = nullptr;  // stops running jobs and starts no more
  // Phase and fraction done of a job, from its worker's thread (one call at a time).
  std::function<void(std::size_t job, const char* phase, double fraction)> progress;
};

// Runs every job; result k belongs to jobs[k]. Jobs not run because of a cancellation come
// back with cancelled set. When a job throws (a bad parameter, a run that blows up) no further
// job starts, the running ones finish, and the first error in job order is rethrown.
std::vector<DrumTwinResult> runDrumTwins(const std::vector<DrumTwinJob>& jobs, const DrumTwinBatchOptions& options = {});

// The number of workers runDrumTwins uses for n jobs.
int drumTwinWorkers(const DrumTwinBatchOptions& options, std::size_t jobs);

}  // namespace powdertwin::twin
