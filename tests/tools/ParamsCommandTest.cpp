// SPDX-License-Identifier: Apache-2.0
// powdertwin params from-shear / check from the outside.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "libanalysis/common/Figures.h"
#include "tests/support/TestFolder.h"
#include "tests/tools/CliRun.h"

namespace fs = std::filesystem;
using powdertwin::clitest::Result;
using powdertwin::clitest::run;

namespace {

const std::string kData = std::string(POWDERTWIN_SOURCE_DIR) + "/data/";

}  // namespace

TEST(ParamsCli, StartValuesFromTheTesterFollowTheLoci) {
  const fs::path dir = powdertwin::testing::testFolder();
  const Result r = run("params from-shear " + kData + "shear/nmc622-old_04kPa_r1.txt " + kData +
                       "shear/nmc622-old_04kPa_r2.txt -o " + (dir / "start.json").string() + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["loci"], 2);
  const double muS = j["static_friction"]["mean"];
  const double muD = j["dynamic_friction"]["mean"];
  const double k = j["cohesion_energy_density"]["mean"];
  // The bundled exports' loci (data/shear/README.md): phi_lin about 33-34 deg, tau_c about 0.35 kPa.
  EXPECT_NEAR(muS, std::tan(33.6 * M_PI / 180), 0.03);
  EXPECT_LT(muD, muS);
  EXPECT_NEAR(k, 370, 60);
  EXPECT_EQ(j["parameters"]["provenance"]["measurements"].size(), 2u);
  // The written file is a parameter set the other commands read.
  const Result c = run("params check " + (dir / "start.json").string() + " --json");
  ASSERT_EQ(c.code, 0) << c.out;
  EXPECT_EQ(nlohmann::json::parse(c.out)["parameters"]["contacts"]["particle_particle"]["static_friction"], muS);
  // The text shows each with the digits its spread over the loci leaves; the JSON keeps them all.
  const Result text = run("params from-shear " + kData + "shear/nmc622-old_04kPa_r1.txt " + kData +
                          "shear/nmc622-old_04kPa_r2.txt -o " + (dir / "again.json").string());
  ASSERT_EQ(text.code, 0) << text.out;
  EXPECT_NE(text.out.find("mu_s = " + powdertwin::formatWithUncertainty(muS, j["static_friction"]["sd"]) + "  "),
            std::string::npos) << text.out;
  EXPECT_NE(text.out.find("mu_d = " + powdertwin::formatWithUncertainty(muD, j["dynamic_friction"]["sd"]) + "  "),
            std::string::npos) << text.out;
  EXPECT_NE(text.out.find("k    = " + powdertwin::formatWithUncertainty(k, j["cohesion_energy_density"]["sd"]) + " J/m^3"),
            std::string::npos) << text.out;
}

TEST(ParamsCli, BundledPaperSetsAreValid) {
  for (const char* f : {"nmc622-old_004kPa.json", "nmc622-new_010kPa.json"}) {
    const Result r = run("params check " + kData + "params/" + f + " --json");
    ASSERT_EQ(r.code, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out)["parameters"];
    EXPECT_EQ(j["contacts"]["particle_wall"]["cohesion_energy_density"], "30 J/m^3");
  }
  const auto old4 = nlohmann::json::parse(run("params check " + kData + "params/nmc622-old_004kPa.json --json").out);
  EXPECT_EQ(old4["parameters"]["contacts"]["particle_particle"]["static_friction"], 0.591);
  EXPECT_EQ(old4["parameters"]["contacts"]["particle_particle"]["cohesion_energy_density"], "362 J/m^3");
}

TEST(ParamsCli, BadFileExitsTwoNamingTheKey) {
  const fs::path dir = powdertwin::testing::testFolder();
  std::ofstream(dir / "bad.json") << R"({"contacts": {"particle_particle": {"restitution": 0}}})";
  const Result r = run("params check " + (dir / "bad.json").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("bad.json"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("contacts.particle_particle.restitution"), std::string::npos) << r.out;
  std::ofstream(dir / "nounit.json") << R"({"particles": {"youngs_modulus": 5}})";
  const Result u = run("params check " + (dir / "nounit.json").string());
  EXPECT_EQ(u.code, 2) << u.out;
  EXPECT_NE(u.out.find("unit is missing"), std::string::npos) << u.out;
}
