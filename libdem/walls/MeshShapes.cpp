// SPDX-License-Identifier: Apache-2.0
#include "libdem/walls/MeshShapes.h"

#include <cmath>
#include <numbers>

namespace powdertwin::dem {

void addQuad(TriangleMesh& m, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  m.triangles.push_back({a, b, c});
  m.triangles.push_back({a, c, d});
}

void addBox(TriangleMesh& m, const Vec3& lo, const Vec3& hi) {
  const auto p = [&](int x, int y, int z) {
    return Vec3(x ? hi.x() : lo.x(), y ? hi.y() : lo.y(), z ? hi.z() : lo.z());
  };
  addQuad(m, p(0, 0, 0), p(0, 1, 0), p(1, 1, 0), p(1, 0, 0));  // bottom, -z
  addQuad(m, p(0, 0, 1), p(1, 0, 1), p(1, 1, 1), p(0, 1, 1));  // top, +z
  addQuad(m, p(0, 0, 0), p(1, 0, 0), p(1, 0, 1), p(0, 0, 1));  // -y
  addQuad(m, p(0, 1, 0), p(0, 1, 1), p(1, 1, 1), p(1, 1, 0));  // +y
  addQuad(m, p(0, 0, 0), p(0, 0, 1), p(0, 1, 1), p(0, 1, 0));  // -x
  addQuad(m, p(1, 0, 0), p(1, 1, 0), p(1, 1, 1), p(1, 0, 1));  // +x
}

void addRadialBar(TriangleMesh& m, double angle, double rIn, double rOut, double w, double z0, double z1) {
  TriangleMesh bar;
  addBox(bar, Vec3(rIn, -0.5 * w, z0), Vec3(rOut, 0.5 * w, z1));
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(angle, Vec3::UnitZ()).toRotationMatrix();
  for (const Triangle& t : bar.triangles) m.triangles.push_back({rot * t.a, rot * t.b, rot * t.c});
}

namespace {
Vec3 onCircle(double r, int k, int segments, double z) {
  const double t = 2.0 * std::numbers::pi * k / segments;
  return Vec3(r * std::cos(t), r * std::sin(t), z);
}
}  // namespace

void addAnnulus(TriangleMesh& m, double rIn, double rOut, double z, int segments, bool up) {
  for (int k = 0; k < segments; ++k) {
    const Vec3 a = onCircle(rIn, k, segments, z), b = onCircle(rOut, k, segments, z);
    const Vec3 c = onCircle(rOut, k + 1, segments, z), d = onCircle(rIn, k + 1, segments, z);
    if (up) addQuad(m, a, b, c, d);
    else addQuad(m, a, d, c, b);
  }
}

void addTube(TriangleMesh& m, double r, double z0, double z1, int segments, bool inward) {
  for (int k = 0; k < segments; ++k) {
    const Vec3 a = onCircle(r, k, segments, z0), b = onCircle(r, k + 1, segments, z0);
    const Vec3 c = onCircle(r, k + 1, segments, z1), d = onCircle(r, k, segments, z1);
    if (inward) addQuad(m, a, d, c, b);
    else addQuad(m, a, b, c, d);
  }
}

}  // namespace powdertwin::dem
