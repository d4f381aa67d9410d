// SPDX-License-Identifier: Apache-2.0
#pragma once
// Angle of internal friction at steady-state flow φsf. We use the ratio of shear to normal
// stress in the shear zone at steady flow, i.e. at the pre-shear point:
//   φsf = arctan(τ_pre / σ_pre),
// the slope angle of the line through the origin and the steady-state point, following the
// description of steady-state flow in D. Schulze, "Powders and Bulk Solids" (Springer, 2008),
// ch. 3. It is bounded above by φe (the origin line tangent to the same circle).
#include "libanalysis/shear/ShearPoints.h"

namespace powdertwin::shear {

double steadyStateFrictionAngle(const StressPoint& preshear);  // rad

}  // namespace powdertwin::shear
