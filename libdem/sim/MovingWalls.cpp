// SPDX-License-Identifier: Apache-2.0
// Walls and their motion: motion and force control set between runs, a wall shifted at once,
// and every step the controllers' new velocities and the walls' moves (with how far a point of
// each may have travelled since the last list build, which decides the next rebuild).
#include "libdem/sim/Simulation.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include "libdem/core/Errors.h"

namespace powdertwin::dem {

namespace {

// Moves a wall's geometry and its motion origin by d (a mesh keeps its frame and only changes pose).
void shiftGeometry(Wall& w, const Vec3& d) {
  w.motion.origin += d;
  std::visit(
      [&](auto& geo) {
        using G = std::decay_t<decltype(geo)>;
        if constexpr (std::is_same_v<G, PlaneWall>) geo.point += d;
        else if constexpr (std::is_same_v<G, CylinderWall>) geo.axisPoint += d;
        else geo.pose.shift(d);
      },
      w.geometry);
}

}  // namespace

void Simulation::setWallMotion(int index, const WallMotion& motion) {
  Wall& w = walls_.at(static_cast<std::size_t>(index));
  Wall probe = w;
  probe.motion = motion;
  validate(probe);
  w.motion = motion;
  wallSweep_[static_cast<std::size_t>(index)] = -1.0;  // the origin may have moved
}

void Simulation::setWallControl(int index, const ForceControl& control) {
  Wall& w = walls_.at(static_cast<std::size_t>(index));
  Wall probe = w;
  probe.control = control;
  validate(probe);
  w.control = control;
}

void Simulation::shiftWall(int index, const Vec3& d) {
  if (!d.allFinite()) throw ParameterError("shiftWall: the displacement must be finite");
  Wall& w = walls_.at(static_cast<std::size_t>(index));
  shiftGeometry(w, d);
  resetWallHistory(index);
  wallSweep_[static_cast<std::size_t>(index)] = -1.0;
  needRebuild_ = true;
  ready_ = false;  // forces and loads of the new position before the next step
}

void Simulation::resetWallHistory(int index) {
  WallContacts& c = wallContacts_.at(static_cast<std::size_t>(index));
  std::fill(c.tangential.begin(), c.tangential.end(), Vec3::Zero());
  std::fill(c.state.begin(), c.state.end(), 0);
  std::fill(c.rolling.begin(), c.rolling.end(), Vec3::Zero());
}

void Simulation::updateWallControl() {
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    Wall& w = walls_[k];
    if (!w.control.enabled) continue;
    const Vec3 axis = controlAxis(w);
    const double pushed = -loads_[k].force.dot(axis);
    const double err = w.control.gain * (w.control.targetForce - pushed) / w.control.targetForce;
    w.motion.velocity = std::clamp(err, -1.0, 1.0) * w.control.maxSpeed * axis;
  }
}

void Simulation::moveWalls(double& travel) {
  const double dt = settings_.timeStep;
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    Wall& w = walls_[k];
    const Vec3 dx = dt * w.motion.velocity;
    auto* mesh = std::get_if<TriangleMesh>(&w.geometry);
    const double spin = mesh ? w.motion.angularVelocity.norm() : 0.0;
    if (dx.isZero(0.0) && spin == 0.0) continue;
    double moved = dx.norm();
    if (spin > 0.0) {
      // Turn about the axis through origin, then translate with it.
      if (wallSweep_[k] < 0.0) {
        double far = 0.0;
        for (const Triangle& t : mesh->triangles)
          for (const Vec3* p : {&t.a, &t.b, &t.c})
            far = std::max(far, (mesh->pose.toWorld(*p) - w.motion.origin).norm());
        wallSweep_[k] = far;  // unchanged by the motion: the mesh turns about origin and moves with it
      }
      mesh->pose.turn(w.motion.angularVelocity / spin, spin * dt, w.motion.origin);
      moved += spin * dt * wallSweep_[k];
    }
    if (k < wallTravel_.size()) travel = std::max(travel, wallTravel_[k] += moved);
    shiftGeometry(w, dx);
  }
}

}  // namespace powdertwin::dem
