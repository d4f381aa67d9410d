// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/LocusEvaluation.h"

#include <gsl/gsl_cdf.h>

#include <cstdio>

#include "libanalysis/shear/PreshearScaling.h"
#include "libanalysis/shear/SteadyStateCircle.h"
#include "libanalysis/shear/SteadyStateFrictionAngle.h"
#include "libanalysis/shear/UnconfinedYieldCircle.h"

namespace powdertwin::shear {

namespace {
std::string pa(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f Pa", v);
  return buf;
}

// Half-width of the confidence interval of the fitted line at σ (0 when the fit has no error).
double lineTolerance(const YieldLocus& locus, double sigma, double confidence) {
  if (locus.pointCount < 3) return 0.0;
  const double se = locus.tauError(sigma);
  if (!std::isfinite(se)) return 0.0;
  return gsl_cdf_tdist_Pinv(0.5 + 0.5 * confidence, static_cast<double>(locus.pointCount - 2)) * se;
}
}  // namespace

LocusEvaluation evaluateLocus(const ShearPoints& measured, const EvaluationOptions& options) {
  LocusEvaluation e;
  e.measured = measured;
  e.preshearScaled = options.scaleToMeanPreshear;
  e.points = options.scaleToMeanPreshear ? scaleToMeanPreshear(measured, &e.scaleFactors) : measured;
  const ShearPoints& points = e.points;
  e.locus = fitYieldLocus(points);
  e.phiLin = e.locus.phiLin();
  e.tauC = e.locus.cohesion();
  e.phiSf = steadyStateFrictionAngle(points.preshear);
  e.friction = frictionCoefficients(points);
  bool allSteady = !points.points.empty();
  for (const auto& p : points.points) allSteady = allSteady && p.hasSteady;
  if (allSteady) {
    try {
      e.steadyLocus = fitSteadyShearLocus(points);
    } catch (const std::exception&) {
      // The steady values are optional extras; a degenerate steady locus only drops them.
    }
  }
  // Without cohesion there is no unconfined strength to divide by: no σc, ffc or σt.
  e.cohesionless = !(e.tauC > 0);
  if (e.cohesionless) {
    e.warnings.push_back("cohesionless yield locus (τc = " + pa(e.tauC) + " ≤ 0): σc, ffc and σt are undefined");
  } else {
    e.sigmaT = e.locus.tensileStrength();
    e.unconfined = unconfinedYieldCircle(e.locus);
    e.sigmaC = e.unconfined.sigma1();
  }
  if (const std::size_t n = points.unsteadyPreshears())
    e.warnings.push_back(std::to_string(n) + " of " + std::to_string(points.preshearChecks.size()) +
                         " pre-shear(s) did not reach steady state" +
                         (n < points.preshearChecks.size() ? " (left out of the consolidation point)"
                                                           : " (none did: the consolidation point is their mean)"));

  // A pre-shear point above the line by no more than the line's own uncertainty is on the
  // locus as far as the data can tell: its circle is drawn through its projection onto the
  // locus (the tangent point is then the pre-shear point itself).
  StressPoint preshear = points.preshear;
  e.preshearAboveLocus = preshear.tau - e.locus.tauAt(preshear.sigma);
  e.aboveLocusTolerance = lineTolerance(e.locus, preshear.sigma, options.aboveLocusConfidence);
  if (e.preshearAboveLocus > 0 && e.preshearAboveLocus <= e.aboveLocusTolerance) {
    preshear.tau = e.locus.tauAt(preshear.sigma);
    e.warnings.push_back("pre-shear point " + pa(e.preshearAboveLocus) + " above the yield locus, within the fit's " +
                         "uncertainty (± " + pa(e.aboveLocusTolerance) + "): taken as on the locus");
  }
  try {
    const MohrCircle c = steadyStateCircle(e.locus, preshear);
    e.steadyState = c;
    e.sigma1 = c.sigma1();
    e.sigma2 = c.sigma2();
    e.phiE = effectiveFrictionAngle(c);
    if (e.cohesionless) {
      e.ffcClass = FlowabilityClass::Cohesionless;
    } else {
      e.ffc = flowability(e.sigma1, e.sigmaC);
      e.ffcClass = flowabilityClass(e.ffc);
    }
  } catch (const PreshearAboveLocus& err) {
    e.problem = err.what();
    if (e.preshearAboveLocus > 0)
      e.problem += " (more than the fit's uncertainty there, ± " + pa(e.aboveLocusTolerance) + ")";
  }
  return e;
}

}  // namespace powdertwin::shear
