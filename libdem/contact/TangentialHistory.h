// SPDX-License-Identifier: Apache-2.0
#pragma once
// Tangential force: incremental spring with history and a Coulomb cap with separate static
// and dynamic friction coefficients.
//   xi += v_t dt, then xi is projected onto the current tangent plane (no rescaling);
//   Fs = -kt xi.
//   Sticking contact: if |Fs| <= mu_s |Fn| then Ft = Fs - gamma_t v_t; otherwise it starts
//   to slide. Sliding contact: the spring is cut back to |Fs| = mu_d |Fn| and Ft = Fs (no
//   damping while sliding); it sticks again as soon as |Fs| <= mu_d |Fn|.
// With mu_s = mu_d this is exactly LIGGGHTS 3.8 'tangential history' (cap on the spring force,
// damping dropped while sliding, |Fn| = |Hertz + damping|, cohesion not in the limit).
// Written without jumps (both outcomes computed, one selected) so that contacts can share a
// vector loop.
#include <cmath>
#include <cstdint>

#include "libdem/contact/ContactVector.h"

namespace powdertwin::dem {

// Bits of the per-contact state byte.
inline constexpr std::uint8_t kContactActive = 1;   // history holds a live contact
inline constexpr std::uint8_t kContactSliding = 2;  // the contact slides (dynamic friction)

struct TangentialResult {
  CVec3 force;
  CVec3 spring;  // the spring to keep for the next step
  bool sliding;
};

inline TangentialResult tangentialForce(CVec3 spring, bool wasSliding, CVec3 n, CVec3 vt, double dt, double kt,
                                        double gammaT, double normalForceAbs, double staticFriction,
                                        double dynamicFriction) {
  CVec3 xi = spring + dt * vt;
  xi = xi - dot(xi, n) * n;
  CVec3 fs = -kt * xi;
  const double f2 = squaredNorm(fs);
  const double limit = (wasSliding ? dynamicFriction : staticFriction) * normalForceAbs;
  const bool slide = f2 > limit * limit;
  // The root of 1 when sticking keeps the unused side finite.
  const double scale = slide ? dynamicFriction * normalForceAbs / std::sqrt(slide ? f2 : 1.0) : 1.0;
  fs = scale * fs;
  return {select(slide, fs, fs - gammaT * vt), select(slide, (-1.0 / kt) * fs, xi), slide};
}

}  // namespace powdertwin::dem
