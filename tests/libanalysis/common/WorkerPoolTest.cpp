// SPDX-License-Identifier: Apache-2.0
// The library's worker pool: every task runs exactly once, on at most the workers asked for, and
// a stop ends the taking of tasks (the count of those started says which never ran).
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "libanalysis/common/WorkerPool.h"

using namespace powdertwin;

TEST(WorkerPool, EveryTaskRunsOnceOnAtMostTheWorkersAskedFor) {
  std::vector<std::atomic<int>> runs(50);
  std::mutex mutex;
  std::set<std::thread::id> threads;
  const std::size_t started = runTasks(runs.size(), 3, [&](std::size_t k) {
    runs[k].fetch_add(1);
    const std::lock_guard lock(mutex);
    threads.insert(std::this_thread::get_id());
  });
  EXPECT_EQ(started, runs.size());
  for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
  EXPECT_LE(threads.size(), 3u);
  EXPECT_EQ(workerCount(3, 2), 2);  // never more workers than tasks
  EXPECT_EQ(workerCount(4, 0), 1);
  EXPECT_GE(workerCount(0, 100), 1);  // one per core
  EXPECT_EQ(runTasks(0, 2, [](std::size_t) { FAIL() << "no task to run"; }), 0u);
}

TEST(WorkerPool, AStopEndsTheTakingOfTasks) {
  std::atomic<int> ran{0};
  std::atomic<bool> stop{false};
  const std::size_t started = runTasks(100, 1, [&](std::size_t k) {
    ran.fetch_add(1);
    if (k == 9) stop = true;
  }, [&] { return stop.load(); });
  EXPECT_EQ(started, 10u);
  EXPECT_EQ(ran.load(), 10);
}
