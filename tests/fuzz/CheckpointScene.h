// SPDX-License-Identifier: Apache-2.0
#pragma once
// The scene the checkpoint fuzzer loads its inputs into, shared with the corpus' replay in the
// ordinary build: a barred trough mesh that turns, a plane wall, a cylinder, and six particles
// with rolling springs and cohesion, so that every part of the checkpoint format is in use.
#include "libdem/sim/Simulation.h"
#include "libdem/walls/MeshShapes.h"

namespace powdertwin::dem::fuzzing {

inline Simulation checkpointScene() {
  MaterialTable table;
  const int grain = table.add({"grain", 5e6, 0.3, 4700.0});
  const int steel = table.add({"wall", 5e6, 0.3, 7800.0});
  PairProperties p;
  p.rolling = RollingModel::EPSD2;
  p.rollingFriction = 0.1;
  p.cohesionEnergyDensity = 300.0;
  table.setPair(grain, grain, p);
  table.setPair(grain, steel, p);
  table.setPair(steel, steel, p);
  SimulationSettings s;
  s.timeStep = 2e-5;
  Simulation sim(table, s);
  TriangleMesh trough;
  addAnnulus(trough, 0.004, 0.01, 0.0, 12, true);
  addRadialBar(trough, 0.0, 0.004, 0.01, 0.001, 0.0, 0.001);
  Wall t;
  t.name = "trough";
  t.geometry = trough;
  t.material = steel;
  t.motion.angularVelocity = Vec3(0, 0, 2.0);
  sim.addWall(t);
  Wall floor;
  floor.name = "floor";
  floor.geometry = PlaneWall{Vec3(0, 0, -0.001), Vec3::UnitZ()};
  floor.material = steel;
  sim.addWall(floor);
  Wall tube;
  tube.name = "outer";
  CylinderWall outer;
  outer.axis = Vec3::UnitZ();
  outer.radius = 0.0095;
  tube.geometry = outer;
  tube.material = steel;
  sim.addWall(tube);
  for (int k = 0; k < 6; ++k)
    sim.addParticle(Vec3(0.006 + 0.0005 * k, 0.0021 * (k - 2.5), 0.0011 + 0.0001 * k), 1e-3, grain);
  return sim;
}

}  // namespace powdertwin::dem::fuzzing
