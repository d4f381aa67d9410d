// SPDX-License-Identifier: Apache-2.0
// Every exported deck runs in the real engine (Debian's liggghts and lammps), and what it writes
// reads back through the same readers as the twins' output; the exported drum at 44 rpm, run for
// 1.2 s of rotation by LIGGGHTS and by LAMMPS (0.7 s recorded; CI's length, the 2 s run is in
// docs/scale-out.md), agrees with the embedded twin on the time-averaged centroid within 2 % of
// the radius. The engines' runs go through exchange::runEngine, the
// launcher of the --backend path (no shell, own process group, log tail on failure).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "libanalysis/export/DrumDeck.h"
#include "libanalysis/export/DrumDumpAnalysis.h"
#include "libanalysis/export/EngineRun.h"
#include "libanalysis/export/EngineShearRecord.h"
#include "libanalysis/export/ShearCellDeck.h"
#include "tests/support/TestFolder.h"

using namespace powdertwin;
namespace fs = std::filesystem;
using exchange::Engine;

namespace {

// A folder the deck writer makes (it is not there yet).
fs::path freshFolder(const std::string& name) { return powdertwin::testing::testFolder() / name; }

bool have(Engine e) { return !exchange::engineExecutable(e).empty(); }

// A set that uses every branch of the drum deck: two size classes, rolling resistance,
// cohesion, air drag turning with the drum.
params::ParameterSet everyEffect() {
  params::ParameterSet set = params::plainModel();
  set.particles.sizes = {{0.0018, 0.5}, {0.0022, 0.5}};
  set.particleParticle.rollingFriction = 0.2;
  set.particleParticle.cohesionEnergyDensity = 300.0;
  set.drag.alphaCG = 100.0;
  set.drag.frame = params::AirFrame::Drum;
  return set;
}

void runsAFewHundredSteps(Engine engine, int ranks) {
  const fs::path dir = freshFolder(std::string(exchange::engineName(engine)) + "-drum-" + std::to_string(ranks));
  const params::ParameterSet set = everyEffect();
  twin::DrumConditions c;
  const exchange::ExportedDeck d = exchange::exportDrumDeck(engine, set, c, dir);
  exchange::EngineLaunch l{engine, dir, d.deck, ranks, {{"nsettle", "100"}, {"nspin", "100"}, {"nrec", "200"}, {"nout", "100"}}};
  exchange::runEngine(l);
  const exchange::ImportedDrumRun run =
      exchange::analyzeDrumDumps({dir / d.dump}, c, twin::defaultTwinCamera(c.radius), d.timeStep);
  EXPECT_EQ(run.frames, 3);
  EXPECT_EQ(static_cast<std::int64_t>(run.particles), d.particles) << "particles left the drum";
  EXPECT_NEAR(run.lastTime - run.firstTime, 200 * d.timeStep, 1e-12);
}

// The centroid of the engine's 1.2 s at 44 rpm against the twin's, both through the same camera.
void agreesWithTheTwinAt44Rpm(Engine engine) {
  const fs::path dir = freshFolder(std::string(exchange::engineName(engine)) + "-44rpm");
  const params::ParameterSet set = params::plainModel();
  twin::DrumConditions c;
  c.rpm = 44.0;
  c.spinUp = 0.5;
  c.record = 0.7;
  const exchange::ExportedDeck d = exchange::exportDrumDeck(engine, set, c, dir);
  const auto r = exchange::runEngine({engine, dir, d.deck, 1, {}});
  const drum::DrumCamera camera = twin::defaultTwinCamera(c.radius);
  const exchange::ImportedDrumRun theirs = exchange::analyzeDrumDumps({dir / d.dump}, c, camera, d.timeStep);
  // Both engines are held to one twin run (the same set, conditions and camera).
  static const twin::DrumTwinResult ours = twin::runDrumTwin(set, c, camera);
  const double dx = theirs.analysis.centroidR.x - ours.analysis.centroidR.x;
  const double dy = theirs.analysis.centroidR.y - ours.analysis.centroidR.y;
  std::printf("%s: centroid (%.4f, %.4f) R in %.1f s, twin (%.4f, %.4f) R in %.1f s: %.2f %% of R apart\n",
              exchange::engineName(engine), theirs.analysis.centroidR.x, theirs.analysis.centroidR.y, r.wallSeconds,
              ours.analysis.centroidR.x, ours.analysis.centroidR.y, ours.wallSeconds, 100.0 * std::hypot(dx, dy));
  EXPECT_EQ(theirs.frames, ours.frames);
  EXPECT_LT(std::hypot(dx, dy), 0.02);
}

}  // namespace

TEST(ExportedDeck, DrumRunsInLiggghts) {
  if (!have(Engine::Liggghts)) GTEST_SKIP() << "liggghts is not installed (Debian package liggghts)";
  runsAFewHundredSteps(Engine::Liggghts, 1);
}

