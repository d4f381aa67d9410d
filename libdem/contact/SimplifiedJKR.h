// SPDX-License-Identifier: Apache-2.0
#pragma once
// Simplified JKR cohesion (LIGGGHTS 'cohesion sjkr'): an attractive normal force F = k A
// (paper eq. 15), k the cohesion energy density [J/m^3], A the area of the overlap circle.
// Particle pair at centre distance d (eq. 16, written with the sign that makes A > 0):
//   A = -pi/4 (d - Ri - Rj)(d + Ri - Rj)(d - Ri + Rj)(d + Ri + Rj) / d^2
// Particle at distance d from a wall: A = pi (r^2 - d^2).
// Coarse graining by f: k is used as given (LIGGGHTS 3.8 does not scale it, and the paper took
// its table values directly). A grows with f^2 but the weight with f^3, so the cohesion-to-weight
// ratio of a coarse-grained particle is 1/f of the real one's at the same k.
// Cohesion enters neither the normal damping nor the friction limit (LIGGGHTS' default).
#include <numbers>

namespace powdertwin::dem {

inline double pairContactArea(double d, double ri, double rj) {
  return -std::numbers::pi / 4.0 * (d - ri - rj) * (d + ri - rj) * (d - ri + rj) * (d + ri + rj) / (d * d);
}

inline double wallContactArea(double r, double d) { return std::numbers::pi * (r * r - d * d); }

inline double cohesionForce(double cohesionEnergyDensity, double area) {
  return cohesionEnergyDensity * area;
}

}  // namespace powdertwin::dem
