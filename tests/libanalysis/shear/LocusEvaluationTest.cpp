// SPDX-License-Identifier: Apache-2.0
// The evaluation's judgements: a pre-shear point above the locus within or beyond the fit's
// uncertainty, a locus without cohesion, and the scaling of shear points to the mean pre-shear.
#include <gtest/gtest.h>

#include <gsl/gsl_cdf.h>

#include <cmath>

#include "libanalysis/shear/Flowability.h"
#include "libanalysis/shear/LocusEvaluation.h"
#include "libanalysis/shear/PreshearScaling.h"
#include "libanalysis/shear/ShearEvaluation.h"
#include "libanalysis/shear/SteadyStateCircle.h"

using namespace powdertwin::shear;

namespace {

ShearToFailure point(double sigma, double tau, StressPoint preshear = {}) {
  ShearToFailure p;
  p.sigma = sigma;
  p.tauPeak = tau;
  p.preshear = preshear;
  return p;
}

// τ = 400 + 0.6 σ with residuals of ±12 Pa: a fit with a real uncertainty.
ShearPoints scatteredLocus(double preshearAbove) {
  ShearPoints sp;
  const double residual[] = {12, -12, -12, 12};
  const double sigmas[] = {800, 1600, 2400, 3200};
  for (int k = 0; k < 4; ++k) sp.points.push_back(point(sigmas[k], 400 + 0.6 * sigmas[k] + residual[k]));
  const YieldLocus fit = fitYieldLocus(sp);
  sp.preshear = {4000, fit.tauAt(4000) + preshearAbove};
  sp.preshears = {sp.preshear};
  return sp;
}

}  // namespace

TEST(LocusEvaluation, PreshearPointAboveTheLocusWithinTheFitsUncertaintyIsAccepted) {
  const ShearPoints probe = scatteredLocus(0);
  const YieldLocus fit = fitYieldLocus(probe);
  // The 95 % interval of the line at σpre: t(0.975, n − 2) × its standard error there.
  const double tolerance = gsl_cdf_tdist_Pinv(0.975, 2) * fit.tauError(4000);
  ASSERT_GT(tolerance, 5.0);

  const LocusEvaluation within = evaluateLocus(scatteredLocus(0.5 * tolerance));
  ASSERT_TRUE(within.valid()) << within.problem;
  EXPECT_NEAR(within.preshearAboveLocus, 0.5 * tolerance, 1e-9);
  EXPECT_NEAR(within.aboveLocusTolerance, tolerance, 1e-9);
  ASSERT_TRUE(within.steadyState.has_value());
  // The circle goes through the point's projection onto the locus and touches it there.
  EXPECT_NEAR(within.steadyState->tangent.sigma, 4000, 1e-6);
  EXPECT_TRUE(std::isfinite(within.ffc));
  ASSERT_FALSE(within.warnings.empty());
  EXPECT_NE(within.warnings.back().find("within the fit's uncertainty"), std::string::npos);

  const LocusEvaluation beyond = evaluateLocus(scatteredLocus(2 * tolerance));
  EXPECT_FALSE(beyond.valid());
  EXPECT_NE(beyond.problem.find("above the yield locus"), std::string::npos) << beyond.problem;
  EXPECT_TRUE(std::isnan(beyond.ffc));

  // On or below the line nothing changes and nothing is said.
  const LocusEvaluation below = evaluateLocus(scatteredLocus(-30));
  ASSERT_TRUE(below.valid());
  EXPECT_TRUE(below.warnings.empty());
  EXPECT_GT(below.steadyState->tangent.sigma, 0);
  EXPECT_LT(below.steadyState->tangent.sigma, 4000);
}

TEST(LocusEvaluation, TwoPointLociHaveNoUncertaintyToHideIn) {
  ShearPoints sp;
  sp.points = {point(1000, 1000), point(2000, 1600)};
  sp.preshear = {4000, 2800 + 3};  // 3 Pa above τ = 400 + 0.6 σ
  const LocusEvaluation e = evaluateLocus(sp);
  EXPECT_EQ(e.aboveLocusTolerance, 0.0);
  EXPECT_FALSE(e.valid());
}

