// SPDX-License-Identifier: Apache-2.0
#pragma once
// Flowability ffc = σ1/σc and Jenike's classes: < 1 not flowing, 1–2 very cohesive,
// 2–4 cohesive, 4–10 easy-flowing, > 10 free-flowing. A locus without cohesion (τc ≤ 0) has
// no σc and so no ffc: it is classed Cohesionless, never by a number.
#include <string>

namespace powdertwin::shear {

enum class FlowabilityClass { NotFlowing, VeryCohesive, Cohesive, EasyFlowing, FreeFlowing, Cohesionless };

// +infinity when σc is zero (no unconfined strength).
double flowability(double sigma1, double sigmaC);

FlowabilityClass flowabilityClass(double ffc);

// "not flowing", "very cohesive", "cohesive", "easy-flowing", "free-flowing",
// "cohesionless (free-flowing)".
const char* flowabilityClassName(FlowabilityClass c);

}  // namespace powdertwin::shear
