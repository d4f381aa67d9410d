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
#include <cmath>
#include <cstdint>

#include "libdem/core/Vec3.h"

namespace powdertwin::dem {

// Bits of the per-contact state byte.
inline constexpr std::uint8_t kContactActive = 1;   // history holds a live contact
inline constexpr std::uint8_t kContactSliding = 2;  // the contact slides (dynamic friction)

template <bool UpdateHistory = true>
inline Vec3 tangentialForce(Vec3& spring, std::uint8_t& state, const Vec3& n, const Vec3& vt,
                            double dt, double kt, double gammaT, double normalForceAbs,
                            double staticFriction, double dynamicFriction) {
  Vec3 xi = spring + vt * dt;
  xi -= xi.dot(n) * n;
  Vec3 fs = -kt * xi;
  const double f2 = fs.squaredNorm();
  const bool wasSliding = (state & kContactSliding) != 0;
  const double mu = wasSliding ? dynamicFriction : staticFriction;
  const double limit = mu * normalForceAbs;
  std::uint8_t newState = kContactActive;
  if (f2 > limit * limit) {
    const double cap = dynamicFriction * normalForceAbs;
    fs *= cap / std::sqrt(f2);
    xi = fs * (-1.0 / kt);
    newState |= kContactSliding;
  } else {
    fs -= gammaT * vt;
  }
  if constexpr (UpdateHistory) {
    spring = xi;
    state = newState;
  }
  return fs;
}

}  // namespace powdertwin::dem
