// SPDX-License-Identifier: Apache-2.0
#pragma once
// The ring shear cell twin's geometry (a Schulze RST-XS annular cell, docs/shear-twin.md): an
// annular trough that turns about +z (floor z = 0 with radial bars, inner and outer side walls)
// and a lid with bars on its underside that does not turn (its tie rods hold it) and is held at
// the normal load by a servo along -z. Gravity -z. The particles exert on the lid the torque from
// which the shear stress follows, and the normal force.
//
// Walls: the floor is a plane and the side walls are cylinders (exact and cheap; they turn about
// their own axis), the floor bars are a mesh that turns with them, the lid is a mesh (an annulus
// facing down with its bars), so a moving geometry is exactly what moves.
#include <cstdint>
#include <utility>
#include <vector>

#include "libdem/sim/Simulation.h"

namespace powdertwin::dem {

struct ShearCellParameters {
  double innerRadius = 0.016;  // m
  double outerRadius = 0.032;  // m
  double wallHeight = 0.030;   // m, side walls above the floor
  int floorBars = 16;
  int lidBars = 16;
  double barHeight = 0.003;    // m
  double barWidth = 0.002;     // m, tangential
  double lidClearance = 2e-4;  // m, radial gap between the lid and each side wall
  int segments = 96;           // facets of the lid's annulus around the axis
  std::int64_t particles = 4148;  // 12 mm of bed at a packing of 0.6 with 2 mm spheres
  // (diameter m, mass fraction); fractions add up to 1.
  std::vector<std::pair<double, double>> sizeClasses{{0.002, 1.0}};
  double density = 4700.0;        // kg/m^3
  double youngsModulus = 5e6;     // Pa (particles and walls)
  double poissonRatio = 0.3;
  PairProperties particle{0.5, 0.6, 0.6, 0.0, RollingModel::EPSD2, 0.0};
  PairProperties wall{0.5, 0.5, 0.5, 0.0, RollingModel::EPSD2, 0.0};  // trough, bars and lid
  double timeStep = 3e-5;
  bool forceTimeStep = false;
  double skin = 1e-3;
  int threads = 1;
  std::uint64_t seed = 32452843;
  double settleTime = 0.4;        // s, at most, for the fall into the trough
  double settleEnergyPerParticle = 1e-11;  // J; "at rest" below this mean kinetic energy
  double servoSpeed = 0.05;       // m/s, the lid servo's top speed
  double servoGain = 1.0;         // full speed at 100 % load error
};

// Shear area pi (ro^2 - ri^2) (m^2).
double shearCellArea(const ShearCellParameters& p);
// The lever of a uniform shear stress over the annulus: torque = tau * 2 pi (ro^3 - ri^3) / 3.
double shearCellTorqueArm(const ShearCellParameters& p);
// Throws ParameterError naming the first bad parameter.
void validate(const ShearCellParameters& p);

struct ShearCellScene {
  ShearCellParameters params;
  Simulation sim;
  int floor = -1, inner = -1, outer = -1, floorBars = -1, lid = -1;
  double troughSpeed = 0.0;  // rad/s about +z
};

// The trough and the particles on a jittered lattice above its bars; the lid waits above the
// side walls. Then settleShearCell, placeLid.
ShearCellScene buildShearCell(const ShearCellParameters& p);
// Lets the bed fall into the trough and come to rest. Returns the steps run.
std::int64_t settleShearCell(ShearCellScene& scene, const RunControl& control = {});
// Puts the lid just above the bed's top and switches its servo on at normal stress sigma (Pa).
void placeLid(ShearCellScene& scene, double sigma);
// The servo's target: the normal stress (Pa) the lid holds.
void setNormalStress(ShearCellScene& scene, double sigma);
// Turns the trough (floor, bars, side walls) at omega (rad/s about +z; negative reverses).
void setTroughSpeed(ShearCellScene& scene, double omega);

// What the instrument records, from the lid's load in the last step: normal stress (the bed's
// push on the lid over the shear area, Pa), shear stress (the torque about the axis over the
// torque arm, Pa; positive in the trough's forward sense) and the lid's height (m, its underside
// between the bars above the floor).
double lidNormalStress(const ShearCellScene& scene);
double lidShearStress(const ShearCellScene& scene);
double lidHeight(const ShearCellScene& scene);

}  // namespace powdertwin::dem
