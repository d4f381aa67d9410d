// SPDX-License-Identifier: Apache-2.0
#pragma once
// The rotating-drum twin: a horizontal cylinder with two flat end walls, axis along y,
// centre line x = z = 0, from y = 0 to y = L, gravity along -z (the geometry of the lab drum
// and of the reference decks: R = 27 mm, d = 2 mm NMC-622 coarse-grained particles, 50 % fill).
// Seen looking along +y the drum turns clockwise for rpm > 0 (omega about +y).
#include <cstdint>
#include <utility>
#include <vector>

#include "libdem/sim/Settling.h"

namespace powdertwin::dem {

struct DrumParameters {
  double radius = 0.027;            // m, inner radius
  double length = 0.012;            // m, axial length
  double particleDiameter = 0.002;  // m, mean (when sizeClasses is empty)
  double diameterSpread = 0.0;      // relative half-width of a uniform diameter distribution
  // Discrete size distribution: (diameter m, mass fraction); when given it replaces
  // particleDiameter and diameterSpread. Fractions must add up to 1.
  std::vector<std::pair<double, double>> sizeClasses;
  double density = 4700.0;          // kg/m^3
  double youngsModulus = 5e6;       // Pa (particles and walls)
  double poissonRatio = 0.3;
  // Contact properties per pair (the paper's Tables 2 and 3): particle-particle, particle-
  // cylindrical shell, particle-end plates. The plain model: e = 0.5, mu 0.6 / 0.3 / 0.1 with
  // mu_s = mu_d (LIGGGHTS has one coefficient), no rolling resistance, no cohesion.
  PairProperties particle{0.5, 0.6, 0.6, 0.0, RollingModel::EPSD2, 0.0};
  PairProperties cylinder{0.5, 0.3, 0.3, 0.0, RollingModel::EPSD2, 0.0};
  PairProperties endWalls{0.5, 0.1, 0.1, 0.0, RollingModel::EPSD2, 0.0};
  AirDrag drag;                     // acts during rotation and settling
  // Air turning with the drum once it rotates (w_p of eq. 21 relative to omega x r) instead of
  // air at rest in the lab: inside a closed drum much of the air co-rotates.
  bool airTurnsWithDrum = false;
  double fill = 0.5;                // bulk fill fraction of the drum volume
  double packingFraction = 0.60;    // assumed bulk packing for the particle count
  std::int64_t particleCount = 0;   // an exact count instead of the fill's (0: from the fill)
  bool endWallsTurn = true;         // the end walls turn with the cylinder (else they stand still)
  double timeStep = 2e-5;
  bool forceTimeStep = false;
  double skin = 1e-3;
  int threads = 1;
  std::uint64_t seed = 32452843;
  double settleTime = 0.25;         // s, at most; settling stops earlier when the bed is at rest
  double settleEnergyPerParticle = 1e-12;  // J; "at rest" below this mean kinetic energy
};

// N = round(fill pi R^2 L phi / v_mean), v_mean the mean particle volume (pi d^3 / 6 for one
// size); 19,683 for L = 0.12 m, 1,968 for 0.012 m. particleCount when it is given.
std::int64_t drumParticleCount(const DrumParameters& p);
// Checks every parameter; throws ParameterError naming the first bad one.
void validate(const DrumParameters& p);

struct DrumScene {
  DrumParameters params;
  Simulation sim;
  int cylinder = -1;
  int frontWall = -1;  // y = 0
  int backWall = -1;   // y = L
};

// Builds the drum and places the particles (seeded) on a jittered lattice in its lower part,
// at rest. Call settleDrum next.
DrumScene buildDrum(const DrumParameters& p);
// Lets the bed fall and come to rest with the walls still. Returns the steps run; alreadyDone
// as in settleUntilAtRest (a settling continued from a checkpoint).
std::int64_t settleDrum(DrumScene& scene, const RunControl& control = {}, std::int64_t alreadyDone = 0);
// Mean particle volume of the size distribution (m^3).
double drumMeanParticleVolume(const DrumParameters& p);
// Sets the cylinder (and the end walls when they turn with it) turning at rpm about +y and
// starts their contact springs at zero; with airTurnsWithDrum the air turns with them.
void startRotation(DrumScene& scene, double rpm);
// Sets the air turning at rpm about the drum axis (startRotation does it with airTurnsWithDrum;
// a run resumed from a checkpoint calls it again, since the air is not part of the state).
void turnAirWithDrum(DrumScene& scene, double rpm);

}  // namespace powdertwin::dem
