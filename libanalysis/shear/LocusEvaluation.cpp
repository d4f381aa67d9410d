#include "libanalysis/shear/LocusEvaluation.h"

#include "libanalysis/shear/SteadyStateCircle.h"
#include "libanalysis/shear/SteadyStateFrictionAngle.h"
#include "libanalysis/shear/UnconfinedYieldCircle.h"

namespace powdertwin::shear {

LocusEvaluation evaluateLocus(const ShearPoints& points) {
  LocusEvaluation e;
  e.points = points;
  e.locus = fitYieldLocus(points);
  e.phiLin = e.locus.phiLin();
  e.tauC = e.locus.cohesion();
  e.sigmaT = e.locus.tensileStrength();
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
  e.unconfined = unconfinedYieldCircle(e.locus);
  e.sigmaC = e.unconfined.sigma1();
  try {
    const MohrCircle c = steadyStateCircle(e.locus, points.preshear);
    e.steadyState = c;
    e.sigma1 = c.sigma1();
    e.sigma2 = c.sigma2();
    e.phiE = effectiveFrictionAngle(c);
    e.ffc = flowability(e.sigma1, e.sigmaC);
    e.ffcClass = flowabilityClass(e.ffc);
  } catch (const PreshearAboveLocus& err) {
    e.problem = err.what();
  }
  return e;
}

}  // namespace powdertwin::shear
