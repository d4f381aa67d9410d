// SPDX-License-Identifier: Apache-2.0
#pragma once
// Rolling resistance, LIGGGHTS 3.8's two usual models (`rolling_friction cdt` and `epsd2`).
// w is the relative angular velocity omega_i - omega_j (at a wall the particle's absolute
// spin), n the contact normal; the torque returned acts on i (j takes its negative).
//
// CDT (constant directional torque), from the elastic normal force only:
//   M = -mu_r Fel R* (w - (w.n) n) / |w|,   Fel = kn delta (no damping, no cohesion),
// R* = r at a wall. LIGGGHTS takes the direction of the whole w and then drops the torque's normal
// part, so a spin about the normal weakens the rolling torque. A sphere rolling on a plane
// decelerates at a = 5/7 mu_r g (to within delta/r, the tangential lever being r - delta/2).
//
// EPSD2 (elastic-plastic spring, no damper; Iwashita and Oda): an incremental torque spring
//   M -= k_r w_t dt,   k_r = kt R*^2   (kt = 8 G* sqrt(R* delta), the Mindlin stiffness),
// w_t = w - (w.n) n (at a wall LIGGGHTS scales w by (r - delta/2)/(r - delta) first:
// ContactInput::rollingSpinScale); the stored torque is not projected onto the tangent plane.
// It is capped at |M| <= mu_r R* |Fn| (Fn = Hertz + damping, as the friction limit): at the cap
// the spring is cut back to the cap and kept there, so the contact then rolls against a constant
// torque of that size, like CDT.
// LIGGGHTS' older `epsd` (k_r = 2.25 kn mu_r^2 R*^2 with a viscous damper) is not offered.
// Coarse graining: mu_r is dimensionless and carries over unchanged.
// Both are written without jumps so that contacts can share a vector loop.
#include <cmath>

#include "libdem/contact/ContactVector.h"

namespace powdertwin::dem {

inline CVec3 rollingTorqueCDT(CVec3 w, CVec3 n, double rollingFriction, double arm, double elasticNormalForce) {
  const double w2 = squaredNorm(w);
  // Below a spin of 1e-9 rad/s the direction is numerical noise; no torque avoids chatter at rest.
  const bool spinning = w2 >= 1e-18;
  const double k = spinning ? -rollingFriction * arm * elasticNormalForce / std::sqrt(spinning ? w2 : 1.0) : 0.0;
  return k * (w - dot(w, n) * n);
}

// Returns the new spring torque, which is also the torque on i.
inline CVec3 rollingTorqueEPSD2(CVec3 spring, CVec3 n, CVec3 w, double dt, double tangentialStiffness,
                                double rollingFriction, double effRadius, double normalForceAbs) {
  const double kr = tangentialStiffness * effRadius * effRadius;
  const CVec3 wt = w - dot(w, n) * n;
  const CVec3 m = spring - (kr * dt) * wt;
  const double cap = rollingFriction * effRadius * normalForceAbs;
  const double m2 = squaredNorm(m);
  const bool capped = m2 > cap * cap;
  return (capped ? cap / std::sqrt(capped ? m2 : 1.0) : 1.0) * m;
}

}  // namespace powdertwin::dem
