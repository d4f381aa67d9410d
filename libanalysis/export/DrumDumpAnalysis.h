// SPDX-License-Identifier: Apache-2.0
#pragma once
// Another engine's drum run read back: the frames of its particle dumps (EngineDump.h) pass
// through the twin's virtual camera and drum analysis unchanged (twin::renderTwinFrame,
// twin::analyzeTwinFrames), so a LIGGGHTS or LAMMPS run and the embedded twin are measured alike.
#include <filesystem>
#include <functional>
#include <vector>

#include <opencv2/core.hpp>

#include "libanalysis/export/EngineDump.h"
#include "libanalysis/twin/DrumTwin.h"

namespace powdertwin::exchange {

// A dump snapshot as the engine's state (particles in id order; time = step * timeStep).
dem::Snapshot toSnapshot(const DumpSnapshot& snap, double timeStep);

struct DumpRunHooks {
  std::function<void(const cv::Mat& frame, long index)> onFrame;  // every rendered frame
  std::function<void(const dem::Snapshot& state)> onState;         // every snapshot
};

struct ImportedDrumRun {
  drum::DrumAnalysis analysis;
  long frames = 0;
  std::size_t particles = 0;
  double firstTime = 0.0, lastTime = 0.0;  // s, of the first and last snapshot
};

// Every snapshot of the dumps, in the order given, is one frame at the conditions' fps. Throws
// InputError for a malformed dump, or one whose particle count changes from snapshot to snapshot.
ImportedDrumRun analyzeDrumDumps(const std::vector<std::filesystem::path>& dumps, const twin::DrumConditions& c,
                                 const drum::DrumCamera& camera, double timeStep, const DumpRunHooks& hooks = {});

}  // namespace powdertwin::exchange
