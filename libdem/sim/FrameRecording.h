// SPDX-License-Identifier: Apache-2.0
#pragma once
// Runs a simulation and hands its state to observers at fixed step intervals: the one frame
// loop behind HDF5 trajectories, the twins' virtual cameras and the desktop application's
// live view, so none of them counts steps on its own.
#include <cstdint>
#include <functional>

#include "libdem/sim/Simulation.h"

namespace powdertwin::dem {

// Calls onFrame with the present state, then runs `steps` steps, calling it again after every
// frameSteps of them and after the last. control.progress sees the steps done out of `steps`.
// A cancelled run returns at once (no frame for the partial interval).
RunResult runFrames(Simulation& sim, std::int64_t steps, std::int64_t frameSteps, const RunControl& control,
                    const std::function<void(const Snapshot&)>& onFrame);

}  // namespace powdertwin::dem
