// SPDX-License-Identifier: Apache-2.0
// Closed-form checks of the contact laws: restitution, Hertz force and contact time,
// static/dynamic friction on an incline, rolling resistance, SJKR pull-off, coarse graining.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "libdem/contact/SimplifiedJKR.h"
#include "libdem/core/CoarseGraining.h"
#include "tests/libdem/DemTestSupport.h"

using namespace powdertwin::dem;
using namespace powdertwin::dem::testing;

namespace {

struct Collision {
  double restitution;
  double contactTime;
  double maxOverlap;
};

// Head-on collision of two equal spheres approaching at +-v0.
Collision collide(double e, double r, double v0, double dt) {
  OneMaterial m = oneMaterial(props(e, 0.5));
  Simulation sim(m.table, quiet(dt));
  const double gap = 0.01 * r;
  sim.addParticle(Vec3(-r - gap, 0, 0), r, m.id, Vec3(v0, 0, 0));
  sim.addParticle(Vec3(r + gap, 0, 0), r, m.id, Vec3(-v0, 0, 0));
  Collision c{0, 0, 0};
  std::int64_t touching = 0;
  for (int s = 0; s < 200000; ++s) {
    sim.step();
    const auto snap = sim.snapshot();
    const double overlap = 2 * r - (snap.position[1] - snap.position[0]).norm();
    if (overlap > 0) {
      ++touching;
      c.maxOverlap = std::max(c.maxOverlap, overlap);
    } else if (touching > 0) {
      c.restitution = (snap.velocity[1].x() - snap.velocity[0].x()) / (2 * v0);
      break;
    }
  }
  c.contactTime = static_cast<double>(touching) * dt;
  return c;
}

}  // namespace

TEST(HertzMindlin, RestitutionMatchesWithinOnePercent) {
  for (double e : {0.3, 0.5, 0.7, 0.9}) {
    const Collision c = collide(e, 1e-3, 0.5, 1e-6);
    EXPECT_NEAR(c.restitution / e, 1.0, 0.01) << "e = " << e;
  }
}

TEST(HertzMindlin, ForceOverlapMatchesHertz) {
  OneMaterial m = oneMaterial(props(0.5, 0.5));
  const double r = 1e-3;
  const double ystar = effectiveYoungModulus(m.table.material(0), m.table.material(0));
  for (double delta : {1e-6, 5e-6, 2e-5}) {
    Simulation sim(m.table, quiet());
    sim.addParticle(Vec3(0, 0, 0), r, m.id);
    sim.addParticle(Vec3(2 * r - delta, 0, 0), r, m.id);
    sim.addWall(floorWall(m.id, -r + delta));  // the first sphere also presses on a wall
    sim.prepare();  // evaluates the forces of the state as placed
    const double reff = r / 2;
    const double expectedPair = 4.0 / 3.0 * ystar * std::sqrt(reff) * std::pow(delta, 1.5);
    const double expectedWall = 4.0 / 3.0 * ystar * std::sqrt(r) * std::pow(delta, 1.5);
    // Particle 1 (id order is preserved in the snapshot) only touches particle 0.
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.id[i] == 1) {
        EXPECT_NEAR(p.force(i).x() / expectedPair, 1.0, 2e-3) << "delta " << delta;
      } else {
        EXPECT_NEAR(p.force(i).z() / expectedWall, 1.0, 2e-3) << "delta " << delta;
        EXPECT_NEAR(-p.force(i).x() / expectedPair, 1.0, 2e-3) << "delta " << delta;
      }
    }
    // Both spheres rest on the floor with the same overlap.
    EXPECT_NEAR(-sim.wallLoad(0).force.z() / (2 * expectedWall), 1.0, 2e-3);
  }
}

TEST(HertzMindlin, ContactTimeAndMaxOverlapMatchClosedForm) {
  // Elastic Hertz impact: delta_max = (15 m* v^2 / (16 Y* sqrt(R*)))^(2/5), t_c = 2.9432 delta_max / v.
  const double r = 1e-3, v0 = 0.5, v = 2 * v0;
  const Collision c = collide(1.0, r, v0, 2e-7);
  const Material mat{"p", 5e6, 0.3, 4700};
  const double ystar = effectiveYoungModulus(mat, mat);
  const double mstar = 0.5 * 4700 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double dmax = std::pow(15.0 * mstar * v * v / (16.0 * ystar * std::sqrt(r / 2)), 0.4);
  EXPECT_NEAR(c.maxOverlap / dmax, 1.0, 2e-3);
  EXPECT_NEAR(c.contactTime / (2.94328 * dmax / v), 1.0, 5e-3);
  EXPECT_NEAR(c.restitution, 1.0, 2e-3);
}

