#pragma once
// Everything one yield locus yields: the fitted locus, both Mohr circles, σ1, σ2, σc, ffc and
// its class, φe, φlin, φsf, τc, σt and the friction coefficients. A pre-shear point above the
// locus is flagged (problem set, no circle, no ffc) instead of giving a wrong circle.
#include <cmath>
#include <optional>
#include <string>

#include "libanalysis/shear/Flowability.h"
#include "libanalysis/shear/FrictionCoefficients.h"
#include "libanalysis/shear/MohrCircle.h"
#include "libanalysis/shear/ShearPoints.h"
#include "libanalysis/shear/YieldLocus.h"

namespace powdertwin::shear {

struct LocusEvaluation {
  ShearPoints points;
  YieldLocus locus;                        // through the peaks (incipient flow)
  std::optional<YieldLocus> steadyLocus;   // through the steady values after the peaks
  std::optional<MohrCircle> steadyState;   // nothing when the pre-shear point lies above the locus
  MohrCircle unconfined;
  double sigma1 = NAN, sigma2 = NAN, sigmaC = NAN, ffc = NAN;  // Pa, Pa, Pa, -
  FlowabilityClass ffcClass = FlowabilityClass::NotFlowing;
  double phiE = NAN, phiLin = NAN, phiSf = NAN;  // rad
  double tauC = NAN, sigmaT = NAN;               // Pa
  FrictionCoefficients friction;
  std::string problem;  // empty when the locus is valid
  bool valid() const { return problem.empty(); }
};

// Throws std::invalid_argument / std::domain_error when no locus can be fitted at all
// (fewer than two points, a locus falling with σ).
LocusEvaluation evaluateLocus(const ShearPoints& points);

}  // namespace powdertwin::shear
