// SPDX-License-Identifier: Apache-2.0
#pragma once
// The library's one way of running independent tasks side by side (the conditions of a speed
// series, the candidates of a calibration step): `workers` threads, the calling thread one of
// them, each taking the next task index until none is left. A DEM run of a small scene keeps
// one core busy with little to share, so tasks in parallel use the cores better than one task
// split across them.
#include <cstddef>
#include <functional>

namespace powdertwin {

// Workers for `tasks` tasks when `wanted` are asked for (0 or less: one per core): at least one,
// at most one per task.
int workerCount(int wanted, std::size_t tasks);

// Runs task(0) .. task(tasks − 1) on workerCount(workers, tasks) threads and returns when every
// started task has returned. `stop`, checked before each task is taken, ends the taking (tasks
// already running finish). Returns the number of tasks started: those at and after it never ran.
// A task must not throw (catch inside and record what went wrong).
std::size_t runTasks(std::size_t tasks, int workers, const std::function<void(std::size_t)>& task,
                     const std::function<bool()>& stop = {});

}  // namespace powdertwin
