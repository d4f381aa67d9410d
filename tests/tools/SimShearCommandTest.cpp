// SPDX-License-Identifier: Apache-2.0
// powdertwin sim shear from the outside: the export that shear analyze reads, the JSON, the
// trajectory, and bad input refused with exit 2 and the parameter named.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "libanalysis/shear/ShearExportWriter.h"
#include "libanalysis/shear/SyntheticShearTest.h"
#include "tests/support/TestFolder.h"
#include "tests/tools/CliRun.h"

namespace fs = std::filesystem;
using powdertwin::clitest::Result;
using powdertwin::clitest::run;

namespace {

// A small cell on a short protocol (two shear points): about ten seconds.
const std::string kSmallCell =
    "--inner-radius 0.010 --outer-radius 0.020 --wall-height 0.024 --floor-bars 8 --lid-bars 8 --bar-height 0.002 "
    "--particles 1000 --sigma-pre 3000 --fractions 0.4,0.8 --shear-speed 0.8 --preshear-max 0.6 --shear-max 0.5 "
    "--threads 2 --quiet";

}  // namespace

TEST(SimShearCli, ExportIsReadByShearAnalyzeAndJsonNamesTheRun) {
  const fs::path dir = powdertwin::testing::testFolder();
  const Result a = run("sim shear " + kSmallCell + " --seed 7 --static-friction 0.5 --export " + (dir / "twin.txt").string() +
                           " --out " + (dir / "run.h5").string() + " --frame-interval 0.2 --json",
                       false);
  ASSERT_EQ(a.code, 0) << a.out;
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_EQ(j["particles"], 1000);
  EXPECT_EQ(j["parameters"]["seed"], 7);
  EXPECT_EQ(j["parameters"]["parameter_set"]["contacts"]["particle_particle"]["static_friction"], 0.5);
  EXPECT_EQ(j["parameters"]["setup"]["fractions"], nlohmann::json::array({0.4, 0.8}));
  EXPECT_EQ(j["preshears"].size(), 3u);
  ASSERT_EQ(j["loci"].size(), 1u);
  EXPECT_EQ(j["loci"][0]["points"].size(), 2u);
  EXPECT_GT(j["samples"].get<int>(), 50);
  EXPECT_NEAR(j["shear_area"].get<double>(), 3.14159265 * (0.02 * 0.02 - 0.01 * 0.01), 1e-9);
  EXPECT_TRUE(fs::exists(dir / "run.h5"));
  EXPECT_TRUE(fs::exists(dir / "run.xdmf"));
  EXPECT_GT(j["trajectory_frames"].get<int>(), 3);
  // The spheres' overlaps at the pre-shears' ends, in fractions of d (a few per cent at 3 kPa).
  const auto& ov = j["overlaps"];
  EXPECT_GT(ov["contacts"].get<int>(), 1000);
  EXPECT_GT(ov["mean_fraction_of_d"].get<double>(), 0.0);
  EXPECT_LT(ov["mean_fraction_of_d"].get<double>(), ov["largest_fraction_of_d"].get<double>());
  EXPECT_EQ(ov["hertz_limit_fraction_of_d"].get<double>(), 0.05);
  EXPECT_EQ(ov["beyond_hertz"].get<bool>(), ov["largest_fraction_of_d"].get<double>() > 0.05);

  // The measurement's evaluation reads the twin's export to the same points.
  const Result b = run("shear analyze --json " + (dir / "twin.txt").string(), false);
  ASSERT_EQ(b.code, 0) << b.out;
  const auto k = nlohmann::json::parse(b.out);
  EXPECT_EQ(k["files"][0]["kind"], "time_series");
  ASSERT_EQ(k["loci"].size(), 1u);
  ASSERT_EQ(k["loci"][0]["points"].size(), 2u);
  for (int p = 0; p < 2; ++p)
    for (int c = 0; c < 2; ++c)
      EXPECT_NEAR(k["loci"][0]["points"][p][c].get<double>(), j["loci"][0]["points"][p][c].get<double>(), 1.0);
}

