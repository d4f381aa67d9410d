// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/ShearSeries.h"

namespace powdertwin::shear {

const char* phaseName(ShearPhase phase) {
  switch (phase) {
    case ShearPhase::Unknown: return "unknown";
    case ShearPhase::PreShear: return "preshear";
    case ShearPhase::ShearToFailure: return "shear";
  }
  return "unknown";
}

}  // namespace powdertwin::shear
