// SPDX-License-Identifier: Apache-2.0
// make_paper_params: writes data/params/, the parameter sets of the paper's Tables 2 and 3 (the
// ring shear simulations of aged and fresh NMC-622, one set per normal stress), in the one
// parameter-set format. See data/params/README.md.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <string>

#include "libanalysis/params/ParameterSetJson.h"

namespace fs = std::filesystem;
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

ParameterSet fromRow(const Row& r, const char* sample, const char* table) {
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
  s.endWalls = s.wall;
  s.scenes["shear_cell"] = {{"sigma_pre", std::to_string(static_cast<int>(r.kPa * 1000)) + " Pa"}};
  s.provenance.note = std::string("Lischka and Nirschl, NMC-622 DEM calibration, ") + table +
                      " (ring shear simulations; particle and wall values as printed, E, nu, rho, d of the plain model)";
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
    char name[64];
    std::snprintf(name, sizeof name, "nmc622-%s_%03gkPa.json", file, r.kPa);
    powdertwin::params::writeParameterSet(fs::path(out) / name, fromRow(r, sample, table));
    std::printf("%s\n", (fs::path(out) / name).string().c_str());
  };
  for (const Row& r : kOld) write(r, "old (aged)", "old", "Table 2");
  for (const Row& r : kNew) write(r, "new", "new", "Table 3");
  return 0;
}
