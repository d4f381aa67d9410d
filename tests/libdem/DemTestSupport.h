#pragma once
// Small builders shared by the DEM tests: one material, one pair property set.
#include "libdem/sim/Simulation.h"

namespace powdertwin::dem::testing {

struct OneMaterial {
  MaterialTable table;
  int id = 0;
};

inline OneMaterial oneMaterial(const PairProperties& p, double young = 5e6, double nu = 0.3, double rho = 4700.0) {
  OneMaterial m;
  m.id = m.table.add({"particle", young, nu, rho});
  m.table.setPair(m.id, m.id, p);
  return m;
}

inline PairProperties props(double e, double muS, double muD = -1.0) {
  PairProperties p;
  p.restitution = e;
  p.staticFriction = muS;
  p.dynamicFriction = muD < 0.0 ? muS : muD;
  return p;
}

inline SimulationSettings quiet(double dt = 1e-6) {
  SimulationSettings s;
  s.gravity = Vec3::Zero();
  s.timeStep = dt;
  return s;
}

inline Wall floorWall(int material, double z = 0.0) {
  Wall w;
  w.name = "floor";
  w.geometry = PlaneWall{Vec3(0, 0, z), Vec3::UnitZ()};
  w.material = material;
  return w;
}

}  // namespace powdertwin::dem::testing
