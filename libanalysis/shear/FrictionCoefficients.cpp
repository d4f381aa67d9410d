// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/FrictionCoefficients.h"

namespace powdertwin::shear {

FrictionCoefficients frictionCoefficients(const ShearPoints& sp) {
  FrictionCoefficients out;
  double sumStatic = 0, sumDynamic = 0;
  std::size_t nStatic = 0, nDynamic = 0;
  for (const auto& p : sp.points) {
    if (!(p.sigma > 0)) continue;
    PointFriction f;
    f.sigma = p.sigma;
    f.staticCoefficient = p.tauPeak / p.sigma;
    sumStatic += f.staticCoefficient;
    ++nStatic;
    if (p.hasSteady) {
      f.dynamicCoefficient = p.tauSteady / p.sigma;
      sumDynamic += f.dynamicCoefficient;
      ++nDynamic;
    }
    out.points.push_back(f);
  }
  if (nStatic) out.staticMean = sumStatic / static_cast<double>(nStatic);
  if (nDynamic && nDynamic == nStatic) out.dynamicMean = sumDynamic / static_cast<double>(nDynamic);
  if (sp.preshear.sigma > 0) out.preshear = sp.preshear.tau / sp.preshear.sigma;
  return out;
}

}  // namespace powdertwin::shear
