// SPDX-License-Identifier: Apache-2.0
// Moving meshes: a turning mesh carries its geometry round (bars push particles on a
// frictionless floor), a fast bar does not tunnel through a particle between list builds, a
// force-controlled mesh lid settles at its load, a sheared bed stays inside its barred cell,
// and what cannot be done is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "libdem/core/Errors.h"
#include "tests/libdem/DemTestSupport.h"
#include "tests/libdem/MeshTestSupport.h"

using namespace powdertwin::dem;
using namespace powdertwin::dem::testing;

TEST(MeshPose, TurnsAboutAnAxisThroughThePivot) {
  MeshPose pose;
  const Vec3 pivot(0.01, 0.02, 0.0);
  for (int k = 0; k < 1000; ++k) pose.turn(Vec3::UnitZ(), 0.5 * std::numbers::pi / 1000, pivot);
  // A quarter turn about z through the pivot takes (0.02, 0.02, 0.005) to (0.01, 0.03, 0.005).
  EXPECT_LT((pose.toWorld(Vec3(0.02, 0.02, 0.005)) - Vec3(0.01, 0.03, 0.005)).norm(), 1e-15);
  EXPECT_LT((pose.toMesh(Vec3(0.01, 0.03, 0.005)) - Vec3(0.02, 0.02, 0.005)).norm(), 1e-15);
}

namespace {

// A floor with four radial bars turning about +z; the particles sit just ahead of the bars on
// a frictionless floor between two rims. Returns how far (rad) the slowest particle went round.
double barsCarryParticles(double turn) {
  MaterialTable table;
  const int grain = table.add({"grain", 5e6, 0.3, 4700.0});
  const int wall = table.add({"wall", 5e6, 0.3, 4700.0});
  table.setPair(grain, grain, props(0.5, 0.5));
  table.setPair(grain, wall, props(0.5, 0.0));  // frictionless: only the bars can push
  table.setPair(wall, wall, props(0.5, 0.0));
  SimulationSettings s;
  s.timeStep = 2e-5;
  Simulation sim(table, s);
  TriangleMesh m;
  addAnnulus(m, 0.004, 0.02, 0.0, 32, true);
  for (int k = 0; k < 4; ++k) addRadialBar(m, k * std::numbers::pi / 2, 0.005, 0.019, 0.002, 0.0, 0.003);
  Wall floor;
  floor.name = "barred floor";
  floor.geometry = m;
  floor.material = wall;
  const double omega = 3.0;
  floor.motion.angularVelocity = Vec3(0, 0, omega);
  const int f = sim.addWall(floor);
  Wall rim;
  rim.name = "rim";
  rim.material = wall;
  rim.geometry = CylinderWall{Vec3::Zero(), Vec3::UnitZ(), 0.02, true};
  sim.addWall(rim);
  rim.name = "core";
  rim.geometry = CylinderWall{Vec3::Zero(), Vec3::UnitZ(), 0.004, false};
  sim.addWall(rim);
  const double r = 1e-3, start = 15.0 * std::numbers::pi / 180.0;
  for (int k = 0; k < 4; ++k) {
    const double a = k * std::numbers::pi / 2 + start;
    sim.addParticle(Vec3(0.012 * std::cos(a), 0.012 * std::sin(a), r), r, grain);
  }
  const auto steps = static_cast<std::int64_t>(std::lround(turn / omega / s.timeStep));
  sim.run(steps);
  // The mesh itself has turned.
  const auto& pose = std::get<TriangleMesh>(sim.wall(f).geometry).pose;
  EXPECT_NEAR(std::atan2(pose.matrix()(1, 0), pose.matrix()(0, 0)), static_cast<double>(steps) * omega * s.timeStep,
              1e-9);
  const Snapshot snap = sim.snapshot();
  double slowest = 1e300;
  for (int k = 0; k < 4; ++k) {
    const Vec3& x = snap.position[static_cast<std::size_t>(k)];
    const double rho = std::hypot(x.x(), x.y());
    EXPECT_GT(rho, 0.004);
    EXPECT_LT(rho, 0.02);
    EXPECT_GT(x.z(), 0.0);
    double went = std::atan2(x.y(), x.x()) - (k * std::numbers::pi / 2 + start);
    went = std::remainder(went, 2 * std::numbers::pi);
    slowest = std::min(slowest, went);
  }
  return slowest;
}

}  // namespace

