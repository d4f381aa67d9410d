// SPDX-License-Identifier: Apache-2.0
#include "libdem/scenes/ShearCellScene.h"
#include "libdem/sim/Settling.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "libdem/core/Errors.h"
#include "libdem/scenes/SizeClasses.h"
#include "libdem/walls/MeshShapes.h"

namespace powdertwin::dem {

namespace {
constexpr double kPi = std::numbers::pi;

void need(bool ok, const std::string& what) {
  if (!ok) throw ParameterError("shear cell: " + what);
}
bool positive(double v) { return std::isfinite(v) && v > 0.0; }

double largestDiameter(const ShearCellParameters& p) {
  double d = 0.0;
  for (const auto& c : p.sizeClasses) d = std::max(d, c.first);
  return d;
}
}  // namespace

double shearCellArea(const ShearCellParameters& p) {
  return kPi * (p.outerRadius * p.outerRadius - p.innerRadius * p.innerRadius);
}

double shearCellTorqueArm(const ShearCellParameters& p) {
  return 2.0 * kPi * (std::pow(p.outerRadius, 3) - std::pow(p.innerRadius, 3)) / 3.0;
}

void validate(const ShearCellParameters& p) {
  need(positive(p.innerRadius), "inner radius must be a positive length (m)");
  need(positive(p.outerRadius) && p.outerRadius > p.innerRadius, "outer radius must exceed the inner radius (m)");
  need(positive(p.wallHeight), "wall height must be a positive length (m)");
  need(p.floorBars >= 0 && p.floorBars <= 720, "floor bars must number 0..720");
  need(p.lidBars >= 0 && p.lidBars <= 720, "lid bars must number 0..720");
  need(positive(p.barHeight) && p.barHeight < 0.5 * p.wallHeight, "bar height must be positive and below half the wall height (m)");
  need(positive(p.barWidth), "bar width must be a positive length (m)");
  const double gap = p.outerRadius - p.innerRadius;
  need(std::isfinite(p.lidClearance) && p.lidClearance >= 0.0 && p.lidClearance < 0.25 * gap,
       "lid clearance must lie in [0, a quarter of the annulus width) (m)");
  need(p.segments >= 12 && p.segments <= 4096, "segments must lie in 12..4096");
  const double bars = std::max(p.floorBars, p.lidBars);
  need(bars * p.barWidth < 2.0 * kPi * p.innerRadius, "the bars are wider than the inner circumference has room for");
  need(!p.sizeClasses.empty(), "at least one particle size is needed");
  double fractions = 0.0;
  for (const auto& [d, f] : p.sizeClasses) {
    need(positive(d), "every size class needs a positive diameter (m)");
    need(positive(f), "every size class needs a positive mass fraction");
    fractions += f;
  }
  need(std::fabs(fractions - 1.0) <= 1e-6, "the size classes' mass fractions must add up to 1");
  need(largestDiameter(p) < 0.5 * gap, "particles must be smaller than half the annulus width");
  need(p.particles >= 1 && p.particles <= 10'000'000, "particles must number 1..10 million");
  need(positive(p.density), "density must be positive (kg/m^3)");
  need(positive(p.youngsModulus), "Young's modulus must be positive (Pa)");
  need(std::isfinite(p.poissonRatio) && p.poissonRatio > -1.0 && p.poissonRatio < 0.5,
       "Poisson ratio must lie in (-1, 0.5)");
  validate(p.particle, "shear cell: particle-particle ");
  validate(p.wall, "shear cell: particle-wall ");
  need(positive(p.timeStep), "time step must be positive (s)");
  need(positive(p.skin), "skin must be positive (m)");
  need(p.threads >= 1 && p.threads <= 256, "threads must lie in 1..256");
  need(std::isfinite(p.settleTime) && p.settleTime >= 0.0, "settle time must be >= 0 (s)");
  need(positive(p.servoSpeed), "servo speed must be positive (m/s)");
  need(positive(p.servoGain), "servo gain must be positive");
}

ShearCellScene buildShearCell(const ShearCellParameters& p) {
  validate(p);
  MaterialTable table;
  const int grain = table.add({"particle", p.youngsModulus, p.poissonRatio, p.density});
  const int steel = table.add({"cell", p.youngsModulus, p.poissonRatio, p.density});
  table.setPair(grain, grain, p.particle);
  table.setPair(grain, steel, p.wall);
  table.setDefaultPair(PairProperties{});  // wall-wall pairs never meet

  SimulationSettings s;
  s.timeStep = p.timeStep;
  s.forceTimeStep = p.forceTimeStep;
  s.gravity = Vec3(0.0, 0.0, -9.81);
  s.skin = p.skin;
  s.threads = p.threads;
  ShearCellScene scene{p, Simulation(std::move(table), s)};

  Wall floor;
  floor.name = "trough floor";
  floor.geometry = PlaneWall{Vec3::Zero(), Vec3::UnitZ()};
  floor.material = steel;
  scene.floor = scene.sim.addWall(floor);
  Wall inner;
  inner.name = "trough inner wall";
  inner.geometry = CylinderWall{Vec3::Zero(), Vec3::UnitZ(), p.innerRadius, false, 0.0, p.wallHeight};
  inner.material = steel;
  scene.inner = scene.sim.addWall(inner);
  Wall outer;
  outer.name = "trough outer wall";
  outer.geometry = CylinderWall{Vec3::Zero(), Vec3::UnitZ(), p.outerRadius, true, 0.0, p.wallHeight};
  outer.material = steel;
  scene.outer = scene.sim.addWall(outer);
  if (p.floorBars > 0) {
    TriangleMesh bars;
    for (int k = 0; k < p.floorBars; ++k)
      addRadialBar(bars, 2.0 * kPi * k / p.floorBars, p.innerRadius, p.outerRadius, p.barWidth, 0.0, p.barHeight);
    Wall w;
    w.name = "trough bars";
    w.geometry = std::move(bars);
    w.material = steel;
    scene.floorBars = scene.sim.addWall(w);
  }
  // The lid in its own frame: plate at z = 0 facing down, bars below it; it waits above the walls.
  const double lidIn = p.innerRadius + p.lidClearance, lidOut = p.outerRadius - p.lidClearance;
  TriangleMesh lid;
  addAnnulus(lid, lidIn, lidOut, 0.0, p.segments, false);
  for (int k = 0; k < p.lidBars; ++k)
    addRadialBar(lid, 2.0 * kPi * (k + 0.5) / p.lidBars, lidIn, lidOut, p.barWidth, -p.barHeight, 0.0);
  const Vec3 parked(0.0, 0.0, p.wallHeight + 2.0 * p.barHeight);
  lid.pose = MeshPose(MeshRotation::Identity(), parked);
  Wall l;
  l.name = "lid";
  l.geometry = std::move(lid);
  l.material = steel;
  l.motion.origin = parked;
  scene.lid = scene.sim.addWall(l);

  // Body-centred cubic sites in the annulus above the bars, lowest first.
  const double rmax = 0.5 * largestDiameter(p);
  const double spacing = 2.0 * rmax * 1.04;
  const double pitch = spacing * 2.0 / std::sqrt(3.0);
  const double gap = 0.02 * rmax;
  const double rLo = p.innerRadius + rmax + gap, rHi = p.outerRadius - rmax - gap;
  const double zLo = p.barHeight + rmax + gap, zHi = p.wallHeight - rmax - gap;
  struct Site {
    double x, y, z;
  };
  std::vector<Site> sites;
  const int nxy = static_cast<int>(std::floor(2.0 * rHi / pitch)) + 2;
  const double off = -0.5 * (nxy - 1) * pitch;
  for (int sub = 0; sub < 2; ++sub) {
    const double shift = 0.5 * pitch * sub;
    for (double z = zLo + shift; z <= zHi; z += pitch)
      for (int ix = 0; ix < nxy; ++ix)
        for (int iy = 0; iy < nxy; ++iy) {
          const double x = off + ix * pitch + shift, y = off + iy * pitch + shift;
          const double rho = std::hypot(x, y);
          if (rho < rLo || rho > rHi) continue;
          sites.push_back({x, y, z});
        }
  }
  if (static_cast<std::int64_t>(sites.size()) < p.particles)
    throw ParameterError("shear cell: " + std::to_string(p.particles) + " particles do not fit below the wall height (room for " +
                         std::to_string(sites.size()) + "); raise the wall height or lower the count");
  std::stable_sort(sites.begin(), sites.end(), [](const Site& a, const Site& b) { return a.z < b.z; });
  std::mt19937_64 rng(p.seed);
  const auto uniform = [&rng]() { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  const std::vector<double> radius = drawClassRadii(p.particles, p.sizeClasses, uniform);
  const double jitter = 0.25 * (spacing - 2.0 * rmax);
  for (std::int64_t k = 0; k < p.particles; ++k) {
    const Site& st = sites[static_cast<std::size_t>(k)];
    const Vec3 x(st.x + jitter * (2.0 * uniform() - 1.0), st.y + jitter * (2.0 * uniform() - 1.0),
                 st.z + jitter * (2.0 * uniform() - 1.0));
    scene.sim.addParticle(x, radius[static_cast<std::size_t>(k)], grain);
  }
  return scene;
}

std::int64_t settleShearCell(ShearCellScene& scene, const RunControl& control) {
  return settleUntilAtRest(scene.sim, scene.params.settleTime, scene.params.settleEnergyPerParticle, control);
}

void placeLid(ShearCellScene& scene, double sigma) {
  const ParticleSet& ps = scene.sim.particles();
  double top = scene.params.barHeight;
  for (std::size_t i = 0; i < ps.size(); ++i) top = std::max(top, ps.position(i).z() + ps.radius(i));
  // Bars' tips a tenth of a bar height above the highest particle.
  const double plate = top + 1.1 * scene.params.barHeight;
  const Wall& lid = scene.sim.wall(scene.lid);
  const double now = std::get<TriangleMesh>(lid.geometry).pose.translation().z();
  scene.sim.shiftWall(scene.lid, Vec3(0.0, 0.0, plate - now));
  setNormalStress(scene, sigma);
}

void setNormalStress(ShearCellScene& scene, double sigma) {
  if (!std::isfinite(sigma) || sigma <= 0.0) throw ParameterError("shear cell: the normal stress must be positive (Pa)");
  ForceControl c;
  c.enabled = true;
  c.targetForce = sigma * shearCellArea(scene.params);
  c.maxSpeed = scene.params.servoSpeed;
  c.gain = scene.params.servoGain;
  c.axis = -Vec3::UnitZ();
  scene.sim.setWallControl(scene.lid, c);
}

void setTroughSpeed(ShearCellScene& scene, double omega) {
  if (!std::isfinite(omega) || std::fabs(omega) > 100.0)
    throw ParameterError("shear cell: the trough's speed must be a number within +-100 rad/s");
  WallMotion m;
  m.angularVelocity = Vec3(0.0, 0.0, omega);
  for (int w : {scene.floor, scene.inner, scene.outer, scene.floorBars})
    if (w >= 0) scene.sim.setWallMotion(w, m);
  scene.troughSpeed = omega;
}

double lidNormalStress(const ShearCellScene& scene) {
  return scene.sim.wallLoad(scene.lid).force.z() / shearCellArea(scene.params);
}

double lidShearStress(const ShearCellScene& scene) {
  return scene.sim.wallLoad(scene.lid).torque.z() / shearCellTorqueArm(scene.params);
}

double lidHeight(const ShearCellScene& scene) {
  return std::get<TriangleMesh>(scene.sim.wall(scene.lid).geometry).pose.translation().z();
}

}  // namespace powdertwin::dem
