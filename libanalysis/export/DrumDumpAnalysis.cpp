// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/export/DrumDumpAnalysis.h"

#include <algorithm>

#include "libanalysis/common/InputError.h"
#include "libanalysis/drum/FrameSource.h"

namespace powdertwin::exchange {

dem::Snapshot toSnapshot(const DumpSnapshot& snap, double timeStep) {
  std::vector<const DumpAtom*> atoms(snap.atoms.size());
  for (std::size_t i = 0; i < atoms.size(); ++i) atoms[i] = &snap.atoms[i];
  std::sort(atoms.begin(), atoms.end(), [](const DumpAtom* a, const DumpAtom* b) { return a->id < b->id; });
  dem::Snapshot s;
  s.step = snap.step;
  s.time = static_cast<double>(snap.step) * timeStep;
  s.position.reserve(atoms.size());
  for (const DumpAtom* a : atoms) {
    s.position.emplace_back(a->x, a->y, a->z);
    s.velocity.emplace_back(a->vx, a->vy, a->vz);
    s.angularVelocity.emplace_back(a->wx, a->wy, a->wz);
    s.radius.push_back(a->radius);
  }
  return s;
}

ImportedDrumRun analyzeDrumDumps(const std::vector<std::filesystem::path>& dumps, const twin::DrumConditions& c,
                                 const drum::DrumCamera& camera, double timeStep, const DumpRunHooks& hooks) {
  if (dumps.empty()) throw std::invalid_argument("no dump file given");
  ImportedDrumRun run;
  std::vector<cv::Mat> gray;
  for (const auto& file : dumps) {
    readEngineDump(file, [&](const DumpSnapshot& snap) {
      if (run.frames == 0) {
        run.particles = snap.atoms.size();
        run.firstTime = static_cast<double>(snap.step) * timeStep;
      } else if (snap.atoms.size() != run.particles) {
        throw InputError(file.string(), "snapshot at step " + std::to_string(snap.step) + " has " +
                                            std::to_string(snap.atoms.size()) + " particles, the first had " +
                                            std::to_string(run.particles) + " (particles lost from the drum?)");
      }
      const dem::Snapshot s = toSnapshot(snap, timeStep);
      run.lastTime = s.time;
      const cv::Mat frame = twin::renderTwinFrame(s, camera, run.frames);
      if (hooks.onFrame) hooks.onFrame(frame, run.frames);
      if (hooks.onState) hooks.onState(s);
      gray.push_back(drum::toGray8(frame));
      ++run.frames;
    });
  }
  run.analysis = twin::analyzeTwinFrames(gray, c, camera, dumps.front().filename().string());
  return run;
}

}  // namespace powdertwin::exchange