TEST(SimShearCli, BadInputIsRefusedNamingTheParameter) {
  const Result fraction = run("sim shear " + kSmallCell + " --fractions 0.5,1.5 --json");
  EXPECT_EQ(fraction.code, 2) << fraction.out;
  EXPECT_NE(fraction.out.find("fraction"), std::string::npos) << fraction.out;
  const Result dt = run("sim shear " + kSmallCell + " --dt 0.001 --json");
  EXPECT_EQ(dt.code, 2) << dt.out;
  EXPECT_NE(dt.out.find("time step"), std::string::npos) << dt.out;
  std::string crossed = kSmallCell;
  crossed.replace(crossed.find("--outer-radius 0.020"), 20, "--outer-radius 0.005");
  const Result radii = run("sim shear " + crossed + " --json");
  EXPECT_EQ(radii.code, 2) << radii.out;
  EXPECT_NE(radii.out.find("outer radius"), std::string::npos) << radii.out;
  const Result nothing = run("sim shear " + kSmallCell);
  EXPECT_EQ(nothing.code, 2) << nothing.out;
  EXPECT_NE(nothing.out.find("nothing to write"), std::string::npos) << nothing.out;
  const Result help = run("sim shear --help");
  EXPECT_EQ(help.code, 0);
  for (const char* flag : {"--inner-radius", "--outer-radius", "--floor-bars", "--lid-bars", "--bar-height", "--bar-width",
                           "--particles", "--diameters", "--density", "--youngs-modulus", "--poisson-ratio",
                           "--restitution", "--static-friction", "--dynamic-friction", "--wall-friction",
                           "--rolling-friction", "--rolling-model", "--cohesion", "--shear-speed", "--seed", "--threads",
                           "--params", "--quiet", "--json", "--sigma-pre", "--fractions", "--export", "--out"})
    EXPECT_NE(help.out.find(flag), std::string::npos) << flag;
}

TEST(SimShearCli, MatchRunsAtTheMeasuredLoadsAndComparesTheCurves) {
  using namespace powdertwin::shear;
  // An instrument's test at 3 kPa with shears at 0.3 and 0.7 of it.
  LocusTruth t = locusFromFlowability(3000, 25, 6.0, 0.9, 105);
  t.shearFractions = {0.3, 0.7};
  SynthesisOptions o;
  o.finalPreshear = true;
  ShearSeries s = synthesizeShearTest({t}, o, 3);
  s.metadata.preshearNormalStress = 3000.0;
  const fs::path dir = powdertwin::testing::testFolder();
  std::ofstream(dir / "measured.txt", std::ios::binary) << writeShearSeries(s, englishTabStyle());
  const Result r = run("sim shear " + kSmallCell + " --match " + (dir / "measured.txt").string() + " --json", false);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["parameters"]["setup"]["sigma_pre"], "3000 Pa") << "the set load, not --sigma-pre's";
  const auto fractions = j["parameters"]["setup"]["fractions"];
  ASSERT_EQ(fractions.size(), 2u) << "the measured shears, not --fractions'";
  EXPECT_NEAR(fractions[0].get<double>(), 0.3, 0.02);
  EXPECT_NEAR(fractions[1].get<double>(), 0.7, 0.02);
  const auto& c = j["comparison"];
  ASSERT_TRUE(c.contains("r2")) << c.dump();
  EXPECT_TRUE(c["r2"].is_number());
  EXPECT_LT(c["r2"].get<double>(), 1.0);
  EXPECT_GE(c["phases"].size(), 4u);  // pre-shear, shear, pre-shear, shear
  EXPECT_EQ(c["measured"], (dir / "measured.txt").string());
  // Typed points cannot be matched.
  const Result typed = run("sim shear " + kSmallCell + " --match " + std::string(POWDERTWIN_SOURCE_DIR) +
                           "/data/shear/nmc622-old_04kPa_typed-points.txt --json");
  EXPECT_EQ(typed.code, 2);
  EXPECT_NE(typed.out.find("not a time series"), std::string::npos) << typed.out;
}
