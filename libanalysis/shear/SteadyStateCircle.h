// SPDX-License-Identifier: Apache-2.0
#pragma once
// The Mohr circle of steady-state flow: through the pre-shear point, centre on the σ-axis,
// tangent to the yield locus at σ ≤ σ_pre. Its ends are the consolidation stresses σ1, σ2.
#include <stdexcept>
#include <string>

#include "libanalysis/shear/MohrCircle.h"
#include "libanalysis/shear/ShearPoints.h"
#include "libanalysis/shear/YieldLocus.h"

namespace powdertwin::shear {

// Thrown when no circle through the pre-shear point can touch the locus: the pre-shear point
// lies above the yield locus (or the tangent would lie right of it). The measurement, not the
// arithmetic, is wrong, so no circle is returned.
class PreshearAboveLocus : public std::domain_error {
 public:
  using std::domain_error::domain_error;
};

// Closed form: with φ = atan(slope), the centre c solves
//   cos²φ c² − 2 (σp + τc sinφ cosφ) c + σp² + τp² − τc² cos²φ = 0,
// radius R = c sinφ + τc cosφ, tangent point (c − R sinφ, R cosφ). Of the two roots we keep
// the one whose tangent point lies left of (or at) the pre-shear point.
MohrCircle steadyStateCircle(const YieldLocus& locus, const StressPoint& preshear);

// Effective angle of internal friction φe (rad): the line through the origin tangent to the
// steady-state circle, sin φe = (σ1 − σ2)/(σ1 + σ2).
double effectiveFrictionAngle(const MohrCircle& steadyState);

}  // namespace powdertwin::shear
