// SPDX-License-Identifier: Apache-2.0
#pragma once
// The Mohr circle through the origin tangent to the yield locus: its σ1 is the unconfined
// yield strength σc. With φ = atan(slope): σc = 2 τc cosφ / (1 − sinφ). A locus without
// cohesion (τc ≤ 0) gives σc = 0: the powder has no strength unconfined.
#include "libanalysis/shear/MohrCircle.h"
#include "libanalysis/shear/YieldLocus.h"

namespace powdertwin::shear {

MohrCircle unconfinedYieldCircle(const YieldLocus& locus);

}  // namespace powdertwin::shear
