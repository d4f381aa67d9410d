// SPDX-License-Identifier: Apache-2.0
// The contact laws against LIGGGHTS 3.8 on small problems of our own (the deck
// tests/reference/liggghts/spheres_wall.in, run inside the test, and the DEM core on the same
// state): rolling resistance, CDT and EPSD2 (a sphere rolling on a plane slows down; a sphere
// spun about a tilted axis on a plane; two spheres held together by cohesion and spun against
// each other), and SJKR cohesion (two spheres pulling each other into an overlap; a sphere
// pulled into a floor). Trajectories are compared frame by frame; with the same law they agree
// to round-off, so the tolerances are tight enough to show any difference of law.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "libdem/core/Material.h"
#include "tests/reference/SpheresWallRun.h"

namespace powdertwin::reference {
namespace {

constexpr double kR = 1e-3;

// Overlap of a sphere of radius kR resting under gravity g on a plane (Hertz, R* = r).
double restingOverlap(double g) {
  const dem::Material m{"p", 5e6, 0.3, 4700};
  const double weight = 4700 * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR * g;
  return std::pow(weight / (4.0 / 3.0 * dem::effectiveYoungModulus(m, m) * std::sqrt(kR)), 2.0 / 3.0);
}

class ContactLawsVsLiggghts : public ::testing::Test {
 protected:
  void SetUp() override {
    if (liggghtsExecutable().empty()) GTEST_SKIP() << "LIGGGHTS 3.8 (Debian package liggghts) is not installed";
  }