TEST(ExportedDeck, DrumRunsInLammps) {
  if (!have(Engine::Lammps)) GTEST_SKIP() << "lammps is not installed (Debian package lammps)";
  runsAFewHundredSteps(Engine::Lammps, 1);
}

TEST(ExportedDeck, DrumRunsOnTwoRanks) {
  if (!have(Engine::Liggghts) || exchange::mpirunExecutable().empty())
    GTEST_SKIP() << "liggghts or mpirun is not installed (Debian packages liggghts, openmpi-bin)";
  runsAFewHundredSteps(Engine::Liggghts, 2);
  if (!have(Engine::Lammps)) GTEST_SKIP() << "lammps is not installed (Debian package lammps)";
  runsAFewHundredSteps(Engine::Lammps, 2);
}

namespace {
void shearCellRunsTheProtocol(Engine engine) {
  const fs::path dir = freshFolder(std::string("shear-") + exchange::engineName(engine));
  const params::ParameterSet set = params::plainModel();
  twin::ShearCellSetup s;
  s.particles = 1200;
  s.wallHeight = 0.012;
  s.fractions = {0.5};
  const exchange::ExportedDeck d = exchange::exportShearCellDeck(engine, set, s, dir);
  // Every phase a few samples of 3 ms long (the lid's way down 0.12 s): the whole protocol's flow
  // in about 7,000 steps.
  exchange::runEngine({engine, dir, d.deck, 1,
                       {{"ns", "100"}, {"nsettle_max", "5"}, {"nconsol_max", "40"}, {"nwin", "2"}, {"npre_min", "1"},
                        {"npre_max", "2"}, {"nshear_max", "4"}, {"nrelax_min", "1"}, {"nrelax_max", "2"},
                        {"nrelieve_max", "2"}, {"npeak_after", "1"}}});
  const dem::ShearCellParameters p = twin::shearCellParameters(set, s);
  const shear::ShearSeries series =
      exchange::readEngineShearRecord(dir / exchange::kShearRecordFile, dem::shearCellArea(p), dem::shearCellTorqueArm(p));
  int pre = 0, shearing = 0;
  for (auto ph : series.phase) pre += ph == shear::ShearPhase::PreShear, shearing += ph == shear::ShearPhase::ShearToFailure;
  EXPECT_GE(pre, 4) << "two pre-shears of a window or two";
  EXPECT_GE(shearing, 1);
  EXPECT_GT(series.normalStress.back(), 0.0) << "the lid never reached the bed";
  EXPECT_LT(series.lidHeight.back(), s.wallHeight);
  for (std::size_t i = 1; i < series.size(); ++i) ASSERT_GT(series.time[i], series.time[i - 1]) << "a sample twice";
}
}  // namespace

TEST(ExportedDeck, ShearCellRunsTheProtocolInLiggghts) {
  if (!have(Engine::Liggghts)) GTEST_SKIP() << "liggghts is not installed (Debian package liggghts)";
  shearCellRunsTheProtocol(Engine::Liggghts);
}

TEST(ExportedDeck, ShearCellRunsTheProtocolInLammps) {
  if (!have(Engine::Lammps)) GTEST_SKIP() << "lammps is not installed (Debian package lammps)";
  shearCellRunsTheProtocol(Engine::Lammps);
}

TEST(ExportedDeck, FailureReportsTheLogAndCancelStopsTheEngine) {
  if (!have(Engine::Liggghts)) GTEST_SKIP() << "liggghts is not installed (Debian package liggghts)";
  const fs::path dir = freshFolder("failing");
  fs::create_directories(dir);
  std::ofstream(dir / "bad.in") << "units si\natom_style granular\nno_such_command 1 2 3\n";
  try {
    exchange::runEngine({Engine::Liggghts, dir, "bad.in", 1, {}});
    FAIL() << "a failing deck was reported as run";
  } catch (const exchange::EngineError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_command"), std::string::npos) << e.what();
  }
  // A long run, cancelled after a second: it returns promptly, cancelled.
  const exchange::ExportedDeck d = exchange::exportDrumDeck(Engine::Liggghts, params::plainModel(), {}, dir / "long");
  std::atomic<bool> cancel{false};
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::seconds(1));
    cancel = true;
  });
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = exchange::runEngine({Engine::Liggghts, dir / "long", d.deck, 1, {{"nrec", "100000000"}}, &cancel});
  stopper.join();
  EXPECT_TRUE(r.cancelled);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
}

TEST(ExportedDeck, DrumAt44RpmAgreesWithTheTwinInLiggghts) {
  if (!have(Engine::Liggghts)) GTEST_SKIP() << "liggghts is not installed (Debian package liggghts)";
  agreesWithTheTwinAt44Rpm(Engine::Liggghts);
}

TEST(ExportedDeck, DrumAt44RpmAgreesWithTheTwinInLammps) {
  if (!have(Engine::Lammps)) GTEST_SKIP() << "lammps is not installed (Debian package lammps)";
  agreesWithTheTwinAt44Rpm(Engine::Lammps);
}
