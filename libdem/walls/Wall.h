#pragma once
// Walls: analytic planes and cylinders, and triangle meshes. Each wall has its own material,
// a motion (translation velocity, angular velocity about an axis through an origin) and an
// optional force controller, and reports the force and torque the particles exert on it.
//
// Rotation moves only the surface velocity (v + omega x (c - origin) at the contact point c):
// the geometry must be a surface of revolution about the rotation axis (a coaxial cylinder,
// a plane normal to the axis), which is checked when the wall is added. Translation moves
// the geometry.
//
// Force control (a lid held at a target normal force): the wall moves along its normal
// (planes only) at v = clamp(gain (F_target - F_measured) / F_target, -1, 1) * maxSpeed,
// F_measured the particles' force along the wall normal, averaged over the last step. The
// wall advances into the bed while the bed pushes less than the target and retreats when it
// pushes more; gain sets how fast it reacts (1 = full speed at 100 % error).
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
  double targetForce = 0.0;  // N, along the wall normal, pushing the wall away from the bed
  double maxSpeed = 0.01;    // m/s
  double gain = 1.0;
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

// Throws ParameterError when the wall is malformed or its rotation is not a symmetry.
void validate(const Wall& wall);

// Where a sphere at x reaches a wall: hit when its centre is closer than reach to the wall
// (reach = r for a contact; r + skin for "may touch before the next list build"). normal points
// from the wall to the sphere, point is the wall point nearest to x. For a mesh, reach must not
// exceed the radius the mesh was prepared for (prepareMesh).
struct WallHit {
  bool hit = false;
  double distance = 0.0;
  Vec3 normal = Vec3::Zero();
  Vec3 point = Vec3::Zero();
};
WallHit touchWall(const Wall& wall, const Vec3& x, double reach);

}  // namespace powdertwin::dem
