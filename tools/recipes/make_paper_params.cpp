// SPDX-License-Identifier: Apache-2.0
// make_paper_params: writes data/params/, the parameter sets of the paper's Tables 2 and 3 (the
// ring shear simulations of aged and fresh NMC-622, one set per normal stress), in the one
// parameter-set format, under both readings of the tables' two friction columns: as static and
// dynamic sliding friction (NAME.json), and as LIGGGHTS' one sliding and one rolling coefficient
// (sliding = the static column, rolling = the dynamic column; NAME_rolling-epsd2.json and
// NAME_rolling-cdt.json, one per rolling model). See data/params/README.md.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <string>

#include "libanalysis/params/ParameterSetJson.h"

namespace fs = std::filesystem;
using powdertwin::dem::RollingModel;
using powdertwin::params::ParameterSet;

namespace {

struct Row {
  double kPa;
  double muS, muD;          // particle-particle
  double wallMuS, wallMuD;  // particle-wall
  double cohesion;          // particle-particle, J/m^3
};

// Table 2: old (aged) NMC-622; Table 3: new NMC-622. Particle-wall cohesion 30 J/m^3 and
// restitution 0.5 for every pair in both.
constexpr Row kOld[] = {{3, 0.582, 0.566, 0.05, 0.01, 231},  {4, 0.591, 0.577, 0.05, 0.01, 362},
                        {5, 0.642, 0.632, 0.1, 0.05, 482},   {50, 0.625, 0.55, 0.1, 0.05, 1669},
                        {150, 0.589, 0.57, 0.1, 0.05, 5100}};
constexpr Row kNew[] = {{3, 0.591, 0.577, 0.05, 0.025, 244}, {4, 0.642, 0.632, 0.05, 0.025, 335},
                        {5, 0.625, 0.55, 0.05, 0.025, 378},  {6, 0.589, 0.57, 0.05, 0.025, 388},
                        {8, 0.589, 0.57, 0.05, 0.025, 425},  {10, 0.589, 0.57, 0.1, 0.05, 594}};

// How the tables' "static" and "dynamic" friction columns are read.
enum class Reading { SlidingPair, SlidingAndRolling };

ParameterSet fromRow(const Row& r, const char* sample, const char* table, Reading reading = Reading::SlidingPair,
                     RollingModel model = RollingModel::EPSD2) {
  ParameterSet s = powdertwin::params::plainModel();
  char name[128];
  std::snprintf(name, sizeof name, "NMC-622 %s, %g kPa (paper %s)", sample, r.kPa, table);
  s.name = name;
  s.particleParticle.restitution = 0.5;
  s.particleParticle.staticFriction = r.muS;
  s.particleParticle.dynamicFriction = r.muD;
  s.particleParticle.cohesionEnergyDensity = r.cohesion;
  s.wall.restitution = 0.5;
  s.wall.staticFriction = r.wallMuS;
  s.wall.dynamicFriction = r.wallMuD;
  s.wall.cohesionEnergyDensity = 30.0;
  std::string reads = "static and dynamic sliding friction";
  if (reading == Reading::SlidingAndRolling) {
    // LIGGGHTS 3.8 has one sliding coefficient and one rolling coefficient per pair.
    for (auto* c : {&s.particleParticle, &s.wall}) {
      c->rollingFriction = c->dynamicFriction;
      c->dynamicFriction = c->staticFriction;
      c->rolling = model;
    }
    reads = std::string("sliding friction = the static column, ") +
            (model == RollingModel::CDT ? "CDT" : "EPSD2") + " rolling friction = the dynamic column";
    std::snprintf(name, sizeof name, "NMC-622 %s, %g kPa (paper %s, dynamic column as %s rolling friction)", sample,
                  r.kPa, table, model == RollingModel::CDT ? "CDT" : "EPSD2");
    s.name = name;
  }
  s.endWalls = s.wall;
  s.scenes["shear_cell"] = {{"sigma_pre", std::to_string(static_cast<int>(r.kPa * 1000)) + " Pa"}};
  s.provenance.note = std::string("Lischka and Nirschl, NMC-622 DEM calibration, ") + table +
                      " (ring shear simulations; particle and wall values as printed, read as " + reads +
                      "; E, nu, rho, d of the plain model)";
  s.provenance.objective = "ring shear tester, points of incipient flow";
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Write the paper's Table 2 and 3 parameter sets into a folder"};
  std::string out = "data/params";
  app.add_option("--out", out, "folder to write")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  fs::create_directories(out);
  const auto write = [&](const Row& r, const char* sample, const char* file, const char* table) {
    const auto one = [&](const char* suffix, const ParameterSet& set) {
      char name[96];
      std::snprintf(name, sizeof name, "nmc622-%s_%03gkPa%s.json", file, r.kPa, suffix);
      powdertwin::params::writeParameterSet(fs::path(out) / name, set);
      std::printf("%s\n", (fs::path(out) / name).string().c_str());
    };
    one("", fromRow(r, sample, table));
    one("_rolling-epsd2", fromRow(r, sample, table, Reading::SlidingAndRolling, RollingModel::EPSD2));
    one("_rolling-cdt", fromRow(r, sample, table, Reading::SlidingAndRolling, RollingModel::CDT));
  };
  for (const Row& r : kOld) write(r, "old (aged)", "old", "Table 2");
  for (const Row& r : kNew) write(r, "new", "new", "Table 3");
  return 0;
}
