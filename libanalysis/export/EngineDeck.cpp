// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/export/EngineDeck.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <algorithm>

#include "libanalysis/common/Figures.h"
#include "libanalysis/common/InputError.h"

namespace powdertwin::exchange {

const char* engineName(Engine e) { return e == Engine::Liggghts ? "liggghts" : "lammps"; }

Engine parseEngine(const std::string& name) {
  if (name == "liggghts") return Engine::Liggghts;
  if (name == "lammps") return Engine::Lammps;
  throw std::invalid_argument("unknown engine \"" + name + "\" (liggghts or lammps)");
}

ExportedDeck startDeck(Engine engine, const std::filesystem::path& folder, std::string deck, std::string dump) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw InputError(folder.string(), "cannot create the deck's folder: " + ec.message());
  ExportedDeck d;
  d.engine = engine;
  d.folder = folder;
  d.deck = std::move(deck);
  d.dump = std::move(dump);
  return d;
}

void writeDeckFile(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw InputError(file.string(), "cannot write the deck");
}

int sizeClassOf(const params::ParticleParameters& p, double radius) {
  int best = 0;
  double gap = INFINITY;
  for (std::size_t k = 0; k < p.sizes.size(); ++k) {
    const double g = std::abs(p.sizes[k].diameter - 2.0 * radius);
    if (g < gap) gap = g, best = static_cast<int>(k);
  }
  return best;
}

std::string num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void writeParticleData(const std::filesystem::path& file, const dem::Snapshot& s, const params::ParticleParameters& p,
                       const AtomTypes& types, int wallTypes, const dem::Vec3& lo, const dem::Vec3& hi,
                       const std::vector<WallSphere>& walls) {
  std::ofstream out(file);
  if (!out) throw InputError(file.string(), "cannot write the particle data file");
  out << "PowderTwin particles: id type diameter density x y z\n\n"
      << s.position.size() + walls.size() << " atoms\n"
      << types.total(wallTypes) << " atom types\n\n"
      << num(lo.x()) << " " << num(hi.x()) << " xlo xhi\n"
      << num(lo.y()) << " " << num(hi.y()) << " ylo yhi\n"
      << num(lo.z()) << " " << num(hi.z()) << " zlo zhi\n\nAtoms\n\n";
  for (std::size_t i = 0; i < s.position.size(); ++i) {
    const dem::Vec3& x = s.position[i];
    out << i + 1 << " " << sizeClassOf(p, s.radius[i]) + 1 << " " << num(2.0 * s.radius[i]) << " " << num(p.density) << " "
        << num(x.x()) << " " << num(x.y()) << " " << num(x.z()) << "\n";
  }
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const WallSphere& w = walls[k];
    out << s.position.size() + k + 1 << " " << w.type << " " << num(2.0 * w.radius) << " " << num(w.density) << " "
        << num(w.x.x()) << " " << num(w.x.y()) << " " << num(w.x.z()) << "\n";
  }
  out << "\nVelocities\n\n";
  for (std::size_t i = 0; i < s.position.size(); ++i) {
    const dem::Vec3& v = s.velocity[i];
    const dem::Vec3& w = s.angularVelocity[i];
    out << i + 1 << " " << num(v.x()) << " " << num(v.y()) << " " << num(v.z()) << " " << num(w.x()) << " " << num(w.y())
        << " " << num(w.z()) << "\n";
  }
  for (std::size_t k = 0; k < walls.size(); ++k) out << s.position.size() + k + 1 << " 0 0 0 0 0 0\n";
  if (!out) throw InputError(file.string(), "writing the particle data file failed (disk full?)");
}

namespace {
double tsujiAlpha(double e) {
  const double c[] = {1.2728, -4.2783, 11.087, -22.348, 27.467, -18.022, 4.8218};
  double a = 0.0, p = 1.0;
  for (double k : c) a += k * p, p *= e;
  return a;
}
}  // namespace

double tsujiRestitution(double e) {
  if (!(e > 0.0 && e < 1.0)) throw std::invalid_argument("restitution must lie in (0, 1) for the Tsuji mapping");
  const double l = std::log(e);
  const double beta = -l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
  const double target = 2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(2.0 / (4.0 / 3.0));
  // alpha(e') falls monotonically from 1.27 at 0 to 0 at 1.
  double a = 1e-6, b = 1.0 - 1e-9;
  for (int i = 0; i < 100; ++i) {
    const double m = 0.5 * (a + b);
    (tsujiAlpha(m) > target ? a : b) = m;
  }
  return 0.5 * (a + b);
}

double representativeTangentialStiffness(const params::ParticleParameters& p, double load) {
  const double d = std::cbrt(6.0 / std::numbers::pi * params::meanParticleVolume(p));
  const double nu = p.poissonRatio, E = p.youngsModulus;
  const double Estar = E / (2.0 * (1.0 - nu * nu));
  const double Gstar = E / (4.0 * (1.0 + nu) * (2.0 - nu));
  const double Rstar = d / 4.0;
  // F = 4/3 E* sqrt(R*) delta^1.5
  const double delta = std::pow(load / (4.0 / 3.0 * Estar * std::sqrt(Rstar)), 2.0 / 3.0);
  return 8.0 * Gstar * std::sqrt(Rstar * delta);
}

void addCaveat(std::vector<std::string>& caveats, const std::string& c) {
  for (const std::string& have : caveats)
    if (have == c) return;
  caveats.push_back(c);
}

