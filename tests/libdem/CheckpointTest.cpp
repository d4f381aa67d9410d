// SPDX-License-Identifier: Apache-2.0
// Checkpoints continue bit-identically; trajectories hold what was simulated.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>

#include "libdem/core/Errors.h"
#include "libdem/io/Trajectory.h"
#include "tests/libdem/DemTestSupport.h"
#include "tests/libdem/MeshTestSupport.h"
#include "tests/support/TestFolder.h"

using namespace powdertwin::dem;
using namespace powdertwin::dem::testing;
namespace fs = std::filesystem;

namespace {

Simulation scene(int threads) {
  PairProperties p = props(0.5, 0.5, 0.4);
  p.rolling = RollingModel::EPSD2;
  p.rollingFriction = 0.1;
  SimulationSettings s = quiet(2e-6);
  s.gravity = Vec3(0, 0, -9.81);
  s.threads = threads;
  Simulation sim = boxOfParticles(p, 5, s, 5);
  WallMotion spin;
  spin.angularVelocity = Vec3(0, 0, 3.0);
  spin.origin = Vec3(5.5e-3, 5.5e-3, 0);
  sim.setWallMotion(0, WallMotion{});
  sim.setWallMotion(4, spin);  // the floor (normal +z) turns about its normal
  return sim;
}

}  // namespace

TEST(Checkpoint, ContinuesBitIdentically) {
  const fs::path dir = powdertwin::testing::testFolder();
  for (int threads : {1, 2}) {
    Simulation straight = scene(threads);
    const int steps = threads == 1 ? 600 : 300;  // two threads: kept short for busy CI machines
    straight.run(steps);
    straight.saveCheckpoint(dir / "mid.ck", "meta text");
    straight.run(steps);

    Simulation resumed = scene(threads);
    resumed.loadCheckpoint(dir / "mid.ck");
    EXPECT_EQ(resumed.stepCount(), steps);
    resumed.run(steps);

    const Snapshot a = straight.snapshot(), b = resumed.snapshot();
    ASSERT_EQ(a.position.size(), b.position.size());
    for (std::size_t i = 0; i < a.position.size(); ++i) {
      ASSERT_EQ(a.position[i], b.position[i]) << "threads " << threads << " particle " << i;
      ASSERT_EQ(a.velocity[i], b.velocity[i]) << "threads " << threads << " particle " << i;
      ASSERT_EQ(a.angularVelocity[i], b.angularVelocity[i]) << "threads " << threads << " particle " << i;
    }
    for (int w = 0; w < straight.wallCount(); ++w) ASSERT_EQ(a.walls[w].force, b.walls[w].force);
    EXPECT_EQ(Simulation::readCheckpointMetadata(dir / "mid.ck"), "meta text");
  }
}

TEST(Checkpoint, ContinuesBitIdenticallyWithMovingMeshes) {
  // A turning barred trough and a force-controlled lid: the meshes' poses, the several
  // contacts per particle and their features all come back.
  const fs::path dir = powdertwin::testing::testFolder();
  const auto build = [](int threads) {
    MiniShearCell cell = miniShearCell(1, 0.2, threads);
    WallMotion turn = cell.sim.wall(cell.trough).motion;
    turn.angularVelocity = Vec3(0, 0, 3.0);
    cell.sim.setWallMotion(cell.trough, turn);
    return cell;
  };
  for (int threads : {1, 2}) {
    MiniShearCell straight = build(threads);
    straight.sim.run(1500);
    straight.sim.saveCheckpoint(dir / "mid.ck", "");
    straight.sim.run(500);
    MiniShearCell resumed = build(threads);
    resumed.sim.loadCheckpoint(dir / "mid.ck");
    resumed.sim.run(500);
    const Snapshot a = straight.sim.snapshot(), b = resumed.sim.snapshot();
    for (std::size_t i = 0; i < a.position.size(); ++i) {
      ASSERT_EQ(a.position[i], b.position[i]) << "threads " << threads << " particle " << i;
      ASSERT_EQ(a.angularVelocity[i], b.angularVelocity[i]) << "threads " << threads << " particle " << i;
    }
    for (int w = 0; w < straight.sim.wallCount(); ++w) {
      ASSERT_EQ(a.walls[w].force, b.walls[w].force);
      ASSERT_EQ(a.walls[w].torque, b.walls[w].torque);
    }
    const auto& pa = std::get<TriangleMesh>(straight.sim.wall(straight.trough).geometry).pose;
    const auto& pb = std::get<TriangleMesh>(resumed.sim.wall(resumed.trough).geometry).pose;
    ASSERT_EQ(pa.matrix(), pb.matrix());
    ASSERT_EQ(straight.sim.wall(straight.lid).motion.origin, resumed.sim.wall(resumed.lid).motion.origin);
  }
}

