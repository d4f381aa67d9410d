// SPDX-License-Identifier: Apache-2.0
#pragma once
// Everything one yield locus yields: the fitted locus, both Mohr circles, σ1, σ2, σc, ffc and
// its class, φe, φlin, φsf, τc, σt and the friction coefficients. A pre-shear point clearly
// above the locus is flagged (problem set, no circle, no ffc) instead of giving a wrong circle;
// one above it by no more than the fit's uncertainty is accepted (warning). A locus without
// cohesion has no σc, ffc or σt (NaN) and the class Cohesionless.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "libanalysis/shear/Flowability.h"
#include "libanalysis/shear/FrictionCoefficients.h"
#include "libanalysis/shear/MohrCircle.h"
#include "libanalysis/shear/ShearPoints.h"
#include "libanalysis/shear/YieldLocus.h"

namespace powdertwin::shear {

struct EvaluationOptions {
  // Scale each shear point by τpre,mean / τpre,i of the pre-shear before it (PreshearScaling.h).
  bool scaleToMeanPreshear = false;
  // A pre-shear point above the fitted locus is accepted while it lies within this two-sided
  // confidence interval of the line at σpre (Student t with n − 2 degrees of freedom times
  // the line's standard error there); with two points the line has no error and any excess
  // beyond rounding is rejected.
  double aboveLocusConfidence = 0.95;
};

struct LocusEvaluation {
  ShearPoints points;                      // as evaluated (scaled when scaling is on)
  ShearPoints measured;                    // as segmented or read
  YieldLocus locus;                        // through the peaks (incipient flow)
  std::optional<YieldLocus> steadyLocus;   // through the steady values after the peaks
  std::optional<MohrCircle> steadyState;   // nothing when the pre-shear point lies above the locus
  MohrCircle unconfined;                   // zero for a cohesionless locus
  double sigma1 = NAN, sigma2 = NAN, sigmaC = NAN, ffc = NAN;  // Pa, Pa, Pa, -
  FlowabilityClass ffcClass = FlowabilityClass::NotFlowing;
  double phiE = NAN, phiLin = NAN, phiSf = NAN;  // rad
  double tauC = NAN, sigmaT = NAN;               // Pa (σt NaN when cohesionless)
  FrictionCoefficients friction;
  bool cohesionless = false;          // τc ≤ 0: σc, ffc and σt undefined
  double preshearAboveLocus = NAN;    // Pa, τpre − τlocus(σpre) (> 0: above the locus)
  double aboveLocusTolerance = NAN;   // Pa, how far above still counts as on it (0 with two points)
  bool preshearScaled = false;
  std::vector<double> scaleFactors;   // per shear point, when scaled
  std::vector<std::string> warnings;  // valid, but worth a look (unsteady pre-shear, ...)
  std::string problem;  // empty when the locus is valid
  bool valid() const { return problem.empty(); }
};

// Throws std::invalid_argument / std::domain_error when no locus can be fitted at all
// (fewer than two points, a locus falling with σ).
LocusEvaluation evaluateLocus(const ShearPoints& points, const EvaluationOptions& options = {});

}  // namespace powdertwin::shear