TEST(CoarseGraining, HertzContactTimeScalesWithFactorRestitutionUnchanged) {
  const CoarseGraining cg{4.0};
  const Collision small = collide(0.5, 1e-3, 0.5, 2e-7);
  const Collision big = collide(0.5, cg.radius(1e-3), 0.5, 8e-7);
  EXPECT_NEAR(big.contactTime / small.contactTime, cg.factor, 0.02 * cg.factor);
  EXPECT_NEAR(big.restitution, small.restitution, 0.005);
}

TEST(CoarseGraining, UnscaledCohesionLosesAgainstWeightAsOneOverF) {
  // k is used as given (LIGGGHTS 3.8 and the paper): at the same relative overlap F_coh = k A
  // grows as f^2, the weight as f^3.
  const double r = 1e-3, k = 1e5, rel = 0.01;
  const auto ratio = [&](double f) {
    const CoarseGraining cg{f};
    const double rs = cg.radius(r);
    const double d = 2 * rs * (1 - rel);
    const double force = cohesionForce(k, pairContactArea(d, rs, rs));
    const double weight = 4700 * 4.0 / 3.0 * std::numbers::pi * rs * rs * rs * 9.81;
    return force / weight;
  };
  EXPECT_NEAR(ratio(10.0) / ratio(1.0), 0.1, 1e-9);
  EXPECT_NEAR(ratio(200.0) / ratio(1.0), 1.0 / 200.0, 1e-9);
}

namespace {

// A sphere that cannot roll (rotation locked, like a glued block) resting on a floor; gravity
// is tilted slowly to angle theta, then held. Returns the final tangential velocity and the
// measured tangential acceleration over the hold.
struct Incline {
  double finalSpeed;
  double acceleration;
};

Incline incline(double theta, double muS, double muD) {
  OneMaterial m = oneMaterial(props(0.5, muS, muD));
  SimulationSettings s = quiet(2e-6);
  const double g = 9.81;
  s.gravity = Vec3(0, 0, -g);
  Simulation sim(m.table, s);
  const double r = 1e-3;
  sim.addParticle(Vec3(0, 0, r), r, m.id);
  sim.addWall(floorWall(m.id));
  sim.lockRotation(0);
  sim.run(20000);  // settle
  const int ramp = 20000;
  for (int k = 1; k <= ramp; ++k) {
    const double a = theta * k / ramp;
    sim.setGravity(Vec3(g * std::sin(a), 0, -g * std::cos(a)));
    sim.step();
  }
  const double v1 = sim.snapshot().velocity[0].x();
  const int hold = 20000;
  sim.run(hold);
  const double v2 = sim.snapshot().velocity[0].x();
  return {std::fabs(v2), (v2 - v1) / (hold * 2e-6)};
}

}  // namespace

TEST(TangentialHistory, BlockSticksBelowStaticFrictionAndSlidesWithDynamic) {
  const double muS = 0.5, muD = 0.3, g = 9.81;
  const Incline stick = incline(std::atan(0.45), muS, muD);
  EXPECT_LT(stick.finalSpeed, 1e-4);
  const double theta = std::atan(0.6);
  const Incline slide = incline(theta, muS, muD);
  EXPECT_NEAR(slide.acceleration / (g * (std::sin(theta) - muD * std::cos(theta))), 1.0, 0.01);
}

TEST(TangentialHistory, EqualCoefficientsGiveOneCoulombLimit) {
  const double mu = 0.4, g = 9.81;
  EXPECT_LT(incline(std::atan(0.37), mu, mu).finalSpeed, 1e-4);
  const double theta = std::atan(0.5);
  const Incline slide = incline(theta, mu, mu);
  EXPECT_NEAR(slide.acceleration / (g * (std::sin(theta) - mu * std::cos(theta))), 1.0, 0.01);
}

