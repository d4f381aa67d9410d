// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <cstdint>

#include "libdem/sim/Simulation.h"

namespace powdertwin::dem {

// Runs a bed until it is at rest: in chunks of 500 steps, at most maxTime (s), stopping once at
// least 0.05 s have passed (a bed may start at rest, too) and the kinetic energy, translational
// and rotational, is below energyPerParticle per particle. Returns the steps run. `alreadyDone`:
// steps of this settling run before (a run continued from a checkpoint); the rest is tested at
// the same steps of the phase as in one run, so the continued run decides the same way.
std::int64_t settleUntilAtRest(Simulation& sim, double maxTime, double energyPerParticle, const RunControl& control = {},
                               std::int64_t alreadyDone = 0);

}  // namespace powdertwin::dem
