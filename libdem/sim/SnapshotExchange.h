// SPDX-License-Identifier: Apache-2.0
#pragma once
// Hands snapshots from the simulation thread to a viewer thread (the GUI's live end view).
// The run's progress callback calls publish(); the viewer calls takeLatest() whenever it
// repaints. Two buffers swapped under a mutex: neither side waits for the other's copy.
#include <mutex>

#include "libdem/sim/Simulation.h"

namespace powdertwin::dem {

class SnapshotExchange {
 public:
  // On the simulation thread (between steps).
  void publish(const Simulation& sim) {
    sim.snapshotInto(back_);
    std::lock_guard<std::mutex> lock(mutex_);
    std::swap(back_, shared_);
    fresh_ = true;
  }
  // On the viewer thread: true and the newest snapshot in out if one arrived since the last call.
  bool takeLatest(Snapshot& out) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!fresh_) return false;
    std::swap(out, shared_);
    fresh_ = false;
    return true;
  }

 private:
  std::mutex mutex_;
  Snapshot back_;    // only touched by the simulation thread
  Snapshot shared_;  // guarded by mutex_
  bool fresh_ = false;
};

}  // namespace powdertwin::dem