namespace {

double rollingDeceleration(RollingModel model, double muR) {
  PairProperties p = props(0.5, 0.5);
  p.rolling = model;
  p.rollingFriction = muR;
  OneMaterial m = oneMaterial(p);
  SimulationSettings s = quiet(2e-6);
  s.gravity = Vec3(0, 0, -9.81);
  Simulation sim(m.table, s);
  const double r = 1e-3, v0 = 0.05;
  sim.addParticle(Vec3(0, 0, r), r, m.id);
  sim.addWall(floorWall(m.id));
  sim.run(20000);  // settle on the floor
  const Vec3 x = sim.snapshot().position[0];
  sim.setParticleState(0, x, Vec3(v0, 0, 0), Vec3(0, v0 / r, 0));  // pure rolling along +x
  sim.run(5000);
  const double v1 = sim.snapshot().velocity[0].x();
  sim.run(20000);
  const double v2 = sim.snapshot().velocity[0].x();
  return -(v2 - v1) / (20000 * 2e-6);
}

}  // namespace

TEST(RollingResistance, CdtSphereDeceleratesAtFiveSeventhsMuRG) {
  const double muR = 0.05;
  EXPECT_NEAR(rollingDeceleration(RollingModel::CDT, muR) / (5.0 / 7.0 * muR * 9.81), 1.0, 0.02);
}

TEST(RollingResistance, Epsd2SaturatesToTheSameDeceleration) {
  const double muR = 0.05;
  EXPECT_NEAR(rollingDeceleration(RollingModel::EPSD2, muR) / (5.0 / 7.0 * muR * 9.81), 1.0, 0.02);
}

TEST(RollingResistance, NoModelNoDeceleration) {
  EXPECT_NEAR(rollingDeceleration(RollingModel::None, 0.0), 0.0, 0.005);
}

namespace {

// A sphere resting on a frictionless floor (no tangential force, so spin and translation do not
// couple), then set spinning about `spin`; returns the angular velocity after each step.
std::vector<Vec3> spinOnFloor(RollingModel model, double muR, const Vec3& spin, int steps) {
  PairProperties p = props(0.5, 0.0);
  p.rolling = model;
  p.rollingFriction = muR;
  OneMaterial m = oneMaterial(p);
  SimulationSettings s = quiet(2e-6);
  s.gravity = Vec3(0, 0, -9.81);
  Simulation sim(m.table, s);
  const double r = 1e-3;
  sim.addParticle(Vec3(0, 0, r), r, m.id);
  sim.addWall(floorWall(m.id));
  sim.run(20000);  // settle on the floor
  sim.setParticleState(0, sim.snapshot().position[0], Vec3::Zero(), spin);
  std::vector<Vec3> w;
  for (int k = 0; k < steps; ++k) {
    sim.step();
    w.push_back(sim.snapshot().angularVelocity[0]);
  }
  return w;
}

struct Resting {
  double mass, overlap, weight;
};

Resting restingOnFloor(double r) {
  const Material mat{"p", 5e6, 0.3, 4700};
  const double mass = 4700 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double weight = mass * 9.81;
  // m g = 4/3 Y* sqrt(r) delta^1.5 (a wall: R* = r)
  const double delta = std::pow(weight / (4.0 / 3.0 * effectiveYoungModulus(mat, mat) * std::sqrt(r)), 2.0 / 3.0);
  return {mass, delta, weight};
}

}  // namespace

TEST(RollingResistance, Epsd2SpringStiffnessIsKtTimesRSquared) {
  // Below the cap the EPSD2 spring alone turns the spin back: I theta'' = -k_r theta with
  // k_r = kt r^2, kt = 8 G* sqrt(r delta), I = 2/5 m r^2, so the spin oscillates at
  // sqrt(kt / (0.4 m)) (LIGGGHTS 3.8; the old 2.25 kn mu_r^2 r^2 would be 2.2 times softer here).
  const double r = 1e-3, dt = 2e-6;
  const Resting rest = restingOnFloor(r);
  const Material mat{"p", 5e6, 0.3, 4700};
  const double kt = 8.0 * effectiveShearModulus(mat, mat) * std::sqrt(r * rest.overlap);
  const double period = 2.0 * std::numbers::pi / std::sqrt(kt / (0.4 * rest.mass));
  const auto w = spinOnFloor(RollingModel::EPSD2, 0.5, Vec3(0, 0.5, 0), static_cast<int>(6 * period / dt));
  std::vector<double> crossings;  // times where w_y changes sign, interpolated
  for (std::size_t k = 1; k < w.size(); ++k)
    if ((w[k - 1].y() > 0) != (w[k].y() > 0))
      crossings.push_back(dt * (static_cast<double>(k) - w[k].y() / (w[k].y() - w[k - 1].y())));
  ASSERT_GE(crossings.size(), 8u);
  const double measured = 2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  EXPECT_NEAR(measured / period, 1.0, 0.01);
  // Undamped: the amplitude is still the initial spin.
  double peak = 0;
  for (std::size_t k = w.size() / 2; k < w.size(); ++k) peak = std::max(peak, std::fabs(w[k].y()));
  EXPECT_NEAR(peak / 0.5, 1.0, 0.02);
}

