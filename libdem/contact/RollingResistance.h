#pragma once
// Rolling resistance, LIGGGHTS' two usual models. w is the relative rolling angular velocity
// (omega_i - omega_j projected onto the tangent plane; at a wall the particle's absolute spin).
//
// CDT (constant directional torque): M = -mu_r R* |Fn| w/|w|. A sphere rolling on a plane
// then decelerates at a = 5/7 mu_r g.
//
// EPSD2 (elastic-plastic spring, no damper): an incremental torque spring
//   M -= k_r w dt, k_r = 2.25 kn mu_r^2 R*^2, projected onto the tangent plane each step and
//   capped at |M| <= mu_r R* |Fn| (where it turns into the CDT torque).
// Coarse graining: mu_r is dimensionless and carries over unchanged.
#include <cmath>

#include "libdem/core/Vec3.h"

namespace powdertwin::dem {

inline Vec3 rollingTorqueCDT(const Vec3& w, double rollingFriction, double effRadius,
                             double normalForceAbs) {
  const double wn = w.norm();
  // Below this spin the direction is numerical noise; no torque avoids chatter at rest.
  if (wn < 1e-9) return Vec3::Zero();
  return (-rollingFriction * effRadius * normalForceAbs / wn) * w;
}

template <bool UpdateHistory = true>
inline Vec3 rollingTorqueEPSD2(Vec3& spring, const Vec3& n, const Vec3& w, double dt,
                               double normalStiffness, double rollingFriction, double effRadius,
                               double normalForceAbs) {
  const double kr = 2.25 * normalStiffness * rollingFriction * rollingFriction * effRadius * effRadius;
  Vec3 m = spring - spring.dot(n) * n;
  m -= kr * dt * w;
  const double cap = rollingFriction * effRadius * normalForceAbs;
  const double m2 = m.squaredNorm();
  if (m2 > cap * cap) m *= cap / std::sqrt(m2);
  if constexpr (UpdateHistory) spring = m;
  return m;
}

}  // namespace powdertwin::dem
