// SPDX-License-Identifier: Apache-2.0
#pragma once
// Four doubles on a 32-byte boundary: a particle's 3-vector and one scalar that the same loop
// reads with it (position and radius, velocity and mass, ...). The pair loop loads or stores
// one with a single vector instruction instead of four scalar ones; code that wants a Vec3 sees
// the first three through an Eigen map.
#include <Eigen/Core>

#include "libdem/core/Vec3.h"

namespace powdertwin::dem {

struct alignas(32) Quad {
  double v[4] = {0.0, 0.0, 0.0, 0.0};

  Eigen::Map<Vec3> xyz() { return Eigen::Map<Vec3>(v); }
  Eigen::Map<const Vec3> xyz() const { return Eigen::Map<const Vec3>(v); }
  double& w() { return v[3]; }
  double w() const { return v[3]; }
};

inline Quad makeQuad(const Vec3& a, double w) { return Quad{{a.x(), a.y(), a.z(), w}}; }

}  // namespace powdertwin::dem
