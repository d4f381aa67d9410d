// SPDX-License-Identifier: Apache-2.0
// The ring shear cell scene: its closed-form geometry, the lid put down on a settled bed and
// held at its load by the servo, the turning trough's bars carrying the bed against the held lid.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "libdem/core/Errors.h"
#include "libdem/scenes/ShearCellScene.h"

using namespace powdertwin::dem;

namespace {
ShearCellParameters small() {
  ShearCellParameters p;
  p.innerRadius = 0.010;
  p.outerRadius = 0.020;
  p.wallHeight = 0.024;
  p.floorBars = p.lidBars = 8;
  p.barHeight = 0.002;
  p.particles = 1200;  // a bed about 9 mm high
  p.settleTime = 0.2;
  p.threads = 2;
  return p;
}
}  // namespace

TEST(ShearCellScene, AreaAndTorqueArmAreTheAnnulusClosedForms) {
  ShearCellParameters p;  // 16 and 32 mm
  EXPECT_NEAR(shearCellArea(p), std::numbers::pi * (0.032 * 0.032 - 0.016 * 0.016), 1e-12);
  EXPECT_NEAR(shearCellArea(p), 24.13e-4, 0.01e-4);
  // A uniform tau over the annulus gives T = integral of tau r dA = tau 2 pi (ro^3 - ri^3) / 3.
  EXPECT_NEAR(shearCellTorqueArm(p), 2.0 * std::numbers::pi * (std::pow(0.032, 3) - std::pow(0.016, 3)) / 3.0, 1e-15);
}

TEST(ShearCellScene, BadGeometryIsRefusedByName) {
  ShearCellParameters p = small();
  p.outerRadius = p.innerRadius;
  EXPECT_THROW(buildShearCell(p), ParameterError);
  p = small();
  p.sizeClasses = {{0.006, 1.0}};  // wider than half the annulus
  try {
    buildShearCell(p);
    FAIL() << "a 6 mm sphere in a 10 mm annulus was accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("annulus"), std::string::npos) << e.what();
  }
}

TEST(ShearCellScene, ServoHoldsTheLidAtItsLoadAndTheTroughShearsTheBed) {
  ShearCellScene cell = buildShearCell(small());
  settleShearCell(cell);
  placeLid(cell, 2000.0);
  const double start = lidHeight(cell);
  cell.sim.run(static_cast<std::int64_t>(0.15 / cell.sim.timeStep()));
  EXPECT_LT(lidHeight(cell), start);  // the servo brought it down onto the bed
  // Held at rest: the bed's push on the lid averages the target within 3 %.
  double sigma = 0.0;
  const int samples = 50;
  for (int k = 0; k < samples; ++k) {
    cell.sim.run(20);
    sigma += lidNormalStress(cell) / samples;
  }
  EXPECT_NEAR(sigma, 2000.0, 60.0);
  EXPECT_NEAR(std::fabs(lidShearStress(cell)), 0.0, 200.0);  // nothing turns yet
  setTroughSpeed(cell, 0.8);
  cell.sim.run(static_cast<std::int64_t>(0.3 / cell.sim.timeStep()));
  double tau = 0.0;
  for (int k = 0; k < samples; ++k) {
    cell.sim.run(20);
    tau += lidShearStress(cell) / samples;
  }
  // The bars drag the bed along; the held lid resists in the trough's sense.
  EXPECT_GT(tau / 2000.0, 0.2);
  EXPECT_LT(tau / 2000.0, 0.9);
  // No sphere left the annulus or passed the lid.
  const ParticleSet& ps = cell.sim.particles();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double rho = std::hypot(ps.position(i).x(), ps.position(i).y());
    ASSERT_GT(rho, 0.010 - 1e-4) << "particle " << ps.id[i];
    ASSERT_LT(rho, 0.020 + 1e-4) << "particle " << ps.id[i];
    ASSERT_LT(ps.position(i).z(), lidHeight(cell)) << "particle " << ps.id[i];
    ASSERT_GT(ps.position(i).z(), 0.0) << "particle " << ps.id[i];
  }
}
