// SPDX-License-Identifier: Apache-2.0
// The DEM core and the drum twin against LIGGGHTS 3.8 on the same drum: the plain model
// (Hertz-Mindlin with history, e = 0.5, mu 0.6 / 0.3 / 0.1, 12 mm long drum, 1,968 spheres of
// 2 mm, dt 2e-5 s). LIGGGHTS runs inside the tests from our decks (tests/reference/liggghts/):
//  - LIGGGHTS fills and settles one bed (LiggghtsBed.Settle; ctest runs it first, as a fixture);
//  - both codes settle the bed LIGGGHTS packed at insertion: packing fraction and coordination
//    number of the settled beds agree within 2 %;
//  - both codes turn the bed LIGGGHTS settled, at 44, 98 and 132 rpm, with CDT rolling
//    resistance and with air drag (DrumReferenceCase.h), each case in its own test so that ctest
//    runs them side by side: the time-averaged bed centroid and dynamic angle of repose, measured
//    on frames of the twin's virtual camera by the drum analysis, agree within 1.5 % of the drum
//    radius and 1.5 deg. The runs are shorter than the full comparison
//    (tools/bench/drum_twin_vs_liggghts.sh: 1.5 s spin-up, 2 s recorded). The plain model's
//    2e-5 s step, and once at 98 rpm the twin's default step, on both sides.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "libdem/scenes/DrumScene.h"
#include "tests/reference/DrumReferenceCase.h"
#include "tests/reference/LiggghtsRun.h"

namespace fs = std::filesystem;
using namespace powdertwin;
using reference::DrumCase;
using reference::DumpAtom;
using reference::DumpFrame;
using reference::LiggghtsBed;

namespace {

constexpr double kRadius = 0.027;
constexpr double kLength = 0.012;
constexpr long kSettleSteps = 17500;  // 0.35 s
// Reduced run lengths: both codes start from the same bed, so the same transient counts.
constexpr double kSpinUp = 0.4;       // s
constexpr double kRecord = 0.6;       // s, 16 frames at 25 fps
constexpr double kCentroidTolerance = 0.015;  // of the drum radius
constexpr double kAngleToleranceDeg = 1.5;

struct Positions {
  std::vector<dem::Vec3> x;
  std::vector<double> r;
};

Positions fromDump(const DumpFrame& f) {
  Positions p;
  for (const DumpAtom& a : f.atoms) {
    p.x.emplace_back(a.x, a.y, a.z);
    p.r.push_back(a.radius);
  }
  return p;
}

Positions fromSnapshot(const dem::Snapshot& s) { return {s.position, s.radius}; }

// Solid fraction in a sampling zone well inside the settled bed: two particle diameters from
// the cylinder and the end walls, and below z = -4 mm (the free surface lies near z = 0).
double packingFraction(const Positions& p) {
  const double h = 0.2e-3;  // sampling grid spacing
  const double d = 0.002;
  long inside = 0, total = 0;
  // Bucket particles in x-z columns of 2 mm so each sample checks only its neighbourhood.
  const int nb = static_cast<int>(std::ceil(2 * kRadius / d)) + 2;
  std::vector<std::vector<std::size_t>> bucket(static_cast<std::size_t>(nb * nb));
  const auto cell = [&](double v) { return std::clamp(static_cast<int>((v + kRadius) / d) + 1, 0, nb - 1); };
  for (std::size_t i = 0; i < p.x.size(); ++i)
    bucket[static_cast<std::size_t>(cell(p.x[i].x()) * nb + cell(p.x[i].z()))].push_back(i);
  for (double y = 2 * d; y <= kLength - 2 * d; y += h)
    for (double x = -kRadius; x <= kRadius; x += h)
      for (double z = -kRadius; z <= -0.004; z += h) {
        if (std::hypot(x, z) > kRadius - 2 * d) continue;
        ++total;
        bool hit = false;
        const int cx = cell(x), cz = cell(z);
        for (int a = std::max(0, cx - 1); a <= std::min(nb - 1, cx + 1) && !hit; ++a)
          for (int b = std::max(0, cz - 1); b <= std::min(nb - 1, cz + 1) && !hit; ++b)
            for (std::size_t i : bucket[static_cast<std::size_t>(a * nb + b)]) {
              const dem::Vec3 q = p.x[i] - dem::Vec3(x, y, z);
              if (q.squaredNorm() < p.r[i] * p.r[i]) {
                hit = true;
                break;
              }
            }
        inside += hit ? 1 : 0;
      }
  return static_cast<double>(inside) / static_cast<double>(total);
}

// Mean number of particle-particle contacts (overlaps) per particle.
double coordinationNumber(const Positions& p) {
  long contacts = 0;
  for (std::size_t i = 0; i < p.x.size(); ++i)
    for (std::size_t j = i + 1; j < p.x.size(); ++j) {
      const double reach = p.r[i] + p.r[j];
      if ((p.x[i] - p.x[j]).squaredNorm() < reach * reach) ++contacts;
    }
  return 2.0 * static_cast<double>(contacts) / static_cast<double>(p.x.size());
}

fs::path bedFolder() { return fs::path(POWDERTWIN_BINARY_DIR) / "reference" / "drum-liggghts-bed"; }

LiggghtsBed makeBed() {
  fs::remove(bedFolder() / "bed.complete");
  LiggghtsBed bed = reference::settleWithLiggghts(bedFolder(), kSettleSteps);
  std::ofstream(bedFolder() / "bed.complete") << "settled by LIGGGHTS in " << kSettleSteps << " steps\n";
  return bed;
}

// The bed LiggghtsBed.Settle made, or made now when a test runs on its own.
const LiggghtsBed& bed() {
  static const LiggghtsBed b = [] {
    if (!fs::exists(bedFolder() / "bed.complete")) return makeBed();
    return LiggghtsBed{reference::readDump(bedFolder() / "dump.insert").at(0),
                       reference::readDump(bedFolder() / "dump.settled").at(0)};
  }();
  return b;
}

bool haveLiggghts() { return !reference::liggghtsExecutable().empty(); }

DrumCase shortCase(std::size_t index) {
  DrumCase c = reference::standardDrumCases().at(index);
  c.spinUp = kSpinUp;
  c.record = kRecord;
  return c;
}

void expectSameRotation(const DrumCase& c) {
  const LiggghtsBed& settled = bed();
  const drum::DrumAnalysis theirs =
      reference::turnWithLiggghts(fs::path(POWDERTWIN_BINARY_DIR) / "reference" / ("drum-" + c.name), c, settled.settled);
  const twin::DrumTwinResult ours = reference::turnWithTwin(c, &settled.settled);
  const cv::Point2d d = ours.analysis.centroidR - theirs.centroidR;
  std::cout << c.name << " (" << c.spinUp << " s spin-up, " << c.record << " s recorded, " << theirs.frames
            << " frames): centroid / R powdertwin (" << ours.analysis.centroidR.x << ", " << ours.analysis.centroidR.y
            << "), LIGGGHTS (" << theirs.centroidR.x << ", " << theirs.centroidR.y << "), distance "
            << 100.0 * std::hypot(d.x, d.y) << " % of R; dynamic angle powdertwin " << ours.analysis.angleDeg
            << " deg, LIGGGHTS " << theirs.angleDeg << " deg\n";
  EXPECT_EQ(ours.analysis.frames, theirs.frames);
  EXPECT_GT(theirs.angleDeg, 10.0);  // the bed does turn and form a slope
  EXPECT_GT(theirs.centroidR.y, 0.1);  // and lies in the lower half (image y points down)
  EXPECT_LT(std::hypot(d.x, d.y), kCentroidTolerance);
  EXPECT_NEAR(ours.analysis.angleDeg, theirs.angleDeg, kAngleToleranceDeg);
}

}  // namespace

