// SPDX-License-Identifier: Apache-2.0
// Engine-level checks: energy conservation, air drag terminal velocity, time-step refusal,
// divergence stop, determinism for a fixed thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "libdem/core/Errors.h"
#include "tests/libdem/DemTestSupport.h"

using namespace powdertwin::dem;
using namespace powdertwin::dem::testing;


TEST(Integrator, EnergyConservedWithoutDamping) {
  SimulationSettings s = quiet(5e-7);
  Simulation sim = boxOfParticles(props(1.0, 0.0), 4, s, 7);
  sim.prepare();
  const double e0 = sim.kineticEnergy() + sim.rotationalEnergy() + sim.normalElasticEnergy();
  double worst = 0;
  for (int k = 0; k < 20; ++k) {
    sim.run(1000);
    const double e = sim.kineticEnergy() + sim.rotationalEnergy() + sim.normalElasticEnergy();
    worst = std::max(worst, std::fabs(e - e0) / e0);
  }
  EXPECT_LT(worst, 2e-3);
  EXPECT_GT(sim.neighbourBuilds(), 1u);  // collisions and list rebuilds did happen
}

TEST(AirDrag, TerminalVelocityMatchesForceBalance) {
  OneMaterial m = oneMaterial(props(0.5, 0.5));
  SimulationSettings s = quiet(5e-5);
  s.forceTimeStep = true;  // a single free particle: no contact to resolve
  s.gravity = Vec3(0, 0, -9.81);
  s.drag.alphaCG = 100.0;
  Simulation sim(m.table, s);
  const double r = 1e-3, d = 2 * r;
  sim.addParticle(Vec3::Zero(), r, m.id);
  sim.run(20000);  // 1 s, about ten relaxation times
  const double mg = 4700 * 4.0 / 3.0 * std::numbers::pi * r * r * r * 9.81;
  // Terminal speed: bisection on F_drag(w) = m g with eq. 21-22.
  double lo = 0, hi = 100;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double nu = s.drag.airViscosity / s.drag.airDensity;
    const double zeta = (std::sqrt(72 * nu / (mid * d)) + 1) * (std::sqrt(72 * nu / (mid * d)) + 1) / 3;
    const double f = s.drag.alphaCG * zeta * s.drag.airDensity * std::numbers::pi / 4 * d * d * mid * mid / 2;
    (f < mg ? lo : hi) = mid;
  }
  EXPECT_NEAR(-sim.snapshot().velocity[0].z() / lo, 1.0, 1e-3);
}

TEST(AirDrag, RelativeToMovingAir) {
  AirDrag drag;
  drag.alphaCG = 80;
  drag.airVelocity = Vec3(1, 0, 0);
  EXPECT_EQ(airDragForce(drag, Vec3(1, 0, 0), Vec3::Zero(), 2e-3).norm(), 0.0);
  const Vec3 f = airDragForce(drag, Vec3(0, 0, 0), Vec3::Zero(), 2e-3);
  EXPECT_GT(f.x(), 0.0);  // still air pushes a resting particle along with the wind
  EXPECT_NEAR(f.norm(), airDragMagnitude(drag, 1.0, 2e-3), 1e-15);
}

TEST(TimeStep, AboveRayleighFractionIsRefusedWithAClearMessage) {
  OneMaterial m = oneMaterial(props(0.5, 0.5));
  SimulationSettings s = quiet(1e-4);
  Simulation sim(m.table, s);
  sim.addParticle(Vec3::Zero(), 1e-3, m.id);
  try {
    sim.step();
    FAIL() << "a time step of 60 % of the Rayleigh time was accepted";
  } catch (const ParameterError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("Rayleigh"), std::string::npos) << what;
    EXPECT_NE(what.find("59.59"), std::string::npos) << what;  // 1e-4 / 1.678e-4
    EXPECT_NE(what.find("20 %"), std::string::npos) << what;
  }
  SimulationSettings forced = s;
  forced.forceTimeStep = true;
  Simulation ok(m.table, forced);
  ok.addParticle(Vec3::Zero(), 1e-3, m.id);
  EXPECT_NO_THROW(ok.step());
  EXPECT_NEAR(ok.rayleighTimeStep(), 1.678e-4, 1e-7);
}

