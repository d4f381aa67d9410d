// SPDX-License-Identifier: Apache-2.0
// Mesh walls: one contact per face, edge or vertex touched (none counted twice), one-sided
// closed surfaces, a sphere held in a concave corner by two normal forces, a sphere rolling
// over a convex edge without a jolt.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/libdem/DemTestSupport.h"
#include "tests/libdem/MeshTestSupport.h"

using namespace powdertwin::dem;
using namespace powdertwin::dem::testing;

namespace {

// A floor z = 0 over [-s, s]^2 cut into n x n squares of two triangles each.
TriangleMesh triangulatedFloor(double s, int n) {
  TriangleMesh m;
  const auto p = [&](int i, int j) { return Vec3(-s + 2 * s * i / n, -s + 2 * s * j / n, 0.0); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) addQuad(m, p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
  return m;
}

}  // namespace

TEST(MeshContacts, FlatTriangulatedFloorGivesOneContactAnywhere) {
  TriangleMesh floor = triangulatedFloor(0.01, 4);
  prepareMesh(floor, 1.5e-3);
  const double r = 1e-3, h = 0.9e-3;
  MeshContact c[kMaxMeshContacts];
  // On diagonals, on shared edges, on a vertex shared by six facets, and at random places.
  const double s = 0.005;  // a grid line
  for (const Vec3& x : {Vec3(0.0, 0.0, h), Vec3(s, s, h), Vec3(0.0012, 0.0012, h), Vec3(s, 0.0013, h),
                       Vec3(0.0013, s, h), Vec3(-0.0031, 0.0047, h), Vec3(0.0071, -0.0023, h)}) {
    const int n = meshContacts(floor, x, r, c);
    ASSERT_EQ(n, 1) << x.transpose();
    EXPECT_NEAR(c[0].distance, h, 1e-15);
    EXPECT_NEAR(c[0].normal.z(), 1.0, 1e-15);
  }
  // Open surface: touched from below as well.
  ASSERT_EQ(meshContacts(floor, Vec3(0.0012, 0.0003, -h), r, c), 1);
  EXPECT_NEAR(c[0].normal.z(), -1.0, 1e-15);
}

TEST(MeshContacts, ConvexEdgeAndCornerOfABoxAreOneContactEach) {
  TriangleMesh box;
  addBox(box, Vec3(-0.005, -0.005, -0.005), Vec3(0.005, 0.005, 0.005));
  prepareMesh(box, 1.5e-3);
  ASSERT_TRUE(box.topology->oneSided[0]);  // a closed surface
  const double r = 1e-3, a = 0.6e-3;
  MeshContact c[kMaxMeshContacts];
  // Over the top face, near an edge: the face only.
  ASSERT_EQ(meshContacts(box, Vec3(0.0049, 0.001, 0.005 + a), r, c), 1);
  EXPECT_EQ(meshFeatureKind(c[0].feature), MeshFeature::Face);
  // Beyond the edge between top and +x: the edge.
  ASSERT_EQ(meshContacts(box, Vec3(0.005 + a / std::sqrt(2.0), 0.001, 0.005 + a / std::sqrt(2.0)), r, c), 1);
  EXPECT_EQ(meshFeatureKind(c[0].feature), MeshFeature::Edge);
  EXPECT_NEAR(c[0].distance, a, 1e-15);
  // Beyond the corner: the vertex.
  const double q = a / std::sqrt(3.0);
  ASSERT_EQ(meshContacts(box, Vec3(0.005 + q, 0.005 + q, 0.005 + q), r, c), 1);
  EXPECT_EQ(meshFeatureKind(c[0].feature), MeshFeature::Vertex);
  EXPECT_NEAR(c[0].distance, a, 1e-15);
  // Inside the closed box, close behind the top face: no contact.
  EXPECT_EQ(meshContacts(box, Vec3(0.001, 0.001, 0.005 - a), r, c), 0);
}

TEST(MeshContacts, ConcaveCornerGivesOneContactPerFace) {
  TriangleMesh m;
  const double L = 0.01, h = 0.005;
  addQuad(m, Vec3(0, -h, 0), Vec3(L, -h, 0), Vec3(L, h, 0), Vec3(0, h, 0));  // floor, +z
  addQuad(m, Vec3(0, -h, 0), Vec3(0, h, 0), Vec3(0, h, L), Vec3(0, -h, L));  // wall, +x
  prepareMesh(m, 1.5e-3);
  MeshContact c[kMaxMeshContacts];
  ASSERT_EQ(meshContacts(m, Vec3(0.9e-3, 0.001, 0.8e-3), 1e-3, c), 2);
  EXPECT_NEAR(c[0].distance + c[1].distance, 1.7e-3, 1e-15);
}

TEST(MeshContacts, FacetedCurvedSurfaceIsOneSurface) {
  // Inside a faceted tube (48 facets, 7.5 degrees between neighbours) a sphere near a shallow
  // concave crease overlaps both facet planes: one contact, the deeper. Outside it (convex
  // creases) the crease region is an edge contact, also one.
  const double R = 0.01, r = 1e-3;
  TriangleMesh inside, outside;
  addTube(inside, R, -0.005, 0.005, 48, true);
  addTube(outside, R, -0.005, 0.005, 48, false);
  prepareMesh(inside, 1.5e-3);
  prepareMesh(outside, 1.5e-3);
  MeshContact c[kMaxMeshContacts];
  const double apothem = R * std::cos(std::numbers::pi / 48);
  for (int k = 0; k <= 40; ++k) {
    const double a = 2 * std::numbers::pi / 48 * (3 + k / 40.0);  // across one facet, creases included
    const Vec3 u(std::cos(a), std::sin(a), 0.0);
    // Facet k faces the axis at angle (k + 1/2) 2 pi / 48; off is the angle to the nearest one.
    const double off = std::fabs(std::remainder(a - std::numbers::pi / 48, 2 * std::numbers::pi / 48));
    // In: 0.9 mm inside the facets' inscribed circle; the nearest facet plane is the contact.
    const double rho = apothem - 0.9e-3;
    ASSERT_EQ(meshContacts(inside, rho * u, r, c), 1) << "angle " << a;
    EXPECT_NEAR(c[0].distance, apothem - rho * std::cos(off), 1e-12);
    ASSERT_EQ(meshContacts(outside, (R + 0.9e-3) * u, r, c), 1) << "angle " << a;
  }
}

namespace {

// The corner mesh above as a wall, with gravity pointing into the corner.
struct CornerRun {
  Vec3 position;
  double speed;
  int contacts;
  Vec3 load;
  double weight;
};

CornerRun sphereInCorner() {
  // Frictionless: with friction the two tangential springs could carry part of the weight
  // (a wedged sphere is statically indeterminate).
  OneMaterial m = oneMaterial(props(0.5, 0.0));
  SimulationSettings s = quiet(2e-6);
  const double g = 9.81;
  s.gravity = Vec3(-g, 0, -g) / std::sqrt(2.0);
  Simulation sim(m.table, s);
  const double r = 1e-3;
  sim.addParticle(Vec3(r + 1e-6, 0, r + 1e-6), r, m.id);
  Wall w;
  w.name = "corner";
  TriangleMesh mesh;
  const double L = 0.01, h = 0.005;
  addQuad(mesh, Vec3(0, -h, 0), Vec3(L, -h, 0), Vec3(L, h, 0), Vec3(0, h, 0));
  addQuad(mesh, Vec3(0, -h, 0), Vec3(0, h, 0), Vec3(0, h, L), Vec3(0, -h, L));
  w.geometry = mesh;
  sim.addWall(w);
  sim.run(30000);
  const Snapshot snap = sim.snapshot();
  const double mass = 4700 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return {snap.position[0], snap.velocity[0].norm(), sim.wallContactCount(0, 0), sim.wallLoad(0).force, mass * g};
}

}  // namespace

TEST(MeshContacts, SphereRestsInAConcaveCornerOnTwoNormalForces) {
  // Each face carries m g / sqrt(2): both overlaps are the Hertz overlap of that force.
  const CornerRun run = sphereInCorner();
  const double r = 1e-3;
  const Material mat{"p", 5e6, 0.3, 4700};
  const double f = run.weight / std::sqrt(2.0);
  const double delta = std::pow(f / (4.0 / 3.0 * effectiveYoungModulus(mat, mat) * std::sqrt(r)), 2.0 / 3.0);
  EXPECT_EQ(run.contacts, 2);
  EXPECT_LT(run.speed, 1e-5);
  EXPECT_NEAR((r - run.position.x()) / delta, 1.0, 0.01);
  EXPECT_NEAR((r - run.position.z()) / delta, 1.0, 0.01);
  // The particle presses its whole weight into the corner.
  EXPECT_NEAR(run.load.x() / -f, 1.0, 1e-3);
  EXPECT_NEAR(run.load.z() / -f, 1.0, 1e-3);
}

TEST(MeshContacts, SphereRollsOverAConvexEdgeWithoutAJolt) {
  // A flat top (x < 0) and a slope of 10 degrees beyond the edge at x = 0. The sphere rolls over
  // the edge: its contact goes face -> edge -> face keeping its spring, the wall force changes
  // smoothly, there is one contact throughout and the speed on the slope follows from rolling
  // without slip, (7/10) m v^2 + m g z = const.
  OneMaterial m = oneMaterial(props(0.5, 0.8));
  const double dt = 2e-6, g = 9.81, r = 1e-3, theta = 10.0 * std::numbers::pi / 180.0;
  SimulationSettings s = quiet(dt);
  s.gravity = Vec3(0, 0, -g);
  Simulation sim(m.table, s);
  TriangleMesh mesh;
  const double h = 0.004, L = 0.01;
  const Vec3 down(L * std::cos(theta), 0, -L * std::sin(theta));
  addQuad(mesh, Vec3(-L, -h, 0), Vec3(0, -h, 0), Vec3(0, h, 0), Vec3(-L, h, 0));
  addQuad(mesh, Vec3(0, -h, 0), Vec3(0, -h, 0) + down, Vec3(0, h, 0) + down, Vec3(0, h, 0));
  Wall w;
  w.name = "step";
  w.geometry = mesh;
  sim.addWall(w);
  const double mass = 4700 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const Material mat{"p", 5e6, 0.3, 4700};
  const double delta = std::pow(mass * g / (4.0 / 3.0 * effectiveYoungModulus(mat, mat) * std::sqrt(r)), 2.0 / 3.0);
  const double v0 = 0.03;
  sim.addParticle(Vec3(-0.004, 0, r - delta), r, m.id, Vec3(v0, 0, 0), Vec3(0, v0 / r, 0));
  sim.prepare();
  Vec3 lastForce = sim.particles().force(0);
  double worstJump = 0.0;
  int mostContacts = 0;
  bool crossed = false;
  for (int k = 0; k < 200000 && sim.snapshot().position[0].x() < 0.004; ++k) {
    sim.step();
    const Vec3 force = sim.particles().force(0);
    if (k > 2000) worstJump = std::max(worstJump, (force - lastForce).norm());
    lastForce = force;
    mostContacts = std::max(mostContacts, sim.wallContactCount(0, 0));
    crossed = crossed || sim.snapshot().position[0].x() > 0.0;
  }
  ASSERT_TRUE(crossed);
  const Snapshot end = sim.snapshot();
  EXPECT_EQ(mostContacts, 1);
  // Gravity is part of the force: a jolt of the contact shows as a jump of a few per cent of m g.
  EXPECT_LT(worstJump, 2e-3 * mass * g);
  // Rolling without slip: the drop of the centre sets the speed.
  const double zDrop = (r - delta) - end.position[0].z();
  const double vExpected = std::sqrt(v0 * v0 + 10.0 / 7.0 * g * zDrop);
  EXPECT_NEAR(end.velocity[0].norm() / vExpected, 1.0, 0.01);
  EXPECT_NEAR(end.angularVelocity[0].y() * r / end.velocity[0].norm(), 1.0, 0.01);
}
