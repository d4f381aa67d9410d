// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/common/WorkerPool.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace powdertwin {

int workerCount(int wanted, std::size_t tasks) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int w = wanted > 0 ? wanted : cores;
  return static_cast<int>(std::clamp<std::size_t>(tasks, 1, static_cast<std::size_t>(std::max(1, w))));
}

std::size_t runTasks(std::size_t tasks, int workers, const std::function<void(std::size_t)>& task,
                     const std::function<bool()>& stop) {
  if (tasks == 0) return 0;
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t k; !(stop && stop()) && (k = next.fetch_add(1)) < tasks;) task(k);
  };
  std::vector<std::thread> pool;
  const int n = workerCount(workers, tasks);
  for (int w = 1; w < n; ++w) pool.emplace_back(work);
  work();  // the calling thread is one of the workers
  for (auto& t : pool) t.join();
  return std::min(next.load(), tasks);
}

}  // namespace powdertwin
