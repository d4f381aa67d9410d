// SPDX-License-Identifier: Apache-2.0
// Closed-form loci: build the steady-state circle first, derive its tangent line and a
// pre-shear point on it, and check that the evaluation returns that circle, σc and φe.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "libanalysis/shear/Flowability.h"
#include "libanalysis/shear/LocusEvaluation.h"
#include "libanalysis/shear/SteadyStateCircle.h"
#include "libanalysis/shear/SteadyStateFrictionAngle.h"
#include "libanalysis/shear/UnconfinedYieldCircle.h"
#include "libanalysis/shear/YieldLocus.h"

using namespace powdertwin::shear;

namespace {
constexpr double kRad = M_PI / 180.0;

// The line tangent to circle (c, R) at polar angle 90° + φ (its left upper side).
YieldLocus tangentLine(double c, double r, double phi) {
  YieldLocus l;
  l.slope = std::tan(phi);
  const double ts = c - r * std::sin(phi), tt = r * std::cos(phi);
  l.intercept = tt - l.slope * ts;
  return l;
}
}  // namespace

TEST(SteadyStateCircle, RecoversTheCircleItWasBuiltFrom) {
  const double c = 5000, r = 2800, phi = 32 * kRad;
  const YieldLocus locus = tangentLine(c, r, phi);
  for (double alphaDeg : {20.0, 60.0, 90.0, 110.0, 121.9}) {
    const StressPoint p{c + r * std::cos(alphaDeg * kRad), r * std::sin(alphaDeg * kRad)};
    const MohrCircle m = steadyStateCircle(locus, p);
    EXPECT_NEAR(m.center, c, 1e-6 * c) << alphaDeg;
    EXPECT_NEAR(m.radius, r, 1e-6 * c) << alphaDeg;
    EXPECT_NEAR(m.sigma1(), c + r, 1e-6 * c);
    EXPECT_NEAR(m.sigma2(), c - r, 1e-6 * c);
    EXPECT_NEAR(m.tangent.sigma, c - r * std::sin(phi), 1e-6 * c);
    EXPECT_LE(m.tangent.sigma, p.sigma + 1e-6);
    EXPECT_NEAR(effectiveFrictionAngle(m), std::asin(r / c), 1e-9);
  }
}

TEST(SteadyStateCircle, PointOnTheLocusIsItsOwnTangentPoint) {
  const YieldLocus locus = tangentLine(4000, 2000, 30 * kRad);
  const StressPoint onLine{3000, locus.tauAt(3000)};
  const MohrCircle m = steadyStateCircle(locus, onLine);
  EXPECT_NEAR(m.tangent.sigma, 3000, 1e-6);
  // Centre on the normal through the point: c = σ + τ tanφ.
  EXPECT_NEAR(m.center, 3000 + onLine.tau * std::tan(30 * kRad), 1e-6);
}

TEST(SteadyStateCircle, FlagsAPreshearPointAboveTheLocus) {
  const YieldLocus locus = tangentLine(4000, 2000, 30 * kRad);
  EXPECT_THROW(steadyStateCircle(locus, {3000, locus.tauAt(3000) * 1.05}), PreshearAboveLocus);
  ShearPoints sp;
  for (double s : {800.0, 1600.0, 2400.0, 3200.0}) sp.points.push_back({s, locus.tauAt(s), 0, false, 0, 0, {}, {}});
  sp.preshear = {4000, locus.tauAt(4000) + 50};
  const LocusEvaluation e = evaluateLocus(sp);
  EXPECT_FALSE(e.valid());
  EXPECT_FALSE(e.steadyState.has_value());
  EXPECT_TRUE(std::isnan(e.ffc));
  EXPECT_NE(e.problem.find("above the yield locus"), std::string::npos) << e.problem;
}

TEST(UnconfinedYieldCircle, ClosedForm) {
  const double phi = 35 * kRad, tc = 400;
  YieldLocus l;
  l.slope = std::tan(phi);
  l.intercept = tc;
  const MohrCircle m = unconfinedYieldCircle(l);
  const double sigmaC = 2 * tc * std::cos(phi) / (1 - std::sin(phi));
  EXPECT_NEAR(m.sigma1(), sigmaC, 1e-9 * sigmaC);
  EXPECT_NEAR(m.sigma2(), 0, 1e-9);
  // Tangent: distance from the centre to the line equals the radius.
  EXPECT_NEAR((l.slope * m.center + tc) / std::sqrt(1 + l.slope * l.slope), m.radius, 1e-9 * m.radius);
  // The same through the tensile strength σt = τc / tanφ: σc = 2 σt sinφ / (1 − sinφ).
  EXPECT_NEAR(m.sigma1(), 2 * l.tensileStrength() * std::sin(phi) / (1 - std::sin(phi)), 1e-9 * sigmaC);
  l.intercept = 0;
  EXPECT_EQ(unconfinedYieldCircle(l).sigma1(), 0.0);
  EXPECT_TRUE(std::isinf(flowability(1000, 0)));
  EXPECT_EQ(flowabilityClass(flowability(1000, 0)), FlowabilityClass::FreeFlowing);
}