namespace {
const char* rollingName(dem::RollingModel m) { return m == dem::RollingModel::CDT ? "cdt" : "epsd2"; }

void frictionCaveat(const dem::PairProperties& pair, const std::string& who, std::vector<std::string>& caveats) {
  if (pair.staticFriction != pair.dynamicFriction)
    addCaveat(caveats, who + ": one friction coefficient, the dynamic " + formatFigure(pair.dynamicFriction) +
                           " (the twin sticks up to mu_s " + formatFigure(pair.staticFriction) + ")");
}
}  // namespace

LiggghtsContact liggghtsContact(const params::ParticleParameters& p, int types, const PairOf& pairOf,
                                std::vector<std::string>& caveats) {
  LiggghtsContact c;
  bool rolling = false, cohesion = false;
  dem::RollingModel model = dem::RollingModel::EPSD2;
  bool modelSet = false;
  for (int i = 1; i <= types; ++i)
    for (int j = i; j <= types; ++j) {
      const dem::PairProperties& q = pairOf(i, j);
      if (i == 1 || j == 1) frictionCaveat(q, "friction", caveats);
      cohesion |= q.cohesionEnergyDensity > 0.0;
      if (q.rollingFriction > 0.0) {
        rolling = true;
        if (!modelSet) {
          model = q.rolling, modelSet = true;
        } else if (q.rolling != model) {
          addCaveat(caveats, std::string("one rolling model for every pair (") + rollingName(model) + "); the twin's " +
                                 rollingName(q.rolling) + " on some pairs");
        }
      }
    }
  const auto matrix = [&](const char* name, auto value) {
    std::string line = std::string("fix m_") + name + " all property/global " + name + " peratomtypepair " +
                       std::to_string(types);
    for (int i = 1; i <= types; ++i)
      for (int j = 1; j <= types; ++j) line += " " + num(value(pairOf(std::min(i, j), std::max(i, j))));
    return line + "\n";
  };
  std::string& s = c.properties;
  s += "fix m_youngsModulus all property/global youngsModulus peratomtype";
  for (int i = 0; i < types; ++i) s += " " + num(p.youngsModulus);
  s += "\nfix m_poissonsRatio all property/global poissonsRatio peratomtype";
  for (int i = 0; i < types; ++i) s += " " + num(p.poissonRatio);
  s += "\n";
  s += matrix("coefficientRestitution", [](const dem::PairProperties& q) { return q.restitution; });
  s += matrix("coefficientFriction", [](const dem::PairProperties& q) { return q.dynamicFriction; });
  if (rolling) s += matrix("coefficientRollingFriction", [](const dem::PairProperties& q) { return q.rollingFriction; });
  if (cohesion) s += matrix("cohesionEnergyDensity", [](const dem::PairProperties& q) { return q.cohesionEnergyDensity; });
  c.model = "model hertz tangential history";
  if (cohesion) c.model += " cohesion sjkr";
  if (rolling) c.model += std::string(" rolling_friction ") + rollingName(model);
  return c;
}

std::string lammpsContact(const params::ParticleParameters& p, const dem::PairProperties& q, const std::string& who,
                          std::vector<std::string>& caveats) {
  const double nu = p.poissonRatio;
  std::string s = "hertz/material " + num(p.youngsModulus) + " " + num(tsujiRestitution(q.restitution)) + " " + num(nu) +
                  " damping tsuji tangential mindlin NULL " + num(std::sqrt(2.0 * (1.0 - nu) / (2.0 - nu))) + " " +
                  num(q.dynamicFriction);
  frictionCaveat(q, who, caveats);
  if (q.rollingFriction > 0.0) {
    // A spring on the rolling displacement (torque k R*^2 per radian, as epsd2's kt R*^2) limited
    // at mu_r R* Fn: LAMMPS' spring is constant, so it takes kt of a contact under ten weights.
    const double d = std::cbrt(6.0 / std::numbers::pi * params::meanParticleVolume(p));
    const double weight = p.density * std::numbers::pi / 6.0 * d * d * d * 9.81;
    const double k = representativeTangentialStiffness(p, 10.0 * weight);
    s += " rolling sds " + num(k) + " 0 " + num(q.rollingFriction);
    addCaveat(caveats, "rolling resistance: LAMMPS' rolling spring (sds) with a constant stiffness " + formatFigure(k) +
                           " N/m (the tangential stiffness of a contact under ten particle weights) where the twin's " +
                           rollingName(q.rolling) + " follows each contact");
  }
  if (q.cohesionEnergyDensity > 0.0)
    addCaveat(caveats, who + ": no simplified-JKR cohesion in LAMMPS' pair granular (" + formatFigure(q.cohesionEnergyDensity) +
                           " J/m^3 in the twin); the deck runs without it");
  return s;
}

std::string deckHeader(const std::string& title, const ExportedDeck& d, const std::vector<std::string>& usage) {
  std::string h = "# " + title + "\n# Written by PowderTwin (powdertwin export " + engineName(d.engine) +
                  "); runs from inside this folder:\n";
  for (const std::string& u : usage) h += "#   " + u + "\n";
  h += "# " + std::to_string(d.particles) + " particles, time step " + num(d.timeStep) + " s, " + std::to_string(d.steps) +
       " steps.\n";
  if (d.caveats.empty()) {
    h += "# Nothing of the parameter set is left out: this deck is the twin's scene.\n";
  } else {
    h += "# What this engine does not reproduce of the twin:\n";
    for (const std::string& c : d.caveats) h += "#  - " + c + "\n";
  }
  return h + "\n";
}

}  // namespace powdertwin::exchange
