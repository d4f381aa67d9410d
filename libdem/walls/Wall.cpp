// SPDX-License-Identifier: Apache-2.0
#include "libdem/walls/Wall.h"

#include <cmath>

#include "libdem/core/Errors.h"

namespace powdertwin::dem {

std::vector<Wall> annularTrough(const Vec3& base, const Vec3& axis, double innerRadius,
                                double outerRadius, double height, int material) {
  const Vec3 u = axis.normalized();
  std::vector<Wall> walls(3);
  walls[0].name = "trough-inner";
  walls[0].geometry = CylinderWall{base, u, innerRadius, false, 0.0, height};
  walls[1].name = "trough-outer";
  walls[1].geometry = CylinderWall{base, u, outerRadius, true, 0.0, height};
  walls[2].name = "trough-bottom";
  walls[2].geometry = PlaneWall{base, u};
  for (auto& w : walls) {
    w.material = material;
    w.motion.origin = base;
  }
  return walls;
}

namespace {
bool parallel(const Vec3& a, const Vec3& b) { return a.cross(b).norm() <= 1e-9 * a.norm() * b.norm(); }
}  // namespace

void validate(const Wall& w) {
  const std::string who = "wall '" + w.name + "': ";
  if (!w.motion.velocity.allFinite() || !w.motion.angularVelocity.allFinite() || !w.motion.origin.allFinite())
    throw ParameterError(who + "motion is not finite");
  const Vec3& om = w.motion.angularVelocity;
  const bool rotates = om.norm() > 0.0;
  if (const auto* p = std::get_if<PlaneWall>(&w.geometry)) {
    if (!p->point.allFinite() || std::fabs(p->normal.norm() - 1.0) > 1e-9)
      throw ParameterError(who + "plane needs a finite point and a unit normal");
    if (rotates && !parallel(p->normal, om))
      throw ParameterError(who + "a plane may only rotate about its own normal");
  } else if (const auto* c = std::get_if<CylinderWall>(&w.geometry)) {
    if (!c->axisPoint.allFinite() || std::fabs(c->axis.norm() - 1.0) > 1e-9 || !(c->radius > 0.0))
      throw ParameterError(who + "cylinder needs a finite axis point, a unit axis and a radius > 0");
    if (rotates) {
      const Vec3 off = c->axisPoint - w.motion.origin;
      if (!parallel(c->axis, om) || off.cross(c->axis).norm() > 1e-12)
        throw ParameterError(who + "a cylinder may only rotate about its own axis");
    }
  } else if (const auto* m = std::get_if<TriangleMesh>(&w.geometry)) {
    if (m->triangles.empty()) throw ParameterError(who + "mesh has no triangles");
    if (const long f = degenerateFacet(*m); f >= 0)
      throw ParameterError(who + "mesh facet " + std::to_string(f) + " (counted from 0) has no area");
  }
  if (w.control.enabled) {
    const ForceControl& c = w.control;
    if (!(c.targetForce > 0.0) || !(c.maxSpeed > 0.0) || !(c.gain > 0.0))
      throw ParameterError(who + "force control needs target force, max speed and gain > 0");
    if (!c.axis.allFinite()) throw ParameterError(who + "force control axis is not finite");
    const bool unit = std::fabs(c.axis.norm() - 1.0) <= 1e-9;
    if (std::holds_alternative<CylinderWall>(w.geometry)) {
      throw ParameterError(who + "force control works on plane and mesh walls, not on cylinders");
    } else if (const auto* p = std::get_if<PlaneWall>(&w.geometry)) {
      if (!c.axis.isZero(0.0) && (!unit || !parallel(c.axis, p->normal) || c.axis.dot(p->normal) < 0.0))
        throw ParameterError(who + "force control axis of a plane must be zero or its normal");
    } else if (!unit) {
      throw ParameterError(who + "force control of a mesh needs a unit axis (the direction it advances into the bed)");
    }
  }
}

Vec3 controlAxis(const Wall& w) {
  if (const auto* p = std::get_if<PlaneWall>(&w.geometry); p && w.control.axis.isZero(0.0)) return p->normal;
  return w.control.axis;
}

WallHit touchWall(const Wall& wall, const Vec3& x, double reach) {
  WallHit h;
  if (const auto* pl = std::get_if<PlaneWall>(&wall.geometry)) {
    const double dist = (x - pl->point).dot(pl->normal);
    if (dist < reach && dist > -reach) h = {true, dist, pl->normal, x - dist * pl->normal};
  } else if (const auto* cy = std::get_if<CylinderWall>(&wall.geometry)) {
    const Vec3 a = x - cy->axisPoint;
    const double sa = a.dot(cy->axis);
    const Vec3 radial = a - sa * cy->axis;
    const double rho2 = radial.squaredNorm();
    // Cheap reject before the square root: far from the mantle.
    const double lo = cy->inside ? cy->radius - reach : 0.0;
    if ((!cy->inside || lo <= 0.0 || rho2 > lo * lo) && sa >= cy->axialMin && sa <= cy->axialMax && rho2 > 0.0) {
      const double rho = std::sqrt(rho2);
      const double dist = cy->inside ? cy->radius - rho : rho - cy->radius;
      if (dist < reach) {
        const Vec3 n = radial * ((cy->inside ? -1.0 : 1.0) / rho);
        h = {true, dist, n, x - dist * n};
      }
    }
  } else {
    Vec3 q;
    if (nearestMeshPoint(std::get<TriangleMesh>(wall.geometry), x, reach, q)) {
      const Vec3 dv = x - q;
      const double dist = dv.norm();
      if (dist > 0.0) h = {true, dist, dv * (1.0 / dist), q};
    }
  }
  return h;
}

}  // namespace powdertwin::dem
