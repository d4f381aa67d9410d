// SPDX-License-Identifier: Apache-2.0
#pragma once
// Quadratic air drag of the paper, eqs. 21-22:
//   F = alpha_CG zeta rho_f pi/4 d^2 w^2/2, opposing w = v - v_air,
//   zeta = (1/3) (sqrt(72 nu_f / (w d)) + 1)^2, nu_f = mu_f / rho_f (kinematic viscosity).
// zeta w^2 = (1/3)(sqrt(72 nu_f/d) + sqrt(w))^2 w, which is how it is evaluated (finite at w=0).
// alpha_CG corrects for coarse graining (75-100 in the paper); 0 switches the force off.
// The air moves at v_air(x) = airVelocity + airAngularVelocity x (x - airRotationOrigin): at
// rest in the lab by default (what the paper's w_p means), or turning with a drum.
// A constant drag coefficient (zeta fixed, e.g. 0.5 as in a LIGGGHTS fix addforce check) can
// be given instead.
#include "libdem/core/Vec3.h"

namespace powdertwin::dem {

struct AirDrag {
  double alphaCG = 0.0;             // 0 = no drag
  double airDensity = 1.204;        // kg/m^3
  double airViscosity = 1.81e-5;    // dynamic viscosity, Pa s
  Vec3 airVelocity = Vec3::Zero();  // m/s
  Vec3 airAngularVelocity = Vec3::Zero();  // rad/s, air turning as a rigid body
  Vec3 airRotationOrigin = Vec3::Zero();   // a point on the air's rotation axis
  double constantZeta = 0.0;        // > 0: use this zeta instead of eq. 22

  bool enabled() const { return alphaCG > 0.0; }
};

// The air's velocity at x.
Vec3 airVelocityAt(const AirDrag& drag, const Vec3& position);
// Drag force on a sphere of diameter d at x moving at velocity v.
Vec3 airDragForce(const AirDrag& drag, const Vec3& velocity, const Vec3& position, double diameter);
// The magnitude for a relative speed w (for closed-form checks).
double airDragMagnitude(const AirDrag& drag, double speed, double diameter);
// Throws ParameterError naming the bad field.
void validate(const AirDrag& drag);

}  // namespace powdertwin::dem