TEST(Divergence, RunawayStopsNamingStepAndParticle) {
  // A sphere squeezed in a tube with a step far above the stability limit: the explicit
  // integration of the stiff contact amplifies the oscillation until it runs away.
  OneMaterial m = oneMaterial(props(1.0, 0.5));
  SimulationSettings s = quiet(3e-4);
  s.forceTimeStep = true;
  Simulation sim(m.table, s);
  sim.addParticle(Vec3(0.5, 0, 0), 1e-3, m.id);
  sim.addParticle(Vec3(0, 0, 1e-5), 1e-3, m.id);
  Wall tube;
  tube.name = "tube";
  tube.geometry = CylinderWall{Vec3::Zero(), Vec3::UnitX(), 0.95e-3, true, -1e-3, 1e-3};
  sim.addWall(tube);
  try {
    sim.run(1000);
    FAIL() << "the blow-up went unnoticed";
  } catch (const DivergenceError& e) {
    const std::string what = e.what();
    EXPECT_GE(e.step(), 1);
    EXPECT_TRUE(e.particleId() == 0 || e.particleId() == 1);
    EXPECT_NE(what.find("step " + std::to_string(e.step())), std::string::npos) << what;
    EXPECT_NE(what.find("particle " + std::to_string(e.particleId())), std::string::npos) << what;
  }
}

TEST(Divergence, NaNStopsTheRun) {
  OneMaterial m = oneMaterial(props(0.5, 0.5));
  Simulation sim(m.table, quiet());
  sim.addParticle(Vec3(0, 0, 0), 1e-3, m.id);
  sim.addParticle(Vec3(5e-3, 0, 0), 1e-3, m.id);
  sim.run(10);
  sim.setParticleState(1, Vec3(5e-3, 0, 0), Vec3(std::nan(""), 0, 0), Vec3::Zero());
  try {
    sim.run(10);
    FAIL() << "NaN went unnoticed";
  } catch (const DivergenceError& e) {
    EXPECT_EQ(e.particleId(), 1);
    EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos) << e.what();
  }
}

TEST(Divergence, AParticleOutsideAnyFiniteGridStopsTheRunNamingIt) {
  // Found by the checkpoint fuzzer: a position far beyond any geometry made the neighbour grid's
  // extent infinite and its cell count undefined.
  OneMaterial m = oneMaterial(props(0.5, 0.5));
  Simulation sim(m.table, quiet());
  sim.addParticle(Vec3(0, 0, 0), 1e-3, m.id);
  sim.addParticle(Vec3(5e-3, 0, 0), 1e-3, m.id);
  sim.run(2);
  sim.setParticleState(1, Vec3(1e300, 0, -1e300), Vec3::Zero(), Vec3::Zero());
  try {
    sim.run(10);
    FAIL() << "a particle at 1e300 m went unnoticed";
  } catch (const DivergenceError& e) {
    EXPECT_EQ(e.particleId(), 1);
    EXPECT_NE(std::string(e.what()).find("outside any geometry"), std::string::npos) << e.what();
  }
}

TEST(InitialOverlap, ParticlesPlacedInsideEachOtherAreRefusedNamingThem) {
  OneMaterial m = oneMaterial(props(0.5, 0.5));
  Simulation sim(m.table, quiet());
  sim.addParticle(Vec3(0, 0, 0), 1e-3, m.id);
  sim.addParticle(Vec3(4e-3, 0, 0), 1e-3, m.id);
  sim.addParticle(Vec3(1.4e-3, 0, 0), 1e-3, m.id);  // 0.6 mm into particle 0: 60 % of its radius
  try {
    sim.step();
    FAIL() << "a 60 % overlap before the first step was accepted";
  } catch (const ParameterError& e) {
    const std::string what = e.what();
    EXPECT_TRUE(what.find("particles 0 and 2") != std::string::npos || what.find("particles 2 and 0") != std::string::npos)
        << what;
    EXPECT_NE(what.find("overlap by 60 %"), std::string::npos) << what;
    EXPECT_NE(what.find("(0.0007, 0, 0) m"), std::string::npos) << what;  // where
  }
  // An ordinary contact (5 %) starts, and so does a deep overlap once the run is under way
  // (the check is for the set-up, not for a bed under load).
  Simulation ok(m.table, quiet());
  ok.addParticle(Vec3(0, 0, 0), 1e-3, m.id);
  ok.addParticle(Vec3(1.95e-3, 0, 0), 1e-3, m.id);
  EXPECT_NO_THROW(ok.run(5));
  SimulationSettings off = quiet();
  off.maxInitialOverlap = 0.0;
  Simulation unchecked(m.table, off);
  unchecked.addParticle(Vec3(0, 0, 0), 1e-3, m.id);
  unchecked.addParticle(Vec3(1.4e-3, 0, 0), 1e-3, m.id);
  EXPECT_NO_THROW(unchecked.step());
}