// The fixture of the other tests: LIGGGHTS fills and settles the bed.
TEST(LiggghtsBed, Settle) {
  if (!haveLiggghts()) GTEST_SKIP() << "liggghts is not installed";
  const LiggghtsBed b = makeBed();
  EXPECT_EQ(b.settled.atoms.size(), static_cast<std::size_t>(dem::drumParticleCount(dem::DrumParameters{})));
  EXPECT_EQ(b.settled.step - b.inserted.step, kSettleSteps);
}

class DrumVsLiggghts : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!haveLiggghts()) GTEST_SKIP() << "liggghts is not installed";
  }
};

TEST_F(DrumVsLiggghts, SettledPackingAndCoordinationAgreeWithin2Percent) {
  const LiggghtsBed& b = bed();
  dem::DrumScene scene = dem::buildDrum(dem::DrumParameters{});  // one thread: ctest runs others beside it
  reference::placeBed(scene, b.inserted);
  scene.sim.run(b.settled.step - b.inserted.step);  // as many steps as LIGGGHTS settled
  const Positions ours = fromSnapshot(scene.sim.snapshot());
  const Positions theirs = fromDump(b.settled);

  const double phiOurs = packingFraction(ours), phiTheirs = packingFraction(theirs);
  const double zOurs = coordinationNumber(ours), zTheirs = coordinationNumber(theirs);
  std::cout << "packing fraction: powdertwin " << phiOurs << ", LIGGGHTS " << phiTheirs << "\n"
            << "coordination number: powdertwin " << zOurs << ", LIGGGHTS " << zTheirs << "\n";
  EXPECT_GT(phiTheirs, 0.5);  // a settled random packing of spheres, not a gas
  EXPECT_NEAR(phiOurs / phiTheirs, 1.0, 0.02);
  EXPECT_GT(zTheirs, 3.0);
  EXPECT_NEAR(zOurs / zTheirs, 1.0, 0.02);
}

TEST_F(DrumVsLiggghts, At44Rpm) { expectSameRotation(shortCase(0)); }
TEST_F(DrumVsLiggghts, At98Rpm) { expectSameRotation(shortCase(1)); }
TEST_F(DrumVsLiggghts, At132Rpm) { expectSameRotation(shortCase(2)); }
TEST_F(DrumVsLiggghts, WithRollingResistance) { expectSameRotation(shortCase(3)); }
TEST_F(DrumVsLiggghts, WithAirDrag) { expectSameRotation(shortCase(4)); }
// The twin's own default time step (18.6 % of the Rayleigh time) on both sides.
TEST_F(DrumVsLiggghts, At98RpmWithTheTwinsTimeStep) {
  DrumCase c = shortCase(1);
  c.name = "98rpm-twin-dt";
  c.timeStep = twin::DrumConditions{}.timeStep;
  expectSameRotation(c);
}
