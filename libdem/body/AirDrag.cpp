// SPDX-License-Identifier: Apache-2.0
#include "libdem/body/AirDrag.h"

#include <cmath>
#include <numbers>

#include "libdem/core/Errors.h"

namespace powdertwin::dem {

double airDragMagnitude(const AirDrag& drag, double w, double d) {
  const double area = std::numbers::pi / 4.0 * d * d;
  double zetaW2;
  if (drag.constantZeta > 0.0) {
    zetaW2 = drag.constantZeta * w * w;
  } else {
    const double nu = drag.airViscosity / drag.airDensity;
    const double a = std::sqrt(72.0 * nu / d) + std::sqrt(w);
    zetaW2 = a * a * w / 3.0;
  }
  return drag.alphaCG * drag.airDensity * area * zetaW2 / 2.0;
}

Vec3 airVelocityAt(const AirDrag& drag, const Vec3& x) {
  return drag.airVelocity + drag.airAngularVelocity.cross(x - drag.airRotationOrigin);
}

Vec3 airDragForce(const AirDrag& drag, const Vec3& velocity, const Vec3& position, double diameter) {
  const Vec3 rel = velocity - airVelocityAt(drag, position);
  const double w = rel.norm();
  if (w == 0.0) return Vec3::Zero();
  return (-airDragMagnitude(drag, w, diameter) / w) * rel;
}

void validate(const AirDrag& drag) {
  if (!std::isfinite(drag.alphaCG) || drag.alphaCG < 0.0)
    throw ParameterError("air drag: alpha_CG must be a number >= 0");
  if (!drag.enabled()) return;
  if (!std::isfinite(drag.airDensity) || drag.airDensity <= 0.0)
    throw ParameterError("air drag: air density must be positive (kg/m^3)");
  if (!std::isfinite(drag.airViscosity) || drag.airViscosity <= 0.0)
    throw ParameterError("air drag: air viscosity must be positive (Pa s)");
  if (!drag.airVelocity.allFinite() || !drag.airAngularVelocity.allFinite() || !drag.airRotationOrigin.allFinite())
    throw ParameterError("air drag: air velocity is not finite");
  if (!std::isfinite(drag.constantZeta) || drag.constantZeta < 0.0)
    throw ParameterError("air drag: constant drag coefficient must be >= 0");
}

}  // namespace powdertwin::dem
