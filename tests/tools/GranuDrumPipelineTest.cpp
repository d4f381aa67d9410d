// SPDX-License-Identifier: Apache-2.0
// The GranuDrum pipeline from the outside, at reduced size (particles three times the measured
// size, about 1,000 of them, short runs): the sizer's file into a parameter set, the instrument's
// twin, the comparison with the bundled photographs, the calibration with held-out speeds and its
// report. What the full-size run finds is in docs/granudrum.md; this checks that every step runs
// and hands the next what it needs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/TestFolder.h"
#include "tests/tools/CliRun.h"

namespace fs = std::filesystem;
using nlohmann::json;
using powdertwin::clitest::Result;
using powdertwin::clitest::run;

namespace {

const fs::path kData = fs::path(POWDERTWIN_SOURCE_DIR) / "data" / "granudrum";
const std::string kDeckEdges = "1025,1075,1125,1175,1225,1275,1325,1375,1425,1475,1525";

json readJson(const fs::path& f) {
  std::ifstream in(f);
  return json::parse(in);
}

void writeJson(const fs::path& f, const json& j) { std::ofstream(f) << j.dump(2); }

// The bundled start set with particles three times the measured size (coarse-graining factor 3),
// its size distribution from the sizer file.
fs::path reducedStart(const fs::path& dir) {
  json start = readJson(kData / "mcc-start.json");
  start["particles"]["coarse_graining_factor"] = 3;
  const fs::path file = dir / "start.json";
  writeJson(file, start);
  const Result r = run("params psd " + (kData / "solidsizer_mcc.csv").string() + " --edges " + kDeckEdges + " -o " +
                       file.string() + " --json", false);
  EXPECT_EQ(r.code, 0) << r.out;
  return file;
}

}  // namespace

TEST(GranuDrumPipeline, SizerFileIntoAParameterSet) {
  const fs::path dir = powdertwin::testing::testFolder();
  const Result r = run("params psd " + (kData / "solidsizer_mcc.csv").string() + " --json", false);
  ASSERT_EQ(r.code, 0) << r.out;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["statistics"]["count"], 7685);
  EXPECT_EQ(j["column"], "xFmax");
  EXPECT_NEAR(j["statistics"]["number"]["d50"].get<double>(), 1.19808, 1e-9);
  EXPECT_EQ(j["table"]["classes"].size(), 10u);

  // Into an existing set: its coarse-graining factor applies, its other values stay.
  const fs::path set = reducedStart(dir);
  const json s = readJson(set);
  EXPECT_EQ(s["particles"]["density"], "1580 kg/m^3");
  const json& sizes = s["particles"]["size_distribution"];
  ASSERT_EQ(sizes.size(), 10u);
  EXPECT_EQ(sizes[0]["diameter"], "0.00315 m");  // 3 x 1.05 mm
  // The deck's number fractions, which its publishers fitted to the same file.
  EXPECT_NEAR(sizes[2]["number_fraction"].get<double>(), 0.2625, 0.005);
  EXPECT_FALSE(sizes[2].contains("mass_fraction"));
  const Result check = run("params check " + set.string() + " --json", false);
  ASSERT_EQ(check.code, 0) << check.out;
  EXPECT_EQ(json::parse(check.out)["fractions_given"], "number");

  // A bad cell: exit 2, the file, line and column named.
  std::ofstream(dir / "bad.csv") << "Particle,xFmax\n1,1200\n2,12o0\n";
  const Result bad = run("params psd " + (dir / "bad.csv").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("bad.csv:3:3:"), std::string::npos) << bad.out;
}