TEST(Determinism, IdenticalRunToRunForAFixedThreadCount) {
  for (int threads : {1, 2}) {
    SimulationSettings s = quiet(1e-6);
    s.gravity = Vec3(0, 0, -9.81);
    s.threads = threads;
    Simulation a = boxOfParticles(props(0.5, 0.5), 5, s, 11);
    Simulation b = boxOfParticles(props(0.5, 0.5), 5, s, 11);
    const int steps = threads == 1 ? 1000 : 500;  // two threads: kept short for busy CI machines
    a.run(steps);
    b.run(steps);
    const Snapshot sa = a.snapshot(), sb = b.snapshot();
    ASSERT_EQ(sa.position.size(), sb.position.size());
    for (std::size_t i = 0; i < sa.position.size(); ++i) {
      ASSERT_EQ(sa.position[i], sb.position[i]) << "threads " << threads << " particle " << i;
      ASSERT_EQ(sa.angularVelocity[i], sb.angularVelocity[i]) << "threads " << threads << " particle " << i;
    }
    EXPECT_GT(a.contactCount(), 0u);
  }
}

// Five threads on a 125-particle box: a thread's pairs reach past its neighbour's particles,
// and there are more threads than cores (the waits must still make progress).
TEST(Determinism, MoreThreadsAgreeWithOneToRoundOff) {
  SimulationSettings s = quiet(1e-6);
  s.gravity = Vec3(0, 0, -9.81);
  Simulation a = boxOfParticles(props(0.5, 0.5), 5, s, 3);
  a.run(500);
  const Snapshot sa = a.snapshot();
  for (int threads : {2, 5}) {
    s.threads = threads;
    Simulation b = boxOfParticles(props(0.5, 0.5), 5, s, 3);
    b.run(500);
    const Snapshot sb = b.snapshot();
    for (std::size_t i = 0; i < sa.position.size(); ++i)
      EXPECT_LT((sa.position[i] - sb.position[i]).norm(), 1e-12) << "threads " << threads << " particle " << i;
  }
}

// Terminal velocity relative to moving air: a particle falling in a horizontal wind ends up
// moving with the wind horizontally and at the still-air terminal speed vertically.
TEST(AirDrag, TerminalVelocityIsRelativeToTheAir) {
  OneMaterial m = oneMaterial(props(0.5, 0.5));
  SimulationSettings s = quiet(5e-5);
  s.forceTimeStep = true;
  s.gravity = Vec3(0, 0, -9.81);
  s.drag.alphaCG = 100.0;
  Simulation still(m.table, s);
  still.addParticle(Vec3::Zero(), 1e-3, m.id);
  still.run(20000);
  s.drag.airVelocity = Vec3(0.3, 0, 0);
  Simulation windy(m.table, s);
  windy.addParticle(Vec3::Zero(), 1e-3, m.id);
  windy.run(20000);
  const Vec3 v = windy.snapshot().velocity[0];
  EXPECT_NEAR(v.x(), 0.3, 1e-4);
  // Not a sum of independent components (the drag is quadratic in |w|), but once the particle
  // moves with the wind horizontally, w is vertical and the balance is the still-air one.
  EXPECT_NEAR(v.z() / still.snapshot().velocity[0].z(), 1.0, 1e-3);
}

// Air turning as a rigid body (the drum frame): at x the air moves at Omega x (x - origin), and
// a particle carried at that velocity feels no drag.
TEST(AirDrag, AirTurningWithADrum) {
  AirDrag drag;
  drag.alphaCG = 90;
  drag.airAngularVelocity = Vec3(0, 4.6, 0);
  drag.airRotationOrigin = Vec3(0, 0.1, 0);
  const Vec3 x(0.02, 0.1, -0.01);
  const Vec3 air = airVelocityAt(drag, x);
  EXPECT_NEAR((air - Vec3(-0.046, 0, -0.092)).norm(), 0.0, 1e-15);
  EXPECT_EQ(airDragForce(drag, air, x, 2e-3).norm(), 0.0);
  const Vec3 f = airDragForce(drag, Vec3::Zero(), x, 2e-3);  // a particle at rest in the lab
  EXPECT_NEAR(f.normalized().dot(air.normalized()), 1.0, 1e-12);
  EXPECT_NEAR(f.norm(), airDragMagnitude(drag, air.norm(), 2e-3), 1e-15);
}
