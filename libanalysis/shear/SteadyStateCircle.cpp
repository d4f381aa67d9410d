// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/SteadyStateCircle.h"

#include <cmath>
#include <algorithm>
#include <cstdio>

namespace powdertwin::shear {

namespace {
std::string kPaTo1Pa(double pa) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f kPa", pa / 1000.0);
  return buf;
}
}  // namespace

MohrCircle steadyStateCircle(const YieldLocus& locus, const StressPoint& p) {
  const double phi = locus.phiLin();
  const double s = std::sin(phi), co = std::cos(phi), b = locus.intercept;
  const double scale = std::max({std::abs(p.sigma), std::abs(p.tau), std::abs(b), 1.0});
  const double above = p.tau - locus.tauAt(p.sigma);
  // A point on the line (within rounding) is its own tangent point.
  if (above > 1e-9 * scale)
    throw PreshearAboveLocus("the pre-shear point (" + kPaTo1Pa(p.sigma) + ", " + kPaTo1Pa(p.tau) + ") lies " + kPaTo1Pa(above) +
                             " above the yield locus: no steady-state Mohr circle touches the locus; check the "
                             "pre-shear (not at steady state?) or the shear points");
  const double half = p.sigma + b * s * co;
  const double a = co * co;
  const double c0 = p.sigma * p.sigma + p.tau * p.tau - b * b * co * co;
  double disc = half * half - a * c0;
  if (disc < 0) disc = 0;  // only rounding can make it negative once the point is on or below the line
  const double root = std::sqrt(disc);
  MohrCircle best;
  bool found = false;
  for (double c : {(half - root) / a, (half + root) / a}) {
    const double r = c * s + b * co;
    if (!(r > 0)) continue;
    const double tangentSigma = c - r * s;
    if (tangentSigma > p.sigma + 1e-9 * scale) continue;
    // Of the admissible circles the one tangent nearest to the pre-shear point is the
    // consolidation circle (the other root touches right of it).
    if (!found || tangentSigma > best.tangent.sigma) {
      best.center = c;
      best.radius = r;
      best.tangent = {tangentSigma, r * co};
      found = true;
    }
  }
  if (!found)
    throw PreshearAboveLocus("no Mohr circle through the pre-shear point (" + kPaTo1Pa(p.sigma) + ", " + kPaTo1Pa(p.tau) +
                             ") touches the yield locus left of it");
  return best;
}

double effectiveFrictionAngle(const MohrCircle& c) {
  if (!(c.center > 0)) return NAN;
  return std::asin(std::min(1.0, c.radius / c.center));
}

}  // namespace powdertwin::shear