TEST(RollingResistance, CdtTorqueFromTheElasticForceWeakenedBySpinAboutTheNormal) {
  // CDT at a wall: |M| = mu_r Fel r |w_t| / |w| with Fel = kn delta = m g at rest (LIGGGHTS 3.8),
  // so a resting sphere spun about a horizontal axis loses spin at 5/2 mu_r g / r, and at
  // 1/sqrt(2) of that rate when it spins as fast about the vertical; the vertical spin stays.
  const double r = 1e-3, dt = 2e-6, muR = 0.05;
  const double rate = 2.5 * muR * 9.81 / r;
  const int steps = 200;
  const auto pure = spinOnFloor(RollingModel::CDT, muR, Vec3(0, 20, 0), steps);
  const auto tilted = spinOnFloor(RollingModel::CDT, muR, Vec3(0, 20, 20), steps);
  const double ratePure = (pure.front().y() - pure.back().y()) / ((steps - 1) * dt);
  const double rateTilted = (tilted.front().y() - tilted.back().y()) / ((steps - 1) * dt);
  EXPECT_NEAR(ratePure / rate, 1.0, 0.01);
  EXPECT_NEAR(rateTilted / ratePure, 1.0 / std::sqrt(2.0), 0.01);
  EXPECT_EQ(tilted.back().z(), 20.0);
}

namespace {

// Sphere hanging under a ceiling by SJKR cohesion; the pull of gravity is ramped slowly to
// `pull`. Returns whether it is still attached.
bool staysAttached(double k, double pull) {
  PairProperties p = props(0.5, 0.5);
  p.cohesionEnergyDensity = k;
  OneMaterial m = oneMaterial(p);
  SimulationSettings s = quiet(2e-6);
  Simulation sim(m.table, s);
  const double r = 1e-3;
  Wall ceiling;
  ceiling.name = "ceiling";
  ceiling.geometry = PlaneWall{Vec3::Zero(), -Vec3::UnitZ()};
  sim.addWall(ceiling);
  sim.addParticle(Vec3(0, 0, -r + 1e-7), r, m.id);
  sim.run(5000);
  const int ramp = 60000;
  for (int k2 = 1; k2 <= ramp; ++k2) {
    sim.setGravity(Vec3(0, 0, -pull * k2 / ramp));
    sim.step();
  }
  sim.run(5000);
  return sim.snapshot().position[0].z() > -r;
}

}  // namespace

TEST(SimplifiedJKR, PullOffForceAtTheClosedFormMaximum) {
  // Wall contact: F(delta) = k pi (2 r delta - delta^2) - 4/3 Y* sqrt(r) delta^1.5 (attractive);
  // the sphere tears off when its weight exceeds the maximum of F.
  const double r = 1e-3, k = 2e5;
  const Material mat{"p", 5e6, 0.3, 4700};
  const double ystar = effectiveYoungModulus(mat, mat);
  double best = 0;
  for (int i = 1; i <= 200000; ++i) {
    const double d = 1e-4 * i / 200000.0;
    best = std::max(best, k * std::numbers::pi * (2 * r * d - d * d) - 4.0 / 3.0 * ystar * std::sqrt(r) * std::pow(d, 1.5));
  }
  const double mass = 4700 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double gPullOff = best / mass;
  EXPECT_TRUE(staysAttached(k, 0.97 * gPullOff));
  EXPECT_FALSE(staysAttached(k, 1.03 * gPullOff));
}
