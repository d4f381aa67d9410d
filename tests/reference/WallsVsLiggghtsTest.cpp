// SPDX-License-Identifier: Apache-2.0
// Wall contacts against LIGGGHTS 3.8 on small problems of our own (the deck
// tests/reference/liggghts/spheres_wall.in run inside the test, and the DEM core on the same
// state): an oblique, spinning impact on a plane (primitive wall) and on the same plane as a
// triangle mesh, a sphere sliding into rolling on a mesh floor, an impact on a convex edge of a
// mesh bar, a sphere rolling into the corner of a bar and the floor, a sphere pushed round by a
// bar of a turning mesh (LIGGGHTS `move/mesh rotate`): all agree to round-off. A sphere rolling
// over a convex edge between two facets agrees up to the edge and parts there, where LIGGGHTS
// counts one contact twice (the test says by how much).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "tests/libdem/MeshTestSupport.h"
#include "tests/reference/SpheresWallRun.h"

namespace powdertwin::reference {
namespace {

constexpr double kR = 1e-3;

class WallsVsLiggghts : public ::testing::Test {
 protected:
  void SetUp() override {
    if (liggghtsExecutable().empty()) GTEST_SKIP() << "LIGGGHTS 3.8 (Debian package liggghts) is not installed";
  }

  static Deviation compare(const SpheresWallCase& c, std::vector<DumpFrame>* engine = nullptr) {
    const auto theirs = runInLiggghts(c);
    const auto ours = runInEngine(c);
    const Deviation d = largestDeviation(ours, theirs);
    std::cout << c.name << ": largest deviation from LIGGGHTS over " << ours.size() << " frames: position "
              << d.position << " m, velocity " << d.velocity << " m/s, spin " << d.spin << " rad/s\n";
    if (engine) *engine = ours;
    return d;
  }
};

dem::TriangleMesh floorMesh(double half) {
  dem::TriangleMesh m;
  dem::testing::addQuad(m, dem::Vec3(-half, -half, 0), dem::Vec3(half, -half, 0), dem::Vec3(half, half, 0),
                        dem::Vec3(-half, half, 0));
  return m;
}

SpheresWallCase impactCase(const std::string& name, bool mesh) {
  SpheresWallCase c;
  c.name = name;
  c.friction = 0.3;
  c.mesh = mesh;
  if (mesh) c.wallMesh = floorMesh(0.01);
  c.spheres.push_back({1, kR, 4700.0, dem::Vec3(0.0003, -0.0002, kR + 2e-5), dem::Vec3(0.3, 0.1, -0.5),
                       dem::Vec3(10, -20, 30)});
  c.timeStep = 1e-6;
  c.steps = 800;  // the contact lasts about 450 steps
  c.every = 40;
  return c;
}

// Spin changes by the friction impulse over a contact time: here tens of rad/s.
void expectSameImpact(const Deviation& d, const std::vector<DumpFrame>& ours) {
  EXPECT_GT(ours.back().atoms[0].vz, 0.1);  // it bounced
  EXPECT_LT(d.position, 1e-12);
  EXPECT_LT(d.velocity, 1e-9);  // of 0.5 m/s
  EXPECT_LT(d.spin, 1e-6);      // of tens of rad/s
}

}  // namespace

TEST_F(WallsVsLiggghts, ObliqueSpinningImpactOnAPlane) {
  std::vector<DumpFrame> ours;
  const Deviation d = compare(impactCase("impact-plane", false), &ours);
  expectSameImpact(d, ours);
}

TEST_F(WallsVsLiggghts, ObliqueSpinningImpactOnAMeshPlane) {
  std::vector<DumpFrame> ours;
  const Deviation d = compare(impactCase("impact-mesh", true), &ours);
  expectSameImpact(d, ours);
}

TEST_F(WallsVsLiggghts, SphereSlidesIntoRollingOnAMeshFloor) {
  SpheresWallCase c;
  c.name = "slide-mesh";
  c.mesh = true;
  c.wallMesh = floorMesh(0.02);
  c.gravity = -9.81;
  c.friction = 0.2;
  const dem::Material m{"p", 5e6, 0.3, 4700};
  const double weight = 4700 * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR * 9.81;
  const double delta = std::pow(weight / (4.0 / 3.0 * dem::effectiveYoungModulus(m, m) * std::sqrt(kR)), 2.0 / 3.0);
  c.spheres.push_back(
      {1, kR, 4700.0, dem::Vec3(-0.005, 0.001, kR - delta), dem::Vec3(0.2, 0.05, 0), dem::Vec3::Zero()});
  c.steps = 20000;
  c.every = 1000;
  std::vector<DumpFrame> ours;
  const Deviation d = compare(c, &ours);
  // Sliding ends after 2/7 v0 / (mu g) = 30 ms: rolling at 5/7 of the start speed by the end.
  EXPECT_NEAR(std::hypot(ours.back().atoms[0].vx, ours.back().atoms[0].vy) / std::hypot(0.2, 0.05), 5.0 / 7.0, 0.01);
  EXPECT_LT(d.position, 1e-12);
  EXPECT_LT(d.velocity, 1e-9);
  EXPECT_LT(d.spin, 1e-6);
}

TEST_F(WallsVsLiggghts, ImpactOnAConvexEdgeOfAMeshBar) {
  // A sphere falls obliquely onto the top edge of a bar (a closed box): the contact is at the
  // edge (one contact, normal from the edge to the centre), then it rolls off the edge.
  SpheresWallCase c;
  c.name = "edge-mesh";
  c.mesh = true;
  dem::testing::addBox(c.wallMesh, dem::Vec3(-0.005, -0.005, -0.004), dem::Vec3(0.0, 0.005, 0.0));
  c.gravity = -9.81;
  c.friction = 0.4;
  c.spheres.push_back({1, kR, 4700.0, dem::Vec3(0.0004, 0.0, 0.0009 + 2e-5), dem::Vec3(-0.05, 0.02, -0.3),
                       dem::Vec3(0, 15, 0)});
  c.timeStep = 1e-6;
  c.steps = 3000;
  c.every = 100;
  std::vector<DumpFrame> ours;
  const Deviation d = compare(c, &ours);
  EXPECT_GT(ours.back().atoms[0].vx, 0.01);  // thrown off the edge outwards
  EXPECT_LT(d.position, 1e-12);
  EXPECT_LT(d.velocity, 1e-9);
  EXPECT_LT(d.spin, 1e-6);
}

// A floor with one radial bar turning about +z once in 2 s; the sphere drops onto the floor
// ahead of the bar, is dragged along by the floor, and the bar reaches it and pushes it round.
// (It starts just above the floor: at set-up LIGGGHTS has not yet given the mesh nodes their
// velocity, so a contact at step 0 would feel a still floor for that half step.)
SpheresWallCase turningMeshCase(const std::string& name) {
  SpheresWallCase c;
  c.name = name;
  c.mesh = true;
  dem::testing::addQuad(c.wallMesh, dem::Vec3(-0.03, -0.03, 0), dem::Vec3(0.03, -0.03, 0), dem::Vec3(0.03, 0.03, 0),
                        dem::Vec3(-0.03, 0.03, 0));
  dem::testing::addRadialBar(c.wallMesh, 0.0, 0.002, 0.025, 0.002, 0.0, 0.003);
  c.period = 2.0;
  c.gravity = -9.81;
  c.friction = 0.3;
  const double a = 0.25;  // rad ahead of the bar
  c.spheres.push_back({1, kR, 4700.0, dem::Vec3(0.012 * std::cos(a), 0.012 * std::sin(a), kR + 5e-6),
                       dem::Vec3::Zero(), dem::Vec3::Zero()});
  c.timeStep = 1e-5;
  c.steps = 20000;  // 0.2 s: the bar turns by 0.63 rad
  c.every = 1000;
  return c;
}

// Carried round by the bar; the same contacts with the same moving geometry and wall velocity:
// round-off agreement (of millimetres travelled, 0.05 m/s, tens of rad/s).
void expectSameOnATurningMesh(const SpheresWallCase& c, const Deviation& d, const std::vector<DumpFrame>& ours) {
  const DumpAtom& end = ours.back().atoms[0];
  EXPECT_GT(std::atan2(end.y, end.x), std::atan2(c.spheres[0].x.y(), c.spheres[0].x.x()) + 0.2);
  EXPECT_LT(d.position, 1e-12);
  EXPECT_LT(d.velocity, 1e-9);
  EXPECT_LT(d.spin, 1e-6);
}

TEST_F(WallsVsLiggghts, BarOfATurningMeshPushesASphereRound) {
  const SpheresWallCase c = turningMeshCase("turning-mesh");
  std::vector<DumpFrame> ours;
  const Deviation d = compare(c, &ours);
  expectSameOnATurningMesh(c, d, ours);
}

// The same with rolling resistance on the turning walls (the shear cell's trough and bars): at a
// wall, rolling resistance acts on the sphere's own spin, whether or not the wall turns; the
// EPSD2 spring carries over from the floor's facets and into the bar's.
SpheresWallCase turningMeshWithRolling(const std::string& name, dem::RollingModel model) {
  SpheresWallCase c = turningMeshCase(name);
  c.rolling = model;
  c.rollingFriction = 0.3;
  return c;
}

TEST_F(WallsVsLiggghts, TurningMeshWithEpsd2RollingResistance) {
  const SpheresWallCase c = turningMeshWithRolling("turning-mesh-epsd2", dem::RollingModel::EPSD2);
  std::vector<DumpFrame> ours;
  const Deviation d = compare(c, &ours);
  expectSameOnATurningMesh(c, d, ours);
}

TEST_F(WallsVsLiggghts, TurningMeshWithCdtRollingResistance) {
  const SpheresWallCase c = turningMeshWithRolling("turning-mesh-cdt", dem::RollingModel::CDT);
  std::vector<DumpFrame> ours;
  const Deviation d = compare(c, &ours);
  expectSameOnATurningMesh(c, d, ours);
}

TEST_F(WallsVsLiggghts, SphereRollsIntoTheCornerOfABarAndTheFloor) {
  // Rolling into the concave corner where a bar (a closed box) stands on the floor and bouncing
  // back: one contact on each face, each with its own spring (LIGGGHTS, too, touches each facet).
  SpheresWallCase c;
  c.name = "corner-mesh";
  c.mesh = true;
  dem::testing::addQuad(c.wallMesh, dem::Vec3(-0.01, -0.01, 0), dem::Vec3(0.01, -0.01, 0), dem::Vec3(0.01, 0.01, 0),
                        dem::Vec3(-0.01, 0.01, 0));
  dem::testing::addBox(c.wallMesh, dem::Vec3(0.002, -0.005, 0.0), dem::Vec3(0.004, 0.005, 0.003));
  c.gravity = -9.81;
  c.friction = 0.4;
  c.spheres.push_back({1, kR, 4700.0, dem::Vec3(-0.001, 0.0003, kR + 5e-6), dem::Vec3(0.1, 0.01, 0),
                       dem::Vec3(0, 100, 0)});
  c.steps = 20000;
  c.every = 200;
  std::vector<DumpFrame> ours;
  const Deviation d = compare(c, &ours);
  double nearest = 0.0;
  for (const DumpFrame& f : ours) nearest = std::max(nearest, f.atoms[0].x);
  EXPECT_GT(nearest, 0.00099);  // it reached the bar's face (x = 2 mm) while on the floor
  EXPECT_LT(d.position, 1e-12);
  EXPECT_LT(d.velocity, 1e-9);
  EXPECT_LT(d.spin, 1e-6);
}

TEST_F(WallsVsLiggghts, SphereRollsOverAConvexEdgeOfAMesh) {
  // A flat top and a 10 degree slope beyond an edge: the contact passes from the top face over
  // the edge onto the slope. Up to the edge both codes agree to round-off. There they part:
  // LIGGGHTS 3.8 counts the slope facet's edge point as a second contact while the top face
  // still carries the sphere (same overlap, same normal), so its sphere is lifted and jolted;
  // the core keeps one contact (face, then edge, then face) and the sphere rolls over smoothly.
  SpheresWallCase c;
  c.name = "over-edge-mesh";
  c.mesh = true;
  const double t = 10.0 * std::numbers::pi / 180.0, h = 0.004, L = 0.01;
  const dem::Vec3 down(L * std::cos(t), 0, -L * std::sin(t));
  dem::testing::addQuad(c.wallMesh, dem::Vec3(-L, -h, 0), dem::Vec3(0, -h, 0), dem::Vec3(0, h, 0), dem::Vec3(-L, h, 0));
  dem::testing::addQuad(c.wallMesh, dem::Vec3(0, -h, 0), dem::Vec3(0, -h, 0) + down, dem::Vec3(0, h, 0) + down,
                        dem::Vec3(0, h, 0));
  c.gravity = -9.81;
  c.friction = 0.8;
  c.spheres.push_back({1, kR, 4700.0, dem::Vec3(-0.003, 0.0002, kR + 5e-6), dem::Vec3(0.03, 0, 0),
                       dem::Vec3(0, 30, 0)});
  c.steps = 60000;
  c.every = 100;
  const auto theirs = runInLiggghts(c);
  const auto ours = runInEngine(c);
  ASSERT_EQ(ours.size(), theirs.size());
  // Before the edge (the centre more than 0.1 r from it): the same trajectory.
  std::size_t k = 0;
  double before = 0.0;
  for (; k < ours.size() && ours[k].atoms[0].x < -1e-4; ++k) {
    const DumpAtom &p = ours[k].atoms[0], &q = theirs[k].atoms[0];
    before = std::max(before, std::hypot(p.vx - q.vx, p.vy - q.vy, p.vz - q.vz));
  }
  ASSERT_GT(k, 400u);
  EXPECT_LT(before, 1e-9);
  // How far each centre rises above its rolling height on the top (it should not rise at all).
  const double rolling = ours[k - 1].atoms[0].z;
  double oursRise = 0.0, theirsRise = 0.0;
  for (std::size_t q = k; q < ours.size(); ++q) {
    oursRise = std::max(oursRise, ours[q].atoms[0].z - rolling);
    theirsRise = std::max(theirsRise, theirs[q].atoms[0].z - rolling);
  }
  const DumpAtom &a = ours.back().atoms[0], &b = theirs.back().atoms[0];
  const double speedOurs = std::hypot(a.vx, a.vz), speedTheirs = std::hypot(b.vx, b.vz);
  std::cout << "over the edge: centre lifted by " << oursRise << " m (powdertwin), " << theirsRise
            << " m (LIGGGHTS); speed on the slope " << speedOurs << " and " << speedTheirs << " m/s\n";
  EXPECT_GT(a.x, 0.0005);               // on the slope
  EXPECT_LT(oursRise, 1e-10);           // no jolt
  EXPECT_NEAR(speedOurs / speedTheirs, 1.0, 0.005);
}

}  // namespace powdertwin::reference
