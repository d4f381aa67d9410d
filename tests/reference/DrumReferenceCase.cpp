// SPDX-License-Identifier: Apache-2.0
#include "tests/reference/DrumReferenceCase.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "libanalysis/drum/FrameSource.h"
#include "libdem/scenes/DrumScene.h"

namespace powdertwin::reference {
namespace fs = std::filesystem;

namespace {
constexpr double kDensity = 4700.0;
const fs::path& deckFolder() {
  static const fs::path folder = fs::path(POWDERTWIN_SOURCE_DIR) / "tests/reference/liggghts";
  return folder;
}
long steps(double seconds, double dt) { return std::lround(seconds / dt); }

std::string describe(const DrumCase& c) {
  char text[256];
  std::snprintf(text, sizeof text, "%s rpm %.17g rolling %d mu_r %.17g alpha %.17g spin-up %.17g record %.17g fps %.17g dt %.17g\n",
                c.name.c_str(), c.rpm, static_cast<int>(c.rolling), c.rollingFriction, c.alphaCG, c.spinUp, c.record,
                c.fps, c.timeStep);
  return text;
}
}  // namespace

std::vector<DrumCase> standardDrumCases() {
  std::vector<DrumCase> cases(5);
  cases[0].name = "44rpm";
  cases[1].name = "98rpm";
  cases[1].rpm = 98.0;
  cases[2].name = "132rpm";
  cases[2].rpm = 132.0;
  cases[3].name = "44rpm-rolling-cdt";
  cases[3].rolling = dem::RollingModel::CDT;
  cases[3].rollingFriction = 0.3;
  cases[4].name = "98rpm-drag";
  cases[4].rpm = 98.0;
  cases[4].alphaCG = 90.0;
  return cases;
}

params::ParameterSet drumCaseParameters(const DrumCase& c) {
  params::ParameterSet set = params::plainModel();
  for (params::ContactParameters* pair : {&set.particleParticle, &set.wall, &set.endWalls}) {
    pair->rolling = c.rolling == dem::RollingModel::None ? pair->rolling : c.rolling;
    pair->rollingFriction = c.rolling == dem::RollingModel::None ? 0.0 : c.rollingFriction;
  }
  set.drag.alphaCG = c.alphaCG;
  set.drag.frame = params::AirFrame::Lab;
  return set;
}

twin::DrumConditions drumCaseConditions(const DrumCase& c, int threads) {
  twin::DrumConditions d;
  d.rpm = c.rpm;
  d.spinUp = c.spinUp;
  d.record = c.record;
  d.fps = c.fps;
  d.timeStep = c.timeStep;
  d.threads = threads;
  return d;
}

LiggghtsBed settleWithLiggghts(const fs::path& folder, long settleSteps) {
  const dem::DrumParameters drum;
  fs::remove_all(folder);
  fs::create_directories(folder);
  writeDrumMeshes(folder, drum.radius, drum.length, 240);
  runLiggghts(folder, deckFolder() / "drum_settle.in",
              {{"L", std::to_string(drum.length)},
               {"npart", std::to_string(dem::drumParticleCount(drum))},
               {"nsettle", std::to_string(settleSteps)},
               {"seed", std::to_string(drum.seed)}});
  const std::vector<DumpFrame> inserted = readDump(folder / "dump.insert");
  const std::vector<DumpFrame> settled = readDump(folder / "dump.settled");
  if (inserted.size() != 1 || settled.size() != 1)
    throw std::runtime_error("LIGGGHTS left no single inserted and settled frame in " + folder.string());
  return {inserted.front(), settled.front()};
}

drum::DrumAnalysis turnWithLiggghts(const fs::path& folder, const DrumCase& c, const DumpFrame& bed) {
  const dem::DrumParameters drum;
  fs::remove_all(folder);
  fs::create_directories(folder);
  writeDrumMeshes(folder, drum.radius, drum.length, 240);
  writeDataFile(folder / "bed.data", bed, drum.radius, drum.length, kDensity);
  const long every = std::max(1L, std::lround(1.0 / (c.fps * c.timeStep)));
  char dt[32];
  std::snprintf(dt, sizeof dt, "%.17g", c.timeStep);
  const int rolling = c.rolling == dem::RollingModel::CDT ? 1 : c.rolling == dem::RollingModel::EPSD2 ? 2 : 0;
  runLiggghts(folder, deckFolder() / "drum_rotate.in",
              {{"datafile", "bed.data"},
               {"L", std::to_string(drum.length)},
               {"rpm", std::to_string(c.rpm)},
               {"dt", dt},
               {"nspin", std::to_string(steps(c.spinUp, c.timeStep))},
               {"nrecord", std::to_string(steps(c.record, c.timeStep))},
               {"ndump", std::to_string(every)},
               {"rolling", std::to_string(rolling)},
               {"rmu", std::to_string(rolling ? c.rollingFriction : 0.0)},
               {"alpha", std::to_string(c.alphaCG)}});
  std::ofstream(folder / "case.txt") << describe(c);
  return analyzeLiggghtsRun(folder, c);
}

bool hasLiggghtsRun(const fs::path& folder, const DrumCase& c) {
  std::ifstream in(folder / "case.txt");
  if (!in) return false;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text == describe(c);
}

drum::DrumAnalysis analyzeLiggghtsRun(const fs::path& folder, const DrumCase& c) {
  const std::vector<DumpFrame> frames = readDump(folder / "dump.rotate");
  const twin::DrumConditions conditions = drumCaseConditions(c);
  const drum::DrumCamera camera = twin::defaultTwinCamera(conditions.radius);
  std::vector<cv::Mat> gray;
  long index = 0;
  for (const DumpFrame& f : frames) {
    dem::Snapshot s;
    for (const DumpAtom& a : f.atoms) {
      s.position.emplace_back(a.x, a.y, a.z);
      s.radius.push_back(a.radius);
    }
    gray.push_back(drum::toGray8(twin::renderTwinFrame(s, camera, index++)));
  }
  return twin::analyzeTwinFrames(gray, conditions, camera, "LIGGGHTS " + c.name);
}

void placeBed(dem::DrumScene& scene, const DumpFrame& bed) {
  if (scene.sim.particleCount() != bed.atoms.size())
    throw std::runtime_error("particle counts differ: " + std::to_string(scene.sim.particleCount()) + " here, " +
                             std::to_string(bed.atoms.size()) + " in the bed");
  for (std::size_t i = 0; i < bed.atoms.size(); ++i) {
    const DumpAtom& a = bed.atoms[i];
    scene.sim.setParticleState(static_cast<std::int64_t>(i), {a.x, a.y, a.z}, {a.vx, a.vy, a.vz}, {a.wx, a.wy, a.wz});
  }
}

twin::DrumTwinResult turnWithTwin(const DrumCase& c, const DumpFrame* bed, int threads) {
  const twin::DrumConditions conditions = drumCaseConditions(c, threads);
  twin::DrumTwinHooks hooks;
  if (bed) hooks.settled = [bed](dem::DrumScene& scene) { placeBed(scene, *bed); };
  return twin::runDrumTwin(drumCaseParameters(c), conditions, twin::defaultTwinCamera(conditions.radius), hooks);
}

}  // namespace powdertwin::reference