TEST(Flowability, JenikeClasses) {
  EXPECT_EQ(flowabilityClass(0.5), FlowabilityClass::NotFlowing);
  EXPECT_EQ(flowabilityClass(1.5), FlowabilityClass::VeryCohesive);
  EXPECT_EQ(flowabilityClass(3.0), FlowabilityClass::Cohesive);
  EXPECT_EQ(flowabilityClass(6.5), FlowabilityClass::EasyFlowing);
  EXPECT_EQ(flowabilityClass(12.0), FlowabilityClass::FreeFlowing);
  EXPECT_STREQ(flowabilityClassName(FlowabilityClass::EasyFlowing), "easy-flowing");
}

TEST(YieldLocusFit, LeastSquaresWithUncertainties) {
  // τ = 300 + 0.6 σ plus known residuals ±10 Pa.
  const std::vector<StressPoint> pts{{1000, 910}, {2000, 1490}, {3000, 2110}, {4000, 2690}};
  const YieldLocus l = fitYieldLocus(pts);
  // Closed-form least squares: x̄ = 2500, ȳ = 1800, Sxy = 2.98e6, Sxx = 5e6.
  EXPECT_NEAR(l.slope, 2.98e6 / 5e6, 1e-12);
  EXPECT_NEAR(l.intercept, 1800 - 2500 * 0.596, 1e-9);
  EXPECT_GT(l.slopeError, 0);
  EXPECT_GT(l.rSquared, 0.99);
  EXPECT_THROW(fitYieldLocus(std::vector<StressPoint>{{1000, 900}}), std::invalid_argument);
  EXPECT_THROW(fitYieldLocus(std::vector<StressPoint>{{1000, 900}, {1000, 950}}), std::invalid_argument);
  EXPECT_THROW(fitYieldLocus(std::vector<StressPoint>{{1000, 900}, {2000, 800}}), std::domain_error);
}

TEST(SteadyStateFrictionAngle, IsTheOriginLineThroughThePreshearPoint) {
  EXPECT_NEAR(steadyStateFrictionAngle({4000, 2000}), std::atan(0.5), 1e-12);
}

TEST(RandomLoci, EvaluateWithinHalfAPercentOfTheConstruction) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> sigma(200, 200e3), phiDeg(15, 50), ffc(1.3, 40), alpha(0.1, 0.9);
  for (int i = 0; i < 300; ++i) {
    const double sp = sigma(rng), phi = phiDeg(rng) * kRad, f = ffc(rng);
    // Circle from (σpre, φ, ffc) in closed form, pre-shear point between tangent and top.
    const double s = (2 * f * std::sin(phi) + 1 - std::sin(phi)) / (2 * f - 1 + std::sin(phi));
    const double a = (M_PI / 2) + alpha(rng) * phi;
    const double c = sp / (1 + s * std::cos(a)), r = s * c;
    const YieldLocus exact = tangentLine(c, r, phi);
    ShearPoints pts;
    pts.preshear = {sp, r * std::sin(a)};
    for (double frac : {0.2, 0.4, 0.6, 0.8}) pts.points.push_back({frac * sp, exact.tauAt(frac * sp), 0, false, 0, 0, {}, {}});
    const LocusEvaluation e = evaluateLocus(pts);
    ASSERT_TRUE(e.valid()) << e.problem;
    const double sigmaC = 2 * exact.intercept * std::cos(phi) / (1 - std::sin(phi));
    EXPECT_NEAR(e.sigma1, c + r, 0.005 * (c + r));
    EXPECT_NEAR(e.sigma2, c - r, 0.005 * (c + r));
    EXPECT_NEAR(e.sigmaC, sigmaC, 0.005 * sigmaC);
    EXPECT_NEAR(e.ffc, (c + r) / sigmaC, 0.005 * (c + r) / sigmaC);
    EXPECT_NEAR(e.phiE, std::asin(s), 0.005 * std::asin(s));
    EXPECT_NEAR(e.phiLin, phi, 0.005 * phi);
  }
}
