// SPDX-License-Identifier: Apache-2.0
#pragma once
// Hertz-Mindlin normal force with restitution damping, as LIGGGHTS 3.8 'model hertz':
//   s = sqrt(R* delta), kn = 4/3 Y* s, Sn = 2 Y* s,
//   gamma_n = 2 sqrt(5/6) |beta| sqrt(Sn m*)          (paper eqs. 4, 5, 8, 10)
//   Fn = kn delta - gamma_n v_n   (v_n < 0 while approaching; positive Fn pushes apart)
// and the Mindlin tangential stiffness and damping of the same contact:
//   kt = 8 G* s (the paper's eq. 6 prints "8G* + s": a typo), St = 8 G* s,
//   gamma_t = 2 sqrt(5/6) |beta| sqrt(St m*)           (eqs. 7, 9)
// For a wall R* = r and m* = m of the particle.
// Coarse graining: E, nu, rho and e are used as given (no scaling, as LIGGGHTS 3.8); the law is
// then self-similar in size: forces scale with f^2 at equal strain, the contact time with f, the
// restitution not at all.
#include <cmath>

#include "libdem/core/Material.h"

namespace powdertwin::dem {

struct HertzContact {
  double normalForce;      // elastic + damping, along n (can be slightly negative at release)
  double normalStiffness;  // kn
  double tangentialStiffness;  // kt
  double tangentialDamping;    // gamma_t
};

template <class Pair = PairCoefficients>
inline HertzContact hertzMindlin(const Pair& c, double overlap, double effRadius, double effMass,
                                 double normalVelocity) {
  const double s = std::sqrt(effRadius * overlap);
  const double kn = (4.0 / 3.0) * c.effectiveYoung * s;
  const double gammaN = c.dampingFactor * std::sqrt(2.0 * c.effectiveYoung * s * effMass);
  const double kt = 8.0 * c.effectiveShear * s;
  const double gammaT = gammaN * c.tangentialDampingRatio;  // = dampingFactor sqrt(St m*)
  return {kn * overlap - gammaN * normalVelocity, kn, kt, gammaT};
}

}  // namespace powdertwin::dem
