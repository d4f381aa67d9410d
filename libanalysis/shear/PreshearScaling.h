// SPDX-License-Identifier: Apache-2.0
#pragma once
// Consolidation differences between the pre-shears of one locus: each shear point was
// consolidated by the pre-shear just before it, whose τpre,i differs a little from the locus's
// mean τpre. Scaling the point's shear stresses by τpre,mean / τpre,i refers every point to the
// same consolidation. Whether ASTM D6773 (Schulze ring shear tester) prescribes this scaling
// could not be confirmed from its text here, so it is an option and off by default; the
// default evaluation is unscaled, as before (docs/shear.md, "Pre-shear scaling").
#include <vector>

#include "libanalysis/shear/ShearPoints.h"

namespace powdertwin::shear {

// The points with τpeak and τsteady of point i multiplied by factor i = τpre,mean / τpre,i
// (τpre,mean = points.preshear.tau). A point whose pre-shear has no positive τ keeps factor 1.
ShearPoints scaleToMeanPreshear(const ShearPoints& points, std::vector<double>* factors = nullptr);

}  // namespace powdertwin::shear