TEST(MovingMesh, TurningBarsCarryParticlesRound) {
  // The floor is frictionless, so a mesh that only slid its surface (a conveyor belt) would
  // leave the particles where they are; moving bars push them round.
  const double turn = std::numbers::pi / 2;
  EXPECT_GT(barsCarryParticles(turn), turn - 20.0 * std::numbers::pi / 180.0);
}

TEST(MovingMesh, FastBarDoesNotTunnelThroughARestingParticle) {
  // The particle starts far from the bar (not a wall candidate). The bar's tip moves 0.06 mm per
  // step, more than half the skin (0.05 mm): the list is rebuilt as the farthest point of the
  // mesh travels, so the particle becomes a candidate in time and is struck, not passed through.
  OneMaterial m = oneMaterial(props(0.5, 0.3));
  SimulationSettings s = quiet(2e-5);
  s.skin = 0.1e-3;
  Simulation sim(m.table, s);
  TriangleMesh bar;
  addBox(bar, Vec3(0.0, -0.5e-3, -0.002), Vec3(0.03, 0.5e-3, 0.002));
  Wall w;
  w.name = "paddle";
  w.geometry = bar;
  w.motion.angularVelocity = Vec3(0, 0, 100.0);
  sim.addWall(w);
  const double a = 60.0 * std::numbers::pi / 180.0;
  sim.addParticle(Vec3(0.005 * std::cos(a), 0.005 * std::sin(a), 0.0), 1e-3, m.id);
  double deepest = 0.0;
  for (int k = 0; k < 700; ++k) {
    sim.step();
    MeshContact c[kMaxMeshContacts];
    const int n = meshContacts(std::get<TriangleMesh>(sim.wall(0).geometry), sim.particles().position(0), 1e-3, c);
    for (int q = 0; q < n; ++q) deepest = std::max(deepest, 1e-3 - c[q].distance);
  }
  const Vec3 x = sim.snapshot().position[0];
  EXPECT_GT(sim.snapshot().velocity[0].norm(), 0.3);  // struck and thrown
  EXPECT_GT(std::atan2(x.y(), x.x()), a);              // ahead of the bar, not left behind it
  EXPECT_LT(deepest, 0.15e-3);                          // never deep inside the bar
  EXPECT_GT(sim.neighbourBuilds(), 100u);
}

TEST(MovingMesh, ForceControlledMeshLidSettlesAtTheTargetLoadAndTurnsIfAsked) {
  for (const double spin : {0.0, 2.0}) {
    OneMaterial m = oneMaterial(props(0.5, 0.3));
    Simulation sim(m.table, quiet(2e-6));
    const double r = 1e-3;
    sim.addParticle(Vec3(0, 0, r), r, m.id);
    sim.addWall(floorWall(m.id));
    TriangleMesh plate;
    addQuad(plate, Vec3(-0.005, -0.005, 0), Vec3(-0.005, 0.005, 0), Vec3(0.005, 0.005, 0), Vec3(0.005, -0.005, 0));
    plate.pose = MeshPose(Eigen::Quaterniond::Identity(), Vec3(0, 0, 2 * r + 2e-5));
    Wall lid;
    lid.name = "lid";
    lid.geometry = plate;
    lid.motion.origin = Vec3(0, 0, 2 * r + 2e-5);
    lid.motion.angularVelocity = Vec3(0, 0, spin);
    lid.control = ForceControl{true, 0.05, 0.02, 1.0, -Vec3::UnitZ()};
    const int k = sim.addWall(lid);
    sim.run(40000);
    EXPECT_NEAR(-sim.wallLoad(k).force.dot(-Vec3::UnitZ()), 0.05, 0.05 * 0.01) << "spin " << spin;
    EXPECT_NEAR(sim.wallLoad(0).force.z(), -0.05, 0.05 * 0.01) << "spin " << spin;
    const auto& pose = std::get<TriangleMesh>(sim.wall(k).geometry).pose;
    EXPECT_NEAR(pose.translation().z(), sim.wall(k).motion.origin.z(), 1e-15);
    EXPECT_NEAR(std::atan2(pose.matrix()(1, 0), pose.matrix()(0, 0)),
                std::remainder(spin * 40000 * 2e-6, 2 * std::numbers::pi), 1e-9);
  }
}

