// SPDX-License-Identifier: Apache-2.0
#include "libdem/sim/FrameRecording.h"

#include <algorithm>

namespace powdertwin::dem {

RunResult runFrames(Simulation& sim, std::int64_t steps, std::int64_t frameSteps, const RunControl& control,
                    const std::function<void(const Snapshot&)>& onFrame) {
  Snapshot snap = sim.snapshot();
  onFrame(snap);
  RunResult total;
  const std::int64_t every = std::max<std::int64_t>(1, frameSteps);
  while (total.steps < steps) {
    RunControl c = control;
    const std::int64_t base = total.steps;
    if (control.progress) c.progress = [&](std::int64_t done, std::int64_t) { control.progress(base + done, steps); };
    const RunResult r = sim.run(std::min(every, steps - total.steps), c);
    total.steps += r.steps;
    if (r.cancelled) {
      total.cancelled = true;
      break;
    }
    sim.snapshotInto(snap);
    onFrame(snap);
  }
  return total;
}

}  // namespace powdertwin::dem