TEST(Checkpoint, TruncatedOrForeignFilesAreRefusedByName) {
  const fs::path dir = powdertwin::testing::testFolder();
  Simulation sim = scene(1);
  sim.run(10);
  sim.saveCheckpoint(dir / "good.ck", "");
  const auto size = fs::file_size(dir / "good.ck");
  fs::copy_file(dir / "good.ck", dir / "cut.ck");
  fs::resize_file(dir / "cut.ck", size / 2);
  Simulation other = scene(1);
  try {
    other.loadCheckpoint(dir / "cut.ck");
    FAIL() << "a truncated checkpoint was accepted";
  } catch (const FileFormatError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.ck"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "text.ck") << "hello";
  EXPECT_THROW(other.loadCheckpoint(dir / "text.ck"), FileFormatError);
  // A checkpoint of a different set-up is refused, not half-loaded.
  OneMaterial m = oneMaterial(props(0.5, 0.5));
  Simulation small(m.table, quiet());
  small.addParticle(Vec3::Zero(), 1e-3, m.id);
  EXPECT_THROW(small.loadCheckpoint(dir / "good.ck"), FileFormatError);
}

TEST(Checkpoint, ASetUpThatDiffersInOneParticleIsRefusedNamingIt) {
  // Same counts everywhere, one radius different: the state would load and run, wrongly.
  const fs::path dir = powdertwin::testing::testFolder();
  const auto build = [](double lastRadius) {
    OneMaterial m = oneMaterial(props(0.5, 0.5));
    Simulation sim(m.table, quiet());
    sim.addWall(floorWall(m.id));
    sim.addParticle(Vec3(0, 0, 1e-3), 1e-3, m.id);
    sim.addParticle(Vec3(3e-3, 0, 1e-3), lastRadius, m.id);
    return sim;
  };
  Simulation a = build(1e-3);
  a.run(5);
  a.saveCheckpoint(dir / "a.ck", "");
  Simulation same = build(1e-3);
  EXPECT_NO_THROW(same.loadCheckpoint(dir / "a.ck"));
  Simulation other = build(1.2e-3);
  try {
    other.loadCheckpoint(dir / "a.ck");
    FAIL() << "a checkpoint of another set-up was accepted";
  } catch (const FileFormatError& e) {
    EXPECT_NE(std::string(e.what()).find("particle 1: material or radius differs"), std::string::npos) << e.what();
  }
  EXPECT_EQ(other.stepCount(), 0);  // nothing of it was taken
}

TEST(Trajectory, FramesHoldTheSnapshotsAndXdmfPointsAtThem) {
  const fs::path dir = powdertwin::testing::testFolder();
  Simulation sim = scene(1);
  TrajectoryInfo info;
  info.parameters = "{\"test\": 1}";
  info.seed = 5;
  info.timeStep = sim.timeStep();
  for (int w = 0; w < sim.wallCount(); ++w) info.wallNames.push_back(sim.wall(w).name);
  Snapshot last;
  {
    sim.prepare();
    TrajectoryWriter writer(dir / "t.h5", info, sim.snapshot());
    for (int f = 0; f < 3; ++f) {
      sim.run(100);
      last = sim.snapshot();
      writer.writeFrame(last);
    }
    writer.close();
    EXPECT_EQ(writer.frames(), 3u);
  }
  const hid_t file = H5Fopen((dir / "t.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t set = H5Dopen2(file, "/frames/000002/position", H5P_DEFAULT);
  ASSERT_GE(set, 0);
  std::vector<double> pos(3 * last.position.size());
  ASSERT_GE(H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, pos.data()), 0);
  for (std::size_t i = 0; i < last.position.size(); ++i)
    for (int k = 0; k < 3; ++k) ASSERT_EQ(pos[3 * i + static_cast<std::size_t>(k)], last.position[i][k]);
  H5Dclose(set);
  const hid_t forces = H5Dopen2(file, "/walls/force", H5P_DEFAULT);
  ASSERT_GE(forces, 0);
  std::vector<double> wf(3 * 6 * 3);
  ASSERT_GE(H5Dread(forces, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, wf.data()), 0);
  EXPECT_EQ(wf[2 * 18 + 4 * 3 + 2], last.walls[4].force.z());
  H5Dclose(forces);
  H5Fclose(file);
  const std::string x = trajectoryXdmf("t.h5", last.position.size(), {0.0, 1.0, 2.0});
  EXPECT_NE(x.find("t.h5:/frames/000002/position"), std::string::npos);
  EXPECT_NE(x.find("NumberOfElements=\"125\""), std::string::npos);
}
