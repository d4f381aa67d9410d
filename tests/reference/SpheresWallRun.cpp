// SPDX-License-Identifier: Apache-2.0
#include "tests/reference/SpheresWallRun.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "libdem/sim/Simulation.h"

namespace powdertwin::reference {
namespace fs = std::filesystem;

namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

const char* rollingName(dem::RollingModel m) {
  switch (m) {
    case dem::RollingModel::CDT: return "cdt";
    case dem::RollingModel::EPSD2: return "epsd2";
    case dem::RollingModel::None: break;
  }
  return "off";
}

}  // namespace

std::vector<DumpFrame> runInLiggghts(const SpheresWallCase& c) {
  const fs::path folder = fs::path(POWDERTWIN_BINARY_DIR) / "reference" / ("spheres-wall-" + c.name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  writeSphereData(folder / "atoms.data", c.spheres, 2, 0.05);
  if (c.mesh) dem::writeStl(folder / "wall.stl", c.wallMesh);
  runLiggghts(folder, fs::path(POWDERTWIN_SOURCE_DIR) / "tests/reference/liggghts/spheres_wall.in",
              {{"mesh", c.mesh ? "1" : "0"},
               {"zwall", number(c.zwall)},
               {"period", number(c.period)},
               {"young", number(c.young)},
               {"poisson", number(c.poisson)},
               {"restitution", number(c.restitution)},
               {"friction", number(c.friction)},
               {"rollfric", number(c.rollingFriction)},
               {"cohesion", number(c.cohesion)},
               {"rolling", rollingName(c.rolling)},
               {"coh", c.cohesion > 0.0 ? "sjkr" : "off"},
               {"g", number(std::fabs(c.gravity))},
               {"gsign", c.gravity < 0.0 ? "-1" : "1"},
               {"dt", number(c.timeStep)},
               {"steps", std::to_string(c.steps)},
               {"every", std::to_string(c.every)}});
  return readDump(folder / "dump.traj");
}

std::vector<DumpFrame> runInEngine(const SpheresWallCase& c) {
  dem::MaterialTable table;
  const double density = c.spheres.empty() ? 4700.0 : c.spheres.front().density;
  const int grain = table.add({"grain", c.young, c.poisson, density});
  const int wall = table.add({"wall", c.young, c.poisson, density});
  dem::PairProperties p;
  p.restitution = c.restitution;
  p.staticFriction = p.dynamicFriction = c.friction;
  p.rollingFriction = c.rollingFriction;
  p.rolling = c.rolling;
  p.cohesionEnergyDensity = c.cohesion;
  table.setDefaultPair(p);
  dem::SimulationSettings s;
  s.timeStep = c.timeStep;
  s.gravity = dem::Vec3(0, 0, c.gravity);
  s.skin = 0.5e-3;  // as the deck's neighbor distance
  dem::Simulation sim(table, s);
  bool above = true;
  for (const DataSphere& sp : c.spheres) {
    if (sp.density != density) throw std::invalid_argument("spheres of one case share a density");
    sim.addParticle(sp.x, sp.radius, grain, sp.v, sp.w);
    above = above && sp.x.z() > c.zwall;
  }
  dem::Wall w;
  w.name = c.mesh ? "mesh" : "plane";
  w.material = wall;
  if (c.mesh) {
    w.geometry = c.wallMesh;
    if (c.period > 0.0) w.motion.angularVelocity = dem::Vec3(0, 0, 2 * std::numbers::pi / c.period);
  } else {
    // LIGGGHTS' plane pushes to both sides; ours to the side its normal points to.
    w.geometry = dem::PlaneWall{dem::Vec3(0, 0, c.zwall), dem::Vec3(0, 0, above ? 1.0 : -1.0)};
  }
  sim.addWall(w);
  std::vector<DumpFrame> frames;
  sim.prepare();
  for (long done = 0;; done += c.every) {
    const dem::Snapshot snap = sim.snapshot();
    DumpFrame f;
    f.step = done;
    for (std::size_t i = 0; i < snap.position.size(); ++i) {
      DumpAtom a;
      a.id = static_cast<long>(i) + 1;
      a.type = 1;
      a.x = snap.position[i].x(), a.y = snap.position[i].y(), a.z = snap.position[i].z();
      a.vx = snap.velocity[i].x(), a.vy = snap.velocity[i].y(), a.vz = snap.velocity[i].z();
      a.wx = snap.angularVelocity[i].x(), a.wy = snap.angularVelocity[i].y(), a.wz = snap.angularVelocity[i].z();
      a.radius = snap.radius[i];
      f.atoms.push_back(a);
    }
    frames.push_back(std::move(f));
    if (done + c.every > c.steps) break;
    sim.run(c.every);
  }
  return frames;
}

Deviation largestDeviation(const std::vector<DumpFrame>& a, const std::vector<DumpFrame>& b) {
  if (a.size() != b.size()) throw std::runtime_error("the runs recorded different numbers of frames");
  Deviation d;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].atoms.size() != b[k].atoms.size()) throw std::runtime_error("the runs hold different spheres");
    for (std::size_t i = 0; i < a[k].atoms.size(); ++i) {
      const DumpAtom &p = a[k].atoms[i], &q = b[k].atoms[i];
      d.position = std::max(d.position, std::hypot(p.x - q.x, p.y - q.y, p.z - q.z));
      d.velocity = std::max(d.velocity, std::hypot(p.vx - q.vx, p.vy - q.vy, p.vz - q.vz));
      d.spin = std::max(d.spin, std::hypot(p.wx - q.wx, p.wy - q.wy, p.wz - q.wz));
    }
  }
  return d;
}

}  // namespace powdertwin::reference
