// SPDX-License-Identifier: Apache-2.0
#include "libdem/scenes/DrumScene.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "libdem/core/Errors.h"
#include "libdem/scenes/SizeClasses.h"

namespace powdertwin::dem {

double drumMeanParticleVolume(const DrumParameters& p) {
  const double pi = std::numbers::pi;
  if (p.sizeClasses.empty()) {
    const double d = p.particleDiameter;
    return pi / 6.0 * d * d * d;
  }
  return meanClassVolume(p.sizeClasses);
}

std::int64_t drumParticleCount(const DrumParameters& p) {
  if (p.particleCount > 0) return p.particleCount;
  const double pi = std::numbers::pi;
  return std::llround(p.fill * pi * p.radius * p.radius * p.length * p.packingFraction / drumMeanParticleVolume(p));
}

namespace {
void need(bool ok, const std::string& what) {
  if (!ok) throw ParameterError("drum: " + what);
}
bool positive(double v) { return std::isfinite(v) && v > 0.0; }

double largestDiameter(const DrumParameters& p) {
  if (p.sizeClasses.empty()) return p.particleDiameter * (1.0 + p.diameterSpread);
  double d = 0.0;
  for (const auto& c : p.sizeClasses) d = std::max(d, c.first);
  return d;
}
}  // namespace

void validate(const DrumParameters& p) {
  need(positive(p.radius), "radius must be a positive length (m)");
  need(positive(p.length), "length must be a positive length (m)");
  need(positive(p.particleDiameter), "particle diameter must be positive (m)");
  need(std::isfinite(p.diameterSpread) && p.diameterSpread >= 0.0 && p.diameterSpread < 0.5,
       "diameter spread must lie in [0, 0.5)");
  double fractions = 0.0;
  for (const auto& [d, f] : p.sizeClasses) {
    need(positive(d), "every size class needs a positive diameter (m)");
    need(positive(f), "every size class needs a positive mass fraction");
    fractions += f;
  }
  need(p.sizeClasses.empty() || std::fabs(fractions - 1.0) <= 1e-6, "the size classes' mass fractions must add up to 1");
  need(largestDiameter(p) < p.radius && largestDiameter(p) < p.length,
       "particle diameter must be smaller than the drum radius and length");
  need(positive(p.density), "density must be positive (kg/m^3)");
  need(positive(p.youngsModulus), "Young's modulus must be positive (Pa)");
  need(std::isfinite(p.poissonRatio) && p.poissonRatio > -1.0 && p.poissonRatio < 0.5,
       "Poisson ratio must lie in (-1, 0.5)");
  validate(p.particle, "drum: particle-particle ");
  validate(p.cylinder, "drum: particle-cylinder ");
  validate(p.endWalls, "drum: particle-end-wall ");
  need(std::isfinite(p.fill) && p.fill > 0.0 && p.fill <= 0.9, "fill must lie in (0, 0.9]");
  need(std::isfinite(p.packingFraction) && p.packingFraction > 0.0 && p.packingFraction <= 0.74,
       "packing fraction must lie in (0, 0.74]");
  need(p.particleCount >= 0, "the particle count must be >= 0 (0: from the fill)");
  need(positive(p.timeStep), "time step must be positive (s)");
  need(positive(p.skin), "skin must be positive (m)");
  need(p.threads >= 1 && p.threads <= 256, "threads must lie in 1..256");
  need(std::isfinite(p.settleTime) && p.settleTime >= 0.0, "settle time must be >= 0 (s)");
  validate(p.drag);
  const std::int64_t n = drumParticleCount(p);
  need(n >= 1, "the fill gives no particle");
  need(n <= 50'000'000, (p.particleCount > 0 ? "the particle count is " : "the fill gives ") + std::to_string(n) +
                            " particles, more than 50 million");
}

DrumScene buildDrum(const DrumParameters& p) {
  validate(p);
  MaterialTable table;
  const int particle = table.add({"particle", p.youngsModulus, p.poissonRatio, p.density});
  const int cylinderMat = table.add({"cylinder", p.youngsModulus, p.poissonRatio, p.density});
  const int endMat = table.add({"end-walls", p.youngsModulus, p.poissonRatio, p.density});
  table.setPair(particle, particle, p.particle);
  table.setPair(particle, cylinderMat, p.cylinder);
  table.setPair(particle, endMat, p.endWalls);
  table.setDefaultPair(PairProperties{});  // wall-wall pairs never meet

  SimulationSettings s;
  s.timeStep = p.timeStep;
  s.forceTimeStep = p.forceTimeStep;
  s.gravity = Vec3(0.0, 0.0, -9.81);
  s.drag = p.drag;
  s.skin = p.skin;
  s.threads = p.threads;
  DrumScene scene{p, Simulation(std::move(table), s), -1, -1, -1};

  Wall cyl;
  cyl.name = "cylinder";
  cyl.geometry = CylinderWall{Vec3::Zero(), Vec3::UnitY(), p.radius, true, -1e300, 1e300};
  cyl.material = cylinderMat;
  scene.cylinder = scene.sim.addWall(cyl);
  Wall front;
  front.name = "front";
  front.geometry = PlaneWall{Vec3::Zero(), Vec3::UnitY()};
  front.material = endMat;
  scene.frontWall = scene.sim.addWall(front);
  Wall back;
  back.name = "back";
  back.geometry = PlaneWall{Vec3(0.0, p.length, 0.0), -Vec3::UnitY()};
  back.material = endMat;
  scene.backWall = scene.sim.addWall(back);

  // Body-centred cubic lattice sites in the drum, lowest first; the nearest-neighbour distance
  // leaves room for the largest sphere.
  const double rmax = 0.5 * largestDiameter(p);
  const double spacing = 2.0 * rmax * 1.04;         // nearest neighbours on the lattice
  const double pitch = spacing * 2.0 / std::sqrt(3.0);  // cube edge
  const double gap = 0.02 * rmax;
  const double rIn = p.radius - rmax - gap;
  const double yLo = rmax + gap, yHi = p.length - rmax - gap;
  struct Site {
    double x, y, z;
  };
  std::vector<Site> sites;
  const int nxz = static_cast<int>(std::floor(2.0 * rIn / pitch)) + 2;
  const double off = -0.5 * (nxz - 1) * pitch;
  for (int sub = 0; sub < 2; ++sub) {
    const double shift = 0.5 * pitch * sub;
    for (int iz = 0; iz < nxz; ++iz)
      for (int ix = 0; ix < nxz; ++ix) {
        const double x = off + ix * pitch + shift, z = off + iz * pitch + shift;
        if (x * x + z * z > rIn * rIn) continue;
        for (double y = yLo + shift; y <= yHi + 1e-12 * p.length; y += pitch) sites.push_back({x, y, z});
      }
  }
  const std::int64_t n = drumParticleCount(p);
  if (static_cast<std::int64_t>(sites.size()) < n)
    throw ParameterError("drum: " + std::to_string(n) + " particles do not fit in the drum (room for " +
                         std::to_string(sites.size()) + "); lower the " + (p.particleCount > 0 ? "particle count" : "fill"));
  std::stable_sort(sites.begin(), sites.end(), [](const Site& a, const Site& b) { return a.z < b.z; });
  std::mt19937_64 rng(p.seed);
  // Draws from the engine's raw output so the stream is the same on every standard library.
  const auto uniform = [&rng]() { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  const double jitter = 0.25 * (spacing - 2.0 * rmax);
  const std::vector<double> classRadius = drawClassRadii(n, p.sizeClasses, uniform);
  for (std::int64_t k = 0; k < n; ++k) {
    const Site& st = sites[static_cast<std::size_t>(k)];
    const double r = classRadius.empty()
                         ? 0.5 * p.particleDiameter * (1.0 + p.diameterSpread * (2.0 * uniform() - 1.0))
                         : classRadius[static_cast<std::size_t>(k)];
    const Vec3 x(st.x + jitter * (2.0 * uniform() - 1.0), st.y + jitter * (2.0 * uniform() - 1.0),
                 st.z + jitter * (2.0 * uniform() - 1.0));
    scene.sim.addParticle(x, r, particle);
  }
  return scene;
}

std::int64_t settleDrum(DrumScene& scene, const RunControl& control, std::int64_t alreadyDone) {
  return settleUntilAtRest(scene.sim, scene.params.settleTime, scene.params.settleEnergyPerParticle, control,
                           alreadyDone);
}

void startRotation(DrumScene& scene, double rpm) {
  if (!std::isfinite(rpm) || std::fabs(rpm) > 1e4) throw ParameterError("drum: rpm must be a number within +-10000");
  WallMotion m;
  m.angularVelocity = Vec3(0.0, rpm * 2.0 * std::numbers::pi / 60.0, 0.0);
  m.origin = Vec3::Zero();
  for (int w : {scene.cylinder, scene.frontWall, scene.backWall}) {
    if (w != scene.cylinder && !scene.params.endWallsTurn) continue;
    scene.sim.setWallMotion(w, m);
    scene.sim.resetWallHistory(w);
  }
  if (scene.params.airTurnsWithDrum) turnAirWithDrum(scene, rpm);
}

void turnAirWithDrum(DrumScene& scene, double rpm) {
  AirDrag drag = scene.sim.settings().drag;
  drag.airAngularVelocity = Vec3(0.0, rpm * 2.0 * std::numbers::pi / 60.0, 0.0);
  drag.airRotationOrigin = Vec3::Zero();
  scene.sim.setAirDrag(drag);
}

}  // namespace powdertwin::dem
