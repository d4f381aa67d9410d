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
// Both are written without jumps so that contacts can share a vector loop.
#include <cmath>

#include "libdem/contact/ContactVector.h"

namespace powdertwin::dem {

inline CVec3 rollingTorqueCDT(CVec3 w, double rollingFriction, double effRadius, double normalForceAbs) {
  const double w2 = squaredNorm(w);
  // Below a spin of 1e-9 rad/s the direction is numerical noise; no torque avoids chatter at rest.
  const bool spinning = w2 >= 1e-18;
  const double k = spinning ? -rollingFriction * effRadius * normalForceAbs / std::sqrt(spinning ? w2 : 1.0) : 0.0;
  return k * w;
}

// Returns the new spring torque, which is also the torque on i.
inline CVec3 rollingTorqueEPSD2(CVec3 spring, CVec3 n, CVec3 w, double dt, double normalStiffness,
                                double rollingFriction, double effRadius, double normalForceAbs) {
  const double kr = 2.25 * normalStiffness * rollingFriction * rollingFriction * effRadius * effRadius;
  CVec3 m = spring - dot(spring, n) * n;
  m = m - (kr * dt) * w;
  const double cap = rollingFriction * effRadius * normalForceAbs;
  const double m2 = squaredNorm(m);
  const bool capped = m2 > cap * cap;
  return (capped ? cap / std::sqrt(capped ? m2 : 1.0) : 1.0) * m;
}

}  // namespace powdertwin::dem
