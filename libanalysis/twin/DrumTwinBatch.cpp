// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/twin/DrumTwinBatch.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>

namespace powdertwin::twin {

int drumTwinWorkers(const DrumTwinBatchOptions& options, std::size_t jobs) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int wanted = options.workers > 0 ? options.workers : cores;
  return static_cast<int>(std::clamp<std::size_t>(jobs, 1, static_cast<std::size_t>(std::max(1, wanted))));
}

std::vector<DrumTwinResult> runDrumTwins(const std::vector<DrumTwinJob>& jobs, const DrumTwinBatchOptions& options) {
  std::vector<DrumTwinResult> results(jobs.size());
  std::vector<std::exception_ptr> errors(jobs.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex progressMutex;
  const auto stopped = [&] { return failed.load() || (options.cancel && options.cancel->load()); };

  const auto worker = [&] {
    for (std::size_t k; !stopped() && (k = next++) < jobs.size();) {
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
    }
  };
  const int n = jobs.empty() ? 0 : drumTwinWorkers(options, jobs.size());
  std::vector<std::thread> pool;
  for (int w = 1; w < n; ++w) pool.emplace_back(worker);
  if (n > 0) worker();  // the calling thread is one of the workers
  for (auto& t : pool) t.join();

  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  // Jobs that never started (a cancellation) say so.
  for (std::size_t k = std::min(next.load(), jobs.size()); k < jobs.size(); ++k) results[k].cancelled = true;
  return results;
}

}  // namespace powdertwin::twin
