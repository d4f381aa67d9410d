// SPDX-License-Identifier: Apache-2.0
#pragma once
// The mesh-wall tests' ring shear cell in miniature, from the shapes of libdem/walls/MeshShapes.h.
#include <cmath>
#include <numbers>

#include "libdem/sim/Simulation.h"
#include "libdem/walls/MeshShapes.h"
#include "libdem/walls/TriangleMesh.h"

namespace powdertwin::dem::testing {

using dem::addAnnulus;
using dem::addBox;
using dem::addQuad;
using dem::addRadialBar;
using dem::addTube;

// A ring shear cell in miniature, axis +z: a trough (annular floor between radii rIn and rOut,
// inner and outer walls, `bars` radial bars on the floor) as one mesh, and a lid (an annulus
// facing down with as many bars on its underside) as another, force-controlled downwards and
// held against turning. Particles of radius 1 mm start on a lattice above the trough's bars.
struct MiniShearCell {
  Simulation sim;
  int trough = -1, lid = -1;
  double rIn, rOut;
};

inline MiniShearCell miniShearCell(int layers, double lidForce, int threads = 1, double muWall = 0.5) {
  MaterialTable table;
  const int grain = table.add({"grain", 5e6, 0.3, 4700.0});
  const int steel = table.add({"wall", 5e6, 0.3, 7800.0});
  PairProperties pp;
  pp.restitution = 0.5;
  pp.staticFriction = pp.dynamicFriction = 0.5;
  table.setPair(grain, grain, pp);
  pp.staticFriction = pp.dynamicFriction = muWall;
  table.setPair(grain, steel, pp);
  table.setPair(steel, steel, pp);
  SimulationSettings s;
  s.timeStep = 2e-5;
  s.threads = threads;
  MiniShearCell cell{Simulation(table, s), -1, -1, 0.01, 0.02};
  const double rIn = cell.rIn, rOut = cell.rOut, height = 0.016, lidStart = 0.011, bar = 0.002;
  TriangleMesh trough;
  addAnnulus(trough, rIn, rOut, 0.0, 48, true);
  addTube(trough, rIn, 0.0, height, 48, false);
  addTube(trough, rOut, 0.0, height, 48, true);
  TriangleMesh lid;
  addAnnulus(lid, rIn + 2e-4, rOut - 2e-4, 0.0, 48, false);
  for (int k = 0; k < 8; ++k) {
    addRadialBar(trough, 2 * std::numbers::pi * k / 8, rIn, rOut, 0.001, 0.0, bar);
    addRadialBar(lid, 2 * std::numbers::pi * (k + 0.5) / 8, rIn + 2e-4, rOut - 2e-4, 0.001, -bar, 0.0);
  }
  Wall t;
  t.name = "trough";
  t.geometry = trough;
  t.material = steel;
  cell.trough = cell.sim.addWall(t);
  Wall l;
  l.name = "lid";
  lid.pose = MeshPose(Eigen::Quaterniond::Identity(), Vec3(0, 0, lidStart));
  l.geometry = lid;
  l.material = steel;
  l.motion.origin = Vec3(0, 0, lidStart);
  l.control = ForceControl{true, lidForce, 0.05, 1.0, -Vec3::UnitZ()};
  cell.lid = cell.sim.addWall(l);
  const double r = 1e-3, pitch = 2.2e-3;
  for (int layer = 0; layer < layers; ++layer)
    for (double x = -rOut; x <= rOut; x += pitch)
      for (double y = -rOut; y <= rOut; y += pitch) {
        const double rho = std::hypot(x, y);
        if (rho < rIn + 1.2 * r || rho > rOut - 1.2 * r) continue;
        cell.sim.addParticle(Vec3(x + 0.3 * pitch * (layer % 2), y, bar + 1.2 * r + layer * pitch), r, grain);
      }
  return cell;
}

}  // namespace powdertwin::dem::testing