TEST(GranuDrumPipeline, TwinOfTheInstrumentAgainstAPhotograph) {
  const fs::path dir = powdertwin::testing::testFolder();
  const fs::path start = reducedStart(dir);
  const fs::path traj = dir / "run.h5";
  const Result r = run("sim drum --params " + start.string() +
                           " --instrument granudrum --particles 1000 --rpm 45 --spin-up 0.3 --seconds 0.1 --fps 100"
                           " --dt 2.5e-5 --settle-seconds 0.3 --quiet --json --out " + traj.string() +
                           " --residence " + (dir / "residence.png").string(),
                       false);
  ASSERT_EQ(r.code, 0) << r.out;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["particles"], 1000);  // the exact count asked for
  EXPECT_EQ(j["instrument"], "granudrum");
  EXPECT_EQ(j["camera"]["width"], 406);
  EXPECT_EQ(j["parameters"]["conditions"]["radius"], "0.042 m");
  EXPECT_EQ(j["parameters"]["conditions"]["length"], "0.02 m");
  EXPECT_TRUE(j["drift"].contains("angle_change_deg"));
  // 0.3 s at 45 rpm is 81 deg of rotation from rest: too short, and said so.
  ASSERT_FALSE(j["warnings"].empty());
  EXPECT_NE(j["warnings"][0].get<std::string>().find("spin-up is short"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "residence.png"));

  // The photograph against the trajectory filmed at the photograph's geometry.
  const Result c = run("drum compare " + (kData / "gd_nature_45rpm_averaged.bmp").string() + " " + traj.string() +
                           " --instrument granudrum --json",
                       false);
  ASSERT_EQ(c.code, 0) << c.out;
  const json cmp = json::parse(c.out);
  const double area = cmp["image_difference_mm2"];
  EXPECT_GT(area, 0.0);
  EXPECT_LT(area, cmp["image_difference"]["mask_area_mm2"].get<double>());
  EXPECT_NEAR(cmp["image_difference"]["mm_per_px"].get<double>(), 0.207, 0.002);
  EXPECT_DOUBLE_EQ(cmp["image_difference"]["mask_radius_squared_fraction"].get<double>(), 0.6);
  // The photograph itself: the drum and the bed, in mm by the instrument's diameter.
  const Result a = run("drum analyze " + (kData / "gd_nature_45rpm_averaged.bmp").string() + " --instrument granudrum");
  ASSERT_EQ(a.code, 0) << a.out;
  EXPECT_NE(a.out.find("speed             45.0 rpm"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find(") mm"), std::string::npos) << a.out;
}

TEST(GranuDrumPipeline, CalibrationWithHeldOutSpeedsAndItsReport) {
  const fs::path dir = powdertwin::testing::testFolder();
  json config = readJson(kData / "calibrate.json");
  config["start"] = reducedStart(dir).string();
  for (const char* list : {"photographs", "held_out"})
    for (auto& p : config["drum"][list]) p["file"] = (kData / p["file"].get<std::string>()).string();
  config["drum"]["spin_up_s"] = 0.5;
  config["drum"]["record_s"] = 0.1;
  config["drum"]["reuse_bed_s"] = 0.15;
  config["drum"]["scene"] = {{"particles", 1000}, {"time_step", "2.5e-5 s"}, {"fps", 100}, {"settle_time", "0.3 s"}};
  config["budget"] = 6;
  const fs::path file = dir / "calibrate.json";
  writeJson(file, config);
  const fs::path out = dir / "out";
  const Result r = run("calibrate " + file.string() + " --out " + out.string() + " --json --quiet", false);
  ASSERT_EQ(r.code, 0) << r.out;
  const json j = json::parse(r.out);
  EXPECT_LE(j["simulations"].get<int>(), 6);
  // Every condition carries the image difference; the objective has its part.
  for (const auto& c : j["conditions"]) EXPECT_TRUE(c.contains("image_difference_mm2")) << c.dump();
  EXPECT_TRUE(j["objective"]["parts"].contains("image"));
  // The calibrated set keeps the ties: particle-wall values equal the particle-particle ones.
  const json& contacts = j["parameters"]["contacts"];
  EXPECT_EQ(contacts["particle_wall"]["static_friction"], contacts["particle_particle"]["static_friction"]);
  EXPECT_EQ(contacts["particle_end_walls"]["rolling_friction"], contacts["particle_particle"]["rolling_friction"]);
  EXPECT_EQ(contacts["particle_particle"]["dynamic_friction"], contacts["particle_particle"]["static_friction"]);
  // The two fitted and the two held-out speeds, each compared and drawn.
  ASSERT_EQ(j["speeds"].size(), 4u);
  int heldOut = 0;
  for (const auto& s : j["speeds"]) {
    EXPECT_FALSE(s["failed"].get<bool>()) << s.dump();
    EXPECT_GT(s["image_difference_mm2"].get<double>(), 0.0) << s.dump();
    EXPECT_TRUE(s["centroid_shift_mm"].is_number()) << s.dump();
    EXPECT_TRUE(s["angle_difference_deg"].is_number()) << s.dump();
    heldOut += s["fitted"].get<bool>() ? 0 : 1;
  }
  EXPECT_EQ(heldOut, 2);
  for (const char* f : {"report.html", "overlay_10rpm.png", "overlay_15rpm.png", "overlay_30rpm.png", "overlay_45rpm.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
}
