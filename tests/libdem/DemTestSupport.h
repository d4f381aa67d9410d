// SPDX-License-Identifier: Apache-2.0
#pragma once
// Small builders shared by the DEM tests: one material, one pair property set.
#include <random>
#include <string>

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

// perSide^3 particles with random velocities in a closed box of six planes.
inline Simulation boxOfParticles(const PairProperties& p, int perSide, SimulationSettings s, unsigned seed) {
  OneMaterial m = oneMaterial(p);
  Simulation sim(m.table, s);
  const double r = 1e-3, pitch = 2.2e-3, side = perSide * pitch;
  std::mt19937_64 rng(seed);
  const auto u = [&rng] { return 0.6 * (static_cast<double>(rng() >> 11) * 0x1.0p-53) - 0.3; };
  for (int i = 0; i < perSide; ++i)
    for (int j = 0; j < perSide; ++j)
      for (int k = 0; k < perSide; ++k) {
        const Vec3 x((i + 0.5) * pitch, (j + 0.5) * pitch, (k + 0.5) * pitch);
        const Vec3 v(u(), u(), u());
        sim.addParticle(x, r, m.id, v);
      }
  for (int a = 0; a < 3; ++a) {
    Wall lo, hi;
    lo.name = "lo" + std::to_string(a);
    hi.name = "hi" + std::to_string(a);
    lo.geometry = PlaneWall{Vec3::Zero(), Vec3::Unit(a)};
    hi.geometry = PlaneWall{Vec3::Constant(side), -Vec3::Unit(a)};
    sim.addWall(lo);
    sim.addWall(hi);
  }
  return sim;
}

}  // namespace powdertwin::dem::testing