TEST(LocusEvaluation, CohesionlessLocusHasNoUnconfinedStrengthNorFlowability) {
  for (double tauC : {-20.0, 0.0}) {
    SCOPED_TRACE(tauC);
    ShearPoints sp;
    for (double s : {800.0, 1600.0, 2400.0, 3200.0}) sp.points.push_back(point(s, tauC + 0.6 * s));
    sp.preshear = {4000, tauC + 0.6 * 4000 - 150};
    const LocusEvaluation e = evaluateLocus(sp);
    ASSERT_TRUE(e.valid()) << e.problem;
    EXPECT_TRUE(e.cohesionless);
    EXPECT_TRUE(std::isnan(e.sigmaC));
    EXPECT_TRUE(std::isnan(e.ffc));
    EXPECT_TRUE(std::isnan(e.sigmaT));
    EXPECT_EQ(e.unconfined.radius, 0.0);
    EXPECT_EQ(e.ffcClass, FlowabilityClass::Cohesionless);
    EXPECT_STREQ(flowabilityClassName(e.ffcClass), "cohesionless (free-flowing)");
    EXPECT_TRUE(std::isfinite(e.sigma1));  // the consolidation is still known
    ASSERT_FALSE(e.warnings.empty());
    EXPECT_NE(e.warnings.front().find("cohesionless"), std::string::npos);
  }
}

TEST(LocusEvaluation, CohesionlessLociStayOutOfTheFlowFunction) {
  EvaluatedLocus cohesive, cohesionless;
  cohesive.sample = cohesionless.sample = "x";
  cohesive.result.sigma1 = 8000;
  cohesive.result.sigmaC = 1200;
  cohesionless.result.sigma1 = 16000;
  cohesionless.result.cohesionless = true;  // σc NaN
  const auto flow = flowFunctions({cohesive, cohesionless});
  ASSERT_EQ(flow.size(), 1u);
  ASSERT_EQ(flow[0].points.size(), 1u);
  EXPECT_EQ(flow[0].points[0].sigmaC, 1200);
}

TEST(PreshearScaling, RefersEveryPointToTheMeanConsolidation) {
  // Each shear point was consolidated by its own pre-shear, 3 % above or below the mean; its
  // peak is higher or lower in proportion. Scaling by τpre,mean / τpre,i recovers the locus.
  const double tauPre = 2800;
  const double offsets[] = {1.03, 0.97, 1.02, 0.98};
  const double sigmas[] = {800, 1600, 2400, 3200};
  ShearPoints sp;
  for (int k = 0; k < 4; ++k) {
    const StressPoint pre{4000, tauPre * offsets[k]};
    sp.preshears.push_back(pre);
    sp.points.push_back(point(sigmas[k], (300 + 0.62 * sigmas[k]) * offsets[k], pre));
  }
  sp.preshear = meanOf(sp.preshears);
  ASSERT_NEAR(sp.preshear.tau, tauPre, 1e-9);

  std::vector<double> factors;
  const ShearPoints scaled = scaleToMeanPreshear(sp, &factors);
  ASSERT_EQ(factors.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(factors[static_cast<std::size_t>(k)], 1 / offsets[k], 1e-12);
    EXPECT_NEAR(scaled.points[static_cast<std::size_t>(k)].tauPeak, 300 + 0.62 * sigmas[k], 1e-9);
  }
  const LocusEvaluation plain = evaluateLocus(sp);
  EvaluationOptions options;
  options.scaleToMeanPreshear = true;
  const LocusEvaluation corrected = evaluateLocus(sp, options);
  EXPECT_FALSE(plain.preshearScaled);
  EXPECT_TRUE(corrected.preshearScaled);
  EXPECT_NEAR(corrected.locus.slope, 0.62, 1e-9);
  EXPECT_NEAR(corrected.locus.intercept, 300, 1e-6);
  EXPECT_GT(std::abs(plain.locus.intercept - 300), 10.0);  // unscaled, the scatter stays in the fit
  EXPECT_NEAR(corrected.measured.points[0].tauPeak, sp.points[0].tauPeak, 0);  // measured kept
}