  // Runs both and reports the deviation, printed for the log.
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

SpheresWallCase rollingCase(const std::string& name, dem::RollingModel model) {
  SpheresWallCase c;
  c.name = name;
  c.gravity = -9.81;
  c.rolling = model;
  c.rollingFriction = 0.05;
  c.friction = 0.5;
  const double v0 = 0.05;
  c.spheres.push_back({1, kR, 4700.0, dem::Vec3(0, 0, kR - restingOverlap(9.81)), dem::Vec3(v0, 0, 0),
                       dem::Vec3(0, v0 / kR, 0)});
  c.steps = 40000;  // 0.08 s: the sphere loses more than half its speed
  c.every = 2000;
  return c;
}

}  // namespace

TEST_F(ContactLawsVsLiggghts, RollingSphereSlowsDownAsInLiggghtsCdt) {
  std::vector<DumpFrame> ours;
  const Deviation d = compare(rollingCase("roll-cdt", dem::RollingModel::CDT), &ours);
  EXPECT_LT(ours.back().atoms[0].vx, 0.03);  // it did slow down (5/7 mu_r g)
  EXPECT_LT(d.velocity, 1e-9);               // of 0.05 m/s
  EXPECT_LT(d.spin, 1e-6);                   // of 50 rad/s
}

TEST_F(ContactLawsVsLiggghts, RollingSphereSlowsDownAsInLiggghtsEpsd2) {
  std::vector<DumpFrame> ours;
  const Deviation d = compare(rollingCase("roll-epsd2", dem::RollingModel::EPSD2), &ours);
  EXPECT_LT(ours.back().atoms[0].vx, 0.03);
  EXPECT_LT(d.velocity, 1e-9);
  EXPECT_LT(d.spin, 1e-6);
}

namespace {

// Spun about a tilted axis (part about the normal) and set down without speed: friction turns
// spin into rolling, rolling resistance slows the rolling, the spin about the normal stays.
SpheresWallCase spunCase(const std::string& name, dem::RollingModel model) {
  SpheresWallCase c;
  c.name = name;
  c.gravity = -9.81;
  c.rolling = model;
  c.rollingFriction = 0.1;
  c.friction = 0.3;
  c.spheres.push_back({1, kR, 4700.0, dem::Vec3(0, 0, kR - restingOverlap(9.81)), dem::Vec3::Zero(),
                       dem::Vec3(60, 0, 80)});
  c.steps = 30000;
  c.every = 1500;
  return c;
}

double fastestRoll(const std::vector<DumpFrame>& frames) {
  double v = 0.0;
  for (const DumpFrame& f : frames) v = std::max(v, std::hypot(f.atoms[0].vx, f.atoms[0].vy));
  return v;
}

}  // namespace

TEST_F(ContactLawsVsLiggghts, SpunSphereOnAPlaneAsInLiggghtsCdt) {
  std::vector<DumpFrame> ours;
  const Deviation d = compare(spunCase("spin-cdt", dem::RollingModel::CDT), &ours);
  EXPECT_GT(fastestRoll(ours), 0.005);  // friction set it rolling
  EXPECT_LT(d.velocity, 1e-9);
  EXPECT_LT(d.spin, 1e-6);  // of 100 rad/s
}

TEST_F(ContactLawsVsLiggghts, SpunSphereOnAPlaneAsInLiggghtsEpsd2) {
  std::vector<DumpFrame> ours;
  const Deviation d = compare(spunCase("spin-epsd2", dem::RollingModel::EPSD2), &ours);
  EXPECT_GT(fastestRoll(ours), 0.005);
  EXPECT_LT(d.velocity, 1e-9);
  EXPECT_LT(d.spin, 1e-6);
}

TEST_F(ContactLawsVsLiggghts, CohesivePairPullsIntoTheSameOverlap) {
  // Two spheres just touching, no gravity, the floor far away: SJKR pulls them into an overlap
  // where Hertz balances k A; damping settles them there.
  SpheresWallCase c;
  c.name = "sjkr-pair";
  c.cohesion = 2e5;
  c.zwall = -0.04;
  c.spheres.push_back({1, kR, 4700.0, dem::Vec3(-kR + 1e-7, 0, 0), dem::Vec3::Zero(), dem::Vec3::Zero()});
  c.spheres.push_back({1, kR, 4700.0, dem::Vec3(kR - 1e-7, 0, 0), dem::Vec3::Zero(), dem::Vec3::Zero()});
  c.steps = 20000;
  c.every = 500;
  std::vector<DumpFrame> ours;
  const Deviation d = compare(c, &ours);
  const double overlap = 2 * kR - (ours.back().atoms[1].x - ours.back().atoms[0].x);
  EXPECT_GT(overlap, 1e-5);      // pulled well into each other
  EXPECT_LT(d.position, 1e-12);  // of an overlap of tens of micrometres
  EXPECT_LT(d.velocity, 1e-9);
}

TEST_F(ContactLawsVsLiggghts, CohesionPullsASphereIntoTheFloorAsInLiggghts) {
  // SJKR at a wall: A = pi (r^2 - d^2); the sphere sinks to where Hertz carries weight and
  // cohesion. Set down with a sideways speed so that friction, whose limit ignores cohesion,
  // takes part.
  SpheresWallCase c;
  c.name = "sjkr-wall";
  c.cohesion = 2e5;
  c.gravity = -9.81;
  c.friction = 0.3;
  c.spheres.push_back({1, kR, 4700.0, dem::Vec3(0, 0, kR - restingOverlap(9.81)), dem::Vec3(0.02, 0, 0),
                       dem::Vec3::Zero()});
  c.steps = 20000;
  c.every = 500;
  std::vector<DumpFrame> ours;
  const Deviation d = compare(c, &ours);
  EXPECT_LT(ours.back().atoms[0].z, kR - 5 * restingOverlap(9.81));  // far deeper than under its weight
  EXPECT_LT(d.position, 1e-12);
  EXPECT_LT(d.velocity, 1e-9);
  EXPECT_LT(d.spin, 1e-6);
}

namespace {

// Two spheres held together by cohesion (no gravity), the first spun about an axis across the
// contact and about the normal: friction and rolling resistance between them (R* = r/2) brake
// the relative spin.
SpheresWallCase spunPairCase(const std::string& name, dem::RollingModel model) {
  SpheresWallCase c;
  c.name = name;
  c.cohesion = 2e5;
  c.zwall = -0.04;
  c.rolling = model;
  c.rollingFriction = 0.1;
  c.friction = 0.3;
  c.spheres.push_back({1, kR, 4700.0, dem::Vec3(-kR + 2e-6, 0, 0), dem::Vec3::Zero(), dem::Vec3(30, 40, 0)});
  c.spheres.push_back({1, kR, 4700.0, dem::Vec3(kR - 2e-6, 0, 0), dem::Vec3::Zero(), dem::Vec3::Zero()});
  c.steps = 20000;
  c.every = 1000;
  return c;
}

}  // namespace

TEST_F(ContactLawsVsLiggghts, SpunCohesivePairAsInLiggghtsCdt) {
  std::vector<DumpFrame> ours;
  const Deviation d = compare(spunPairCase("pair-cdt", dem::RollingModel::CDT), &ours);
  EXPECT_GT(std::fabs(ours.back().atoms[1].wy), 1.0);  // the second sphere was set turning
  EXPECT_LT(d.position, 1e-12);
  EXPECT_LT(d.velocity, 1e-9);
  EXPECT_LT(d.spin, 1e-6);
}

TEST_F(ContactLawsVsLiggghts, SpunCohesivePairAsInLiggghtsEpsd2) {
  std::vector<DumpFrame> ours;
  const Deviation d = compare(spunPairCase("pair-epsd2", dem::RollingModel::EPSD2), &ours);
  EXPECT_GT(std::fabs(ours.back().atoms[1].wy), 1.0);
  EXPECT_LT(d.position, 1e-12);
  EXPECT_LT(d.velocity, 1e-9);
  EXPECT_LT(d.spin, 1e-6);
}

}  // namespace powdertwin::reference
