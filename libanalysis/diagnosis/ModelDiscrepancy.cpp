// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/diagnosis/ModelDiscrepancy.h"

namespace powdertwin::diagnosis {

ModelDiscrepancy ModelDiscrepancy::bundled() {
  return {{}, "bundled LIGGGHTS controls (not yet estimated)"};
}

}  // namespace powdertwin::diagnosis
