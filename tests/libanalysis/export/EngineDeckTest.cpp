// SPDX-License-Identifier: Apache-2.0
// The decks' pieces that can be checked without an engine: the damping mapping for LAMMPS, the
// materials per pair, the caveats, the particle data and the meshes (the engines run the decks
// in tests/reference/ExportedDeckTest.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "libanalysis/export/DrumDeck.h"
#include "libanalysis/export/ShearCellDeck.h"
#include "libdem/walls/TriangleMesh.h"
#include "tests/support/TestFolder.h"

using namespace powdertwin;
namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A folder the deck writer makes (it is not there yet).
fs::path freshFolder(const std::string& name) { return powdertwin::testing::testFolder() / name; }

twin::DrumConditions shortDrum() {
  twin::DrumConditions c;
  c.spinUp = 0.5;
  c.record = 1.0;
  return c;
}

}  // namespace

TEST(EngineDeck, TsujiRestitutionGivesLiggghtsDampingForce) {
  // LIGGGHTS: gamma_n = 2 sqrt(5/6) |beta| sqrt(Sn m*), Sn = 2 E* a. LAMMPS Tsuji: eta = alpha(e')
  // sqrt(m* (4/3) E* a). Equal forces need alpha(e') = 2 sqrt(5/6) |beta| sqrt(2 / (4/3)).
  for (double e : {0.2, 0.5, 0.8, 0.95}) {
    const double ep = exchange::tsujiRestitution(e);
    const double l = std::log(e);
    const double beta = -l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
    double alpha = 0.0, p = 1.0;
    for (double k : {1.2728, -4.2783, 11.087, -22.348, 27.467, -18.022, 4.8218}) alpha += k * p, p *= ep;
    const double lig = 2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(2.0);
    const double lmp = alpha * std::sqrt(4.0 / 3.0);
    EXPECT_NEAR(lmp, lig, 1e-9 * lig) << "e = " << e;
    EXPECT_LT(ep, e) << "Tsuji's input restitution is lower than the restitution it models";
  }
  EXPECT_NEAR(exchange::tsujiRestitution(0.5), 0.3666513616, 1e-8);
}

TEST(EngineDeck, LiggghtsDrumDeckCarriesEveryPairAndItsMeshes) {
  params::ParameterSet set = params::plainModel();
  set.particleParticle.rollingFriction = 0.2;
  set.particleParticle.cohesionEnergyDensity = 500.0;
  set.particleParticle.staticFriction = 0.7;  // != dynamic 0.6
  set.drag.alphaCG = 150.0;
  const fs::path dir = freshFolder("lig");
  const twin::DrumConditions c = shortDrum();
  const exchange::ExportedDeck d = exchange::exportDrumDeck(exchange::Engine::Liggghts, set, c, dir);
  EXPECT_EQ(d.deck, "drum_liggghts.in");
  for (const auto& f : d.files) EXPECT_TRUE(fs::exists(dir / f)) << f;
  const std::string deck = readText(dir / d.deck);
  // types 1 particle, 2 shell, 3 end plates: friction 0.6 0.3 0.1 in the first row.
  EXPECT_NE(deck.find("coefficientFriction peratomtypepair 3 0.6 0.3 0.1 0.3 0.3 0.3 0.1 0.3 0.3"), std::string::npos) << deck;
  EXPECT_NE(deck.find("cohesionEnergyDensity peratomtypepair 3 500 0 0"), std::string::npos);
  EXPECT_NE(deck.find("coefficientRollingFriction peratomtypepair 3 0.2 0 0"), std::string::npos);
  EXPECT_NE(deck.find("pair_style gran model hertz tangential history cohesion sjkr rolling_friction epsd2"),
            std::string::npos);
  EXPECT_NE(deck.find("fix air1 class1 addforce"), std::string::npos);
  EXPECT_NE(deck.find("surface_ang_vel origin 0.0 0.0 0.0 axis 0.0 1.0 0.0 omega ${omega}"), std::string::npos);
  // mu_s != mu_d is said, in the header and in the caveats.
  bool friction = false;
  for (const auto& cv : d.caveats) friction |= cv.find("mu_s 0.7") != std::string::npos;
  EXPECT_TRUE(friction);
  EXPECT_NE(deck.find("mu_s 0.7"), std::string::npos);
  // The particles where the twin places them: the twin's count.
  const std::string data = readText(dir / "particles.data");
  EXPECT_NE(data.find(std::to_string(d.particles) + " atoms"), std::string::npos);
  EXPECT_EQ(d.particles, dem::drumParticleCount(twin::drumParameters(set, c)));
  // The shell: every vertex on the radius, from y = 0 to L, normals towards the axis.
  const dem::TriangleMesh shell = dem::readStl(dir / "shell.stl");
  ASSERT_GT(shell.triangles.size(), 300u);
  double ymin = 1, ymax = -1;
  for (const auto& t : shell.triangles) {
    for (const dem::Vec3* v : {&t.a, &t.b, &t.c}) {
      EXPECT_NEAR(std::hypot(v->x(), v->z()), c.radius, 1e-9);
      ymin = std::min(ymin, v->y()), ymax = std::max(ymax, v->y());
    }
    const dem::Vec3 n = (t.b - t.a).cross(t.c - t.a);
    const dem::Vec3 mid = (t.a + t.b + t.c) / 3.0;
    EXPECT_LT(n.x() * mid.x() + n.z() * mid.z(), 0.0) << "a shell facet faces outwards";
  }
  EXPECT_NEAR(ymin, 0.0, 1e-12);
  EXPECT_NEAR(ymax, c.length, 1e-12);
}

