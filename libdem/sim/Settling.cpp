// SPDX-License-Identifier: Apache-2.0
#include "libdem/sim/Settling.h"

#include <algorithm>
#include <cmath>

namespace powdertwin::dem {

std::int64_t settleUntilAtRest(Simulation& sim, double maxTime, double energyPerParticle, const RunControl& control,
                               std::int64_t alreadyDone) {
  constexpr std::int64_t kChunk = 500;
  const double dt = sim.timeStep();
  const auto total = static_cast<std::int64_t>(std::ceil(maxTime / dt));
  const double threshold = energyPerParticle * static_cast<double>(sim.particleCount());
  std::int64_t done = std::max<std::int64_t>(0, alreadyDone);
  RunControl inner;
  inner.cancel = control.cancel;
  while (done < total) {
    // The test at the top sees the state a chunk ended with, which a checkpoint may have kept.
    if (done % kChunk == 0 && static_cast<double>(done) * dt >= 0.05 &&
        sim.kineticEnergy() + sim.rotationalEnergy() < threshold)
      break;
    const RunResult r = sim.run(std::min(kChunk - done % kChunk, total - done), inner);
    done += r.steps;
    if (control.progress) control.progress(done, total);
    if (r.cancelled) break;
  }
  return done - std::max<std::int64_t>(0, alreadyDone);
}

}  // namespace powdertwin::dem
