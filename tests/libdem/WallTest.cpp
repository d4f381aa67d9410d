// SPDX-License-Identifier: Apache-2.0
// Walls: force-controlled lid, STL meshes (ASCII and binary) against the analytic plane,
// rotation validity, the live snapshot exchange.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "libdem/core/Errors.h"
#include "libdem/sim/SnapshotExchange.h"
#include "tests/libdem/DemTestSupport.h"
#include "tests/support/TestFolder.h"

using namespace powdertwin::dem;
using namespace powdertwin::dem::testing;
namespace fs = std::filesystem;

TEST(ForceControl, LidSettlesAtTheTargetLoad) {
  OneMaterial m = oneMaterial(props(0.5, 0.3));
  SimulationSettings s = quiet(2e-6);
  Simulation sim(m.table, s);
  const double r = 1e-3;
  sim.addParticle(Vec3(0, 0, r), r, m.id);
  sim.addWall(floorWall(m.id));
  Wall lid;
  lid.name = "lid";
  lid.geometry = PlaneWall{Vec3(0, 0, 2 * r + 2e-5), -Vec3::UnitZ()};
  lid.control = ForceControl{true, 0.05, 0.02, 1.0};
  const int k = sim.addWall(lid);
  sim.run(40000);
  EXPECT_NEAR(-sim.wallLoad(k).force.dot(-Vec3::UnitZ()), 0.05, 0.05 * 0.01);
  EXPECT_NEAR(sim.wallLoad(0).force.z(), -0.05, 0.05 * 0.01);  // the floor carries the same load
}

namespace {

void writeAsciiFloor(const fs::path& p, double half) {
  std::ofstream f(p);
  f << "solid floor\n";
  const auto tri = [&](double ax, double ay, double bx, double by, double cx, double cy) {
    f << " facet normal 0 0 1\n  outer loop\n   vertex " << ax << " " << ay << " 0\n   vertex " << bx << " " << by
      << " 0\n   vertex " << cx << " " << cy << " 0\n  endloop\n endfacet\n";
  };
  tri(-half, -half, half, -half, half, half);
  tri(-half, -half, half, half, -half, half);
  f << "endsolid floor\n";
}

void writeBinaryFloor(const fs::path& p, double half) {
  std::ofstream f(p, std::ios::binary);
  char header[80] = {};
  f.write(header, 80);
  const std::uint32_t n = 2;
  f.write(reinterpret_cast<const char*>(&n), 4);
  const float tris[2][12] = {{0, 0, 1, float(-half), float(-half), 0, float(half), float(-half), 0, float(half), float(half), 0},
                             {0, 0, 1, float(-half), float(-half), 0, float(half), float(half), 0, float(-half), float(half), 0}};
  for (const auto& t : tris) {
    f.write(reinterpret_cast<const char*>(t), sizeof t);
    const std::uint16_t attr = 0;
    f.write(reinterpret_cast<const char*>(&attr), 2);
  }
}

double restingForce(const WallGeometry& floor) {
  OneMaterial m = oneMaterial(props(0.5, 0.3));
  Simulation sim(m.table, quiet());
  sim.addParticle(Vec3(0.0003, -0.0002, 1e-3 - 1e-5), 1e-3, m.id);
  Wall w;
  w.name = "floor";
  w.geometry = floor;
  sim.addWall(w);
  sim.prepare();
  return sim.particles().force(0).z();
}

}  // namespace

TEST(TriangleMesh, AsciiAndBinaryStlFloorsPushLikeThePlane) {
  const fs::path dir = powdertwin::testing::testFolder();
  writeAsciiFloor(dir / "a.stl", 0.01);
  writeBinaryFloor(dir / "b.stl", 0.01);
  const TriangleMesh a = readStl(dir / "a.stl");
  const TriangleMesh b = readStl(dir / "b.stl");
  EXPECT_EQ(a.triangles.size(), 2u);
  EXPECT_EQ(b.triangles.size(), 2u);
  const double plane = restingForce(PlaneWall{Vec3::Zero(), Vec3::UnitZ()});
  EXPECT_GT(plane, 0.0);
  EXPECT_NEAR(restingForce(a) / plane, 1.0, 1e-9);
  EXPECT_NEAR(restingForce(b) / plane, 1.0, 1e-6);  // float vertices
}

TEST(TriangleMesh, TruncatedFilesAreNamedWithTheirPlace) {
  const fs::path dir = powdertwin::testing::testFolder();
  writeBinaryFloor(dir / "b.stl", 0.01);
  fs::resize_file(dir / "b.stl", 120);
  try {
    readStl(dir / "b.stl");
    FAIL();
  } catch (const FileFormatError& e) {
    EXPECT_NE(std::string(e.what()).find("b.stl:byte"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "a.stl") << "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 zero\n";
  try {
    readStl(dir / "a.stl");
    FAIL();
  } catch (const FileFormatError& e) {
    EXPECT_NE(std::string(e.what()).find("a.stl:4:"), std::string::npos) << e.what();
  }
}

TEST(WallMotion, RotationMustBeASymmetryOfTheWall) {
  OneMaterial m = oneMaterial(props(0.5, 0.3));
  Simulation sim(m.table, quiet());
  const int floor = sim.addWall(floorWall(m.id));
  WallMotion tilt;
  tilt.angularVelocity = Vec3(1, 0, 0);
  EXPECT_THROW(sim.setWallMotion(floor, tilt), ParameterError);
  WallMotion spin;
  spin.angularVelocity = Vec3(0, 0, 2);
  EXPECT_NO_THROW(sim.setWallMotion(floor, spin));
  const auto trough = annularTrough(Vec3::Zero(), Vec3::UnitZ(), 0.02, 0.05, 0.01, m.id);
  for (auto w : trough) {
    w.motion.angularVelocity = Vec3(0, 0, 1);
    EXPECT_NO_THROW(sim.addWall(w));
  }
}

TEST(SnapshotExchange, ViewerThreadGetsConsistentFrames) {
  SimulationSettings s = quiet(1e-6);
  s.gravity = Vec3(0, 0, -9.81);
  Simulation sim = boxOfParticles(props(0.5, 0.5), 4, s, 2);
  SnapshotExchange exchange;
  std::atomic<bool> done{false};
  std::size_t seen = 0;
  std::thread viewer([&] {
    Snapshot snap;
    while (!done.load()) {
      if (exchange.takeLatest(snap)) {
        EXPECT_EQ(snap.position.size(), 64u);
        EXPECT_EQ(snap.radius.size(), 64u);
        ++seen;
      }
      std::this_thread::yield();
    }
  });
  RunControl c;
  c.progressInterval = 50;
  c.progress = [&](std::int64_t, std::int64_t) { exchange.publish(sim); };
  sim.run(1000, c);
  done = true;
  viewer.join();
  Snapshot last;
  exchange.takeLatest(last);
  EXPECT_GE(seen + (last.position.empty() ? 0u : 1u), 1u);
}