TEST(EngineDeck, LammpsDrumDeckSaysWhatItCannotExpress) {
  params::ParameterSet set = params::plainModel();
  set.particleParticle.cohesionEnergyDensity = 359.2668416594824;  // a calibrated value, every digit of a double
  set.particleParticle.rollingFriction = 0.1;
  const fs::path dir = freshFolder("lmp");
  const exchange::ExportedDeck d = exchange::exportDrumDeck(exchange::Engine::Lammps, set, shortDrum(), dir);
  const std::string deck = readText(dir / d.deck);
  bool cohesion = false, rolling = false;
  for (const auto& cv : d.caveats) {
    cohesion |= cv.find("no simplified-JKR cohesion") != std::string::npos;
    rolling |= cv.find("rolling spring") != std::string::npos;
    // A caveat is read by people: its figures have the digits that mean something.
    EXPECT_EQ(cv.find("359.2668"), std::string::npos) << cv;
    if (cv.find("cohesion") != std::string::npos) {
      EXPECT_NE(cv.find("(359 J/m^3 in the twin)"), std::string::npos) << cv;
    }
  }
  EXPECT_TRUE(cohesion);
  EXPECT_TRUE(rolling);
  EXPECT_NE(deck.find("no simplified-JKR cohesion"), std::string::npos) << "the caveat is in the deck's header";
  EXPECT_NE(deck.find("pair_coeff 1 1 hertz/material 5e+06 0.36665"), std::string::npos) << deck;
  EXPECT_NE(deck.find("rolling sds"), std::string::npos);
  EXPECT_NE(deck.find("region shell cylinder y 0.0 0.0 0.027 0.0 0.012 side in open 1 open 2 rotate v_angle"),
            std::string::npos);
}

TEST(EngineDeck, ShearCellDecksForBothEngines) {
  const params::ParameterSet set = params::plainModel();
  twin::ShearCellSetup s;
  s.particles = 600;
  // LAMMPS: walls of spheres, said in the caveats; the lid's spheres in the data file.
  const fs::path lmp = freshFolder("shear-lmp");
  const exchange::ExportedDeck l = exchange::exportShearCellDeck(exchange::Engine::Lammps, set, s, lmp);
  bool spheres = false, load = false;
  for (const auto& c : l.caveats) {
    spheres |= c.find("overlapping spheres") != std::string::npos;
    load |= c.find("dead weight") != std::string::npos;
  }
  EXPECT_TRUE(spheres);
  EXPECT_TRUE(load);
  const std::string data = readText(lmp / "particles.data");
  const std::size_t atoms = std::stoul(data.substr(data.find("\n\n") + 2));
  EXPECT_GT(atoms, 600u + 16u * 16u) << "bed, floor bars and lid";
  const std::string ldeck = readText(lmp / l.deck);
  EXPECT_NE(ldeck.find("fix lidbody lid rigid single force * off off on torque * off off off"), std::string::npos);
  EXPECT_NE(readText(lmp / "relieve.lmp").find("variable th0 equal $(v_theta)"), std::string::npos)
      << "a speed change carries the trough's angle over";

  const fs::path dir = freshFolder("shear");
  const exchange::ExportedDeck d = exchange::exportShearCellDeck(exchange::Engine::Liggghts, set, s, dir);
  EXPECT_EQ(d.particles, 600);
  const std::string deck = readText(dir / d.deck);
  EXPECT_NE(deck.find("mesh/surface/stress/servo file lid.stl"), std::string::npos);
  EXPECT_NE(deck.find("variable frac         index 0.2 0.4 0.6 0.8"), std::string::npos);
  // The lid in its own frame: the plate at z = 0, the bars below it.
  const dem::TriangleMesh lid = dem::readStl(dir / "lid.stl");
  double zmin = 1, zmax = -1;
  for (const auto& t : lid.triangles)
    for (const dem::Vec3* v : {&t.a, &t.b, &t.c}) zmin = std::min(zmin, v->z()), zmax = std::max(zmax, v->z());
  EXPECT_NEAR(zmax, 0.0, 1e-12);
  EXPECT_NEAR(zmin, -s.barHeight, 1e-12);
}
