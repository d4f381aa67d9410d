// SPDX-License-Identifier: Apache-2.0
#pragma once
// Walls: analytic planes and cylinders, and triangle meshes. Each wall has its own material,
// a motion (translation velocity, angular velocity about an axis through an origin) and an
// optional force controller, and reports the force and torque the particles exert on it.
//
// Motion. The contact's wall velocity is always v + omega x (c - origin) at the contact point c.
//  - A mesh moves its geometry: it translates with v and turns with omega about the axis
//    through origin (origin travels with v), as a rigid body (TriangleMesh::pose). A barred
//    trough therefore carries its bars round.
//  - A plane or a cylinder translates with v; it may only rotate about its own symmetry axis
//    (a plane about its normal, a cylinder about its axis), where the rotation moves the surface
//    but not the geometry. Any other rotation is refused when the wall is added or its motion set.
//
// Force control (a lid held at a target normal load; planes and meshes): the wall moves along
// its control axis a (a plane's normal; for a mesh the unit `axis`, pointing from the wall into
// the bed) at v = clamp(gain (F_target - F) / F_target, -1, 1) maxSpeed a, F = -F_wall . a the
// particles' push against it in the last step. The wall advances into the bed while the bed
// pushes less than the target and retreats when it pushes more; gain sets how fast it reacts
// (1 = full speed at 100 % error). The controller sets only the velocity: a force-controlled
// mesh may also turn (motion.angularVelocity), or be held (zero angular velocity, as a shear
// cell lid on its tie rods), and the torque the bed exerts on it about origin is in WallLoad.
#include <string>
#include <variant>
#include <vector>

#include "libdem/core/Vec3.h"
#include "libdem/walls/TriangleMesh.h"

namespace powdertwin::dem {

struct PlaneWall {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // unit, pointing to the side where the particles are
};

struct CylinderWall {
  Vec3 axisPoint = Vec3::Zero();
  Vec3 axis = Vec3::UnitY();  // unit
  double radius = 0.027;
  bool inside = true;         // particles inside the cylinder (drum) or outside (a core)
  double axialMin = -1e300;   // extent along the axis measured from axisPoint
  double axialMax = 1e300;
};

using WallGeometry = std::variant<PlaneWall, CylinderWall, TriangleMesh>;

struct WallMotion {
  Vec3 velocity = Vec3::Zero();
  Vec3 angularVelocity = Vec3::Zero();
  Vec3 origin = Vec3::Zero();  // a point on the rotation axis; torques are reported about it
};

struct ForceControl {
  bool enabled = false;
  double targetForce = 0.0;  // N, along the control axis, pushing the wall away from the bed
  double maxSpeed = 0.01;    // m/s
  double gain = 1.0;
  // Unit direction the wall advances in, from the wall into the bed. Required for a mesh; for a
  // plane zero (= its normal) or its normal.
  Vec3 axis = Vec3::Zero();
};

struct Wall {
  std::string name;
  WallGeometry geometry;
  int material = 0;
  WallMotion motion;
  ForceControl control;
};

struct WallLoad {
  Vec3 force = Vec3::Zero();   // exerted by the particles on the wall
  Vec3 torque = Vec3::Zero();  // about motion.origin
};

// The walls of an annular trough (ring shear cell bottom): an inner cylinder (particles
// outside), an outer cylinder (particles inside) and a bottom plane, all coaxial.
std::vector<Wall> annularTrough(const Vec3& base, const Vec3& axis, double innerRadius,
                                double outerRadius, double height, int material);

// Throws ParameterError when the wall is malformed, its rotation is not supported (a plane or
// cylinder turning about anything but its symmetry axis) or its force control is not (a
// cylinder, a mesh without an axis, a plane with an axis off its normal).
void validate(const Wall& wall);

// The direction a force-controlled wall moves in (unit; validate() first).
Vec3 controlAxis(const Wall& wall);

// Where a sphere at x reaches a wall: hit when its centre is closer than reach to the wall
// (reach = r for a contact; r + skin for "may touch before the next list build"). normal points
// from the wall to the sphere, point is the wall point nearest to x. For a mesh, reach must not
// exceed the reach the mesh was prepared for (prepareMesh), and the answer is the nearest point
// only, on either side of a facet: meshContacts() gives a mesh's contacts.
struct WallHit {
  bool hit = false;
  double distance = 0.0;
  Vec3 normal = Vec3::Zero();
  Vec3 point = Vec3::Zero();
};
WallHit touchWall(const Wall& wall, const Vec3& x, double reach);

}  // namespace powdertwin::dem
