// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/PreshearScaling.h"

namespace powdertwin::shear {

ShearPoints scaleToMeanPreshear(const ShearPoints& points, std::vector<double>* factors) {
  ShearPoints out = points;
  if (factors) factors->clear();
  for (auto& p : out.points) {
    const double f = p.preshear.tau > 0 && points.preshear.tau > 0 ? points.preshear.tau / p.preshear.tau : 1.0;
    p.tauPeak *= f;
    p.tauSteady *= f;
    if (factors) factors->push_back(f);
  }
  return out;
}

}  // namespace powdertwin::shear
