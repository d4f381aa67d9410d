// SPDX-License-Identifier: Apache-2.0
#pragma once
// A plain 3-vector of doubles for the contact laws. Each law is written once on this type and
// serves both the wall contacts and the batched pair loop, which evaluates many contacts in
// one vector loop (one contact per SIMD lane). Eigen's own SIMD code for a single 3-vector
// would stand in the way of vectorising across contacts; three doubles in a struct do not.
#include <cmath>

#include "libdem/core/Vec3.h"

namespace powdertwin::dem {

struct CVec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

inline CVec3 operator+(CVec3 a, CVec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline CVec3 operator-(CVec3 a, CVec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline CVec3 operator-(CVec3 a) { return {-a.x, -a.y, -a.z}; }
inline CVec3 operator*(double s, CVec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(CVec3 a, CVec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double squaredNorm(CVec3 a) { return dot(a, a); }
inline CVec3 cross(CVec3 a, CVec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
// Both operands are already computed: a select, not a jump (vector lanes take either side).
inline CVec3 select(bool c, CVec3 a, CVec3 b) { return {c ? a.x : b.x, c ? a.y : b.y, c ? a.z : b.z}; }

inline CVec3 toContact(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
inline Vec3 toVec3(CVec3 v) { return {v.x, v.y, v.z}; }

}  // namespace powdertwin::dem
