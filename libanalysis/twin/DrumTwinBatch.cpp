// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/twin/DrumTwinBatch.h"

#include <algorithm>
#include <exception>
#include <mutex>

#include "libanalysis/common/WorkerPool.h"

namespace powdertwin::twin {

int drumTwinWorkers(const DrumTwinBatchOptions& options, std::size_t jobs) { return workerCount(options.workers, jobs); }

std::vector<DrumTwinResult> runDrumTwins(const std::vector<DrumTwinJob>& jobs, const DrumTwinBatchOptions& options) {
  std::vector<DrumTwinResult> results(jobs.size());
  std::vector<std::exception_ptr> errors(jobs.size());
  std::atomic<bool> failed{false};
  std::mutex progressMutex;
  const auto run = [&](std::size_t k) {
    DrumConditions c = jobs[k].conditions;
    c.threads = 1;
    DrumTwinHooks hooks;
    hooks.cancel = options.cancel;
    if (options.progress) hooks.progress = [&, k](const char* phase, double fraction) {
      const std::lock_guard lock(progressMutex);
      options.progress(k, phase, fraction);
    };
    try {
      results[k] = runDrumTwin(jobs[k].set, c, jobs[k].camera, hooks);
    } catch (...) {
      errors[k] = std::current_exception();
      failed = true;
    }
  };
  const std::size_t started = runTasks(jobs.size(), options.workers, run,
                                       [&] { return failed.load() || (options.cancel && options.cancel->load()); });
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  // Jobs that never started (a cancellation) say so.
  for (std::size_t k = started; k < jobs.size(); ++k) results[k].cancelled = true;
  return results;
}

}  // namespace powdertwin::twin
