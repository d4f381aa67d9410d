// SPDX-License-Identifier: Apache-2.0
// The contact law against LIGGGHTS 3.8 itself: an oblique, sliding and spinning collision of
// two spheres (Hertz, tangential history, mu_s = mu_d) run by /usr/bin/liggghts inside the test
// and by the engine; the final velocities and spins must agree.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/libdem/DemTestSupport.h"
#include "tests/support/TestFolder.h"

using namespace powdertwin::dem;
using namespace powdertwin::dem::testing;
namespace fs = std::filesystem;

namespace {

struct Case {
  double mu;
  double vz;  // out-of-plane velocity of sphere 1, makes the contact slide in 3-D
};

// The deck is ours: two spheres of d = 2 mm in a box without gravity.
std::string deck(const Case& c) {
  std::ostringstream d;
  d << "atom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
       "communicate single vel yes\nunits si\n"
       "region box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box\ncreate_box 1 box\n"
       "neighbor 0.001 bin\nneigh_modify delay 0\n"
       "fix m1 all property/global youngsModulus peratomtype 5e6\n"
       "fix m2 all property/global poissonsRatio peratomtype 0.3\n"
       "fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5\n"
       "fix m4 all property/global coefficientFriction peratomtypepair 1 "
    << c.mu
    << "\npair_style gran model hertz tangential history\npair_coeff * *\ntimestep 1e-6\n"
       "create_atoms 1 single -0.00105 0.0 0.0 units box\n"
       "create_atoms 1 single 0.00105 0.0008 0.0 units box\n"
       "set atom 1 diameter 0.002 density 4700\nset atom 2 diameter 0.002 density 4700\n"
       "group a id 1\ngroup b id 2\n"
       "velocity a set 0.5 0.0 "
    << c.vz
    << " units box\nvelocity b set -0.5 0.0 0.0 units box\n"
       "fix integr all nve/sphere\nrun 3000\n";
  const char* names[] = {"vx", "vy", "vz", "omegax", "omegay", "omegaz"};
  for (int p = 1; p <= 2; ++p)
    for (int k = 0; k < 6; ++k) d << "variable r" << p << k << " equal " << names[k] << "[" << p << "]\n";
  d << "print \"RESULT";
  for (int p = 1; p <= 2; ++p)
    for (int k = 0; k < 6; ++k) d << " ${r" << p << k << "}";
  d << "\"\n";
  return d.str();
}

bool runLiggghts(const Case& c, std::array<double, 12>& out) {
  const fs::path dir = powdertwin::testing::testFolder() / "liggghts";
  fs::create_directories(dir);
  std::ofstream(dir / "in.pair") << deck(c);
  const std::string cmd = "cd '" + dir.string() + "' && /usr/bin/liggghts -in in.pair -log none 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return false;
  std::string text;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), p)) text += buf.data();
  pclose(p);
  const auto at = text.find("RESULT ");
  if (at == std::string::npos) return false;
  std::istringstream in(text.substr(at + 7));
  for (double& v : out) in >> v;
  return static_cast<bool>(in);
}

std::array<double, 12> runEngine(const Case& c) {
  OneMaterial m = oneMaterial(props(0.5, c.mu));
  SimulationSettings s = quiet(1e-6);
  s.skin = 1e-3;
  Simulation sim(m.table, s);
  sim.addParticle(Vec3(-0.00105, 0, 0), 1e-3, m.id, Vec3(0.5, 0, c.vz));
  sim.addParticle(Vec3(0.00105, 0.0008, 0), 1e-3, m.id, Vec3(-0.5, 0, 0));
  sim.run(3000);
  const Snapshot snap = sim.snapshot();
  std::array<double, 12> out{};
  for (int p = 0; p < 2; ++p)
    for (int k = 0; k < 3; ++k) {
      out[static_cast<std::size_t>(6 * p + k)] = snap.velocity[static_cast<std::size_t>(p)][k];
      out[static_cast<std::size_t>(6 * p + 3 + k)] = snap.angularVelocity[static_cast<std::size_t>(p)][k];
    }
  return out;
}

}  // namespace

TEST(AgainstLiggghts, ObliqueFrictionalCollisionMatches) {
  if (!fs::exists("/usr/bin/liggghts")) GTEST_SKIP() << "LIGGGHTS 3.8 (Debian package liggghts) not installed";
  for (const Case c : {Case{0.3, 0.1}, Case{0.05, 0.0}, Case{0.8, 0.2}}) {
    std::array<double, 12> ref{};
    ASSERT_TRUE(runLiggghts(c, ref)) << "LIGGGHTS did not run";
    const std::array<double, 12> ours = runEngine(c);
    for (std::size_t k = 0; k < 12; ++k) {
      const bool spin = (k % 6) >= 3;
      // 1e-3 of the impact speed (0.5 m/s) or of the spin scale v/r (500 rad/s).
      const double tol = spin ? 0.5 : 5e-4;
      EXPECT_NEAR(ours[k], ref[k], tol) << "mu " << c.mu << " component " << k;
    }
  }
}