TEST(MovingMesh, ShearedBedStaysInsideItsBarredCell) {
  MiniShearCell cell = miniShearCell(3, 0.4);
  Simulation& sim = cell.sim;
  sim.run(8000);  // the bed settles, the lid comes down onto it
  const double load = sim.wallLoad(cell.lid).force.z();  // the bed pushes the lid up
  EXPECT_NEAR(load / 0.4, 1.0, 0.15);
  WallMotion turn = sim.wall(cell.trough).motion;
  turn.angularVelocity = Vec3(0, 0, 2.0);
  sim.setWallMotion(cell.trough, turn);
  const double lidBefore = sim.wall(cell.lid).motion.origin.z();
  double lidTorque = 0.0;
  const int steps = 5000;
  for (int k = 0; k < steps; ++k) {
    sim.step();
    lidTorque += sim.wallLoad(cell.lid).torque.z() / steps;
  }
  const Snapshot snap = sim.snapshot();
  const double lid = sim.wall(cell.lid).motion.origin.z();
  for (std::size_t i = 0; i < snap.position.size(); ++i) {
    const Vec3& x = snap.position[i];
    const double rho = std::hypot(x.x(), x.y());
    ASSERT_GT(rho, cell.rIn) << "particle " << i << " went through the inner wall";
    ASSERT_LT(rho, cell.rOut) << "particle " << i << " went through the outer wall";
    ASSERT_GT(x.z(), 0.0) << "particle " << i << " went through the floor";
    ASSERT_LT(x.z(), lid) << "particle " << i << " went through the lid";
  }
  // The trough turns the bed and the bed drags the held lid along: a torque about +z on it.
  EXPECT_GT(lidTorque, 0.0);
  int most = 0;  // where bars meet the floor or the walls a particle touches two faces at once
  for (std::size_t i = 0; i < snap.position.size(); ++i)
    most = std::max(most, sim.wallContactCount(cell.trough, static_cast<std::int64_t>(i)));
  EXPECT_GE(most, 2);
  EXPECT_LT(std::fabs(lid - lidBefore), 0.002);  // the bed dilates a little under shear, no more
}

TEST(MovingMesh, UnsupportedMotionAndControlAreRefused) {
  OneMaterial m = oneMaterial(props(0.5, 0.3));
  Simulation sim(m.table, quiet());
  Wall tube;
  tube.name = "tube";
  tube.geometry = CylinderWall{};
  tube.control = ForceControl{true, 1.0, 0.01, 1.0};
  EXPECT_THROW(sim.addWall(tube), ParameterError);
  Wall plane = floorWall(m.id);
  plane.control = ForceControl{true, 1.0, 0.01, 1.0, Vec3::UnitX()};
  EXPECT_THROW(sim.addWall(plane), ParameterError);
  plane.control.axis = Vec3::UnitZ();
  EXPECT_NO_THROW(sim.addWall(plane));
  TriangleMesh plate;
  addQuad(plate, Vec3(0, 0, 0), Vec3(1e-2, 0, 0), Vec3(1e-2, 1e-2, 0), Vec3(0, 1e-2, 0));
  Wall mesh;
  mesh.name = "plate";
  mesh.geometry = plate;
  mesh.control = ForceControl{true, 1.0, 0.01, 1.0};  // no axis
  try {
    sim.addWall(mesh);
    FAIL() << "a force-controlled mesh without an axis was accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("'plate'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("axis"), std::string::npos) << e.what();
  }
  mesh.control.axis = Vec3(0, 0, -1);
  mesh.motion.angularVelocity = Vec3(0.3, 0.0, 1.0);  // a mesh may turn about any axis
  EXPECT_NO_THROW(sim.addWall(mesh));
  TriangleMesh sliver = plate;
  sliver.triangles.push_back({Vec3(0, 0, 0), Vec3(1e-3, 0, 0), Vec3(2e-3, 0, 0)});
  mesh.geometry = sliver;
  EXPECT_THROW(sim.addWall(mesh), ParameterError);
}
