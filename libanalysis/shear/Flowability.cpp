// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/Flowability.h"

#include <cmath>
#include <limits>

namespace powdertwin::shear {

double flowability(double sigma1, double sigmaC) {
  if (!(sigmaC > 0)) return std::numeric_limits<double>::infinity();
  return sigma1 / sigmaC;
}

FlowabilityClass flowabilityClass(double ffc) {
  if (ffc < 1) return FlowabilityClass::NotFlowing;
  if (ffc < 2) return FlowabilityClass::VeryCohesive;
  if (ffc < 4) return FlowabilityClass::Cohesive;
  if (ffc < 10) return FlowabilityClass::EasyFlowing;
  return FlowabilityClass::FreeFlowing;
}

const char* flowabilityClassName(FlowabilityClass c) {
  switch (c) {
    case FlowabilityClass::NotFlowing: return "not flowing";
    case FlowabilityClass::VeryCohesive: return "very cohesive";
    case FlowabilityClass::Cohesive: return "cohesive";
    case FlowabilityClass::EasyFlowing: return "easy-flowing";
    case FlowabilityClass::FreeFlowing: return "free-flowing";
    case FlowabilityClass::Cohesionless: return "cohesionless (free-flowing)";
  }
  return "?";
}

}  // namespace powdertwin::shear
