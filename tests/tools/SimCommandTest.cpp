// SPDX-License-Identifier: Apache-2.0
// powdertwin sim drum / bench drum from the outside: files written, exit codes, messages.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/TestFolder.h"
#include "tests/tools/CliRun.h"

namespace fs = std::filesystem;
using powdertwin::clitest::Result;
using powdertwin::clitest::run;

namespace {

// A small drum (104 particles) so each run takes a fraction of a second.
const std::string kQuietSmallDrum = "--radius 0.012 --length 0.004 --fill 0.4 --settle-seconds 0.04 --quiet";

}  // namespace

TEST(SimDrumCli, WritesTrajectoryXdmfAndCheckpointThatResumes) {
  const fs::path dir = powdertwin::testing::testFolder();
  const Result a = run("sim drum " + kQuietSmallDrum + " --rpm 60 --seconds 0.02 --frame-interval 0.005 --seed 11 --out " +
                       (dir / "run.h5").string() + " --checkpoint " + (dir / "run.ck").string() + " --json");
  ASSERT_EQ(a.code, 0) << a.out;
  EXPECT_TRUE(fs::exists(dir / "run.h5"));
  EXPECT_TRUE(fs::exists(dir / "run.xdmf"));
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_EQ(j["frames"], 5);
  EXPECT_EQ(j["parameters"]["seed"], 11);
  EXPECT_EQ(j["parameters"]["rpm"], 60.0);
  std::ifstream x(dir / "run.xdmf");
  const std::string xdmf((std::istreambuf_iterator<char>(x)), std::istreambuf_iterator<char>());
  EXPECT_NE(xdmf.find("run.h5:/frames/000004/position"), std::string::npos);

  const Result b = run("sim drum --quiet --resume " + (dir / "run.ck").string() + " --seconds 0.01 --out " +
                       (dir / "more.h5").string() + " --json");
  ASSERT_EQ(b.code, 0) << b.out;
  const auto k = nlohmann::json::parse(b.out);
  EXPECT_NEAR(k["time"].get<double>(), j["time"].get<double>() + 0.01, 1e-9);
  EXPECT_EQ(k["parameters"]["rpm"], 60.0);  // taken from the checkpoint
}

TEST(SimDrumCli, VideoOfTheRecordedPartReadsBackThroughTheDrumAnalysis) {
  const fs::path dir = powdertwin::testing::testFolder();
  std::ofstream(dir / "set.json") << R"({"contacts": {"particle_wall": {"static_friction": 0.4}},
    "scenes": {"drum": {"rpm": 60, "fill": 0.4}}})";
  const Result a = run("sim drum " + kQuietSmallDrum + " --params " + (dir / "set.json").string() +
                       " --spin-up 0.1 --seconds 0.08 --video " + (dir / "twin.mp4").string() + " --json");
  ASSERT_EQ(a.code, 0) << a.out;
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_EQ(j["video"], (dir / "twin.mp4").string());
  EXPECT_EQ(j["frames"], 3);  // 0, 0.04, 0.08 s after the spin-up at 25 fps
  EXPECT_EQ(j["parameters"]["rpm"], 60.0);
  EXPECT_EQ(j["parameters"]["parameter_set"]["contacts"]["particle_wall"]["static_friction"], 0.4);
  EXPECT_EQ(j["camera"]["r"], 170.0);
  const Result b = run("drum analyze " + (dir / "twin.mp4").string() + " --json");
  ASSERT_EQ(b.code, 0) << b.out;
  const auto k = nlohmann::json::parse(b.out);
  const auto& first = k.is_array() ? k[0] : k;
  EXPECT_EQ(first["frames"], 3) << b.out;
  EXPECT_NEAR(first["drum"]["r"].get<double>(), 170.0, 1.0) << b.out;
  // Nothing half-written is left beside the video.
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().string().find(".part"), std::string::npos);
}

TEST(SimDrumCli, TooLargeTimeStepExitsTwoNamingTheRayleighLimit) {
  const fs::path dir = powdertwin::testing::testFolder();
  const Result r = run("sim drum " + kQuietSmallDrum + " --dt 1e-4 --seconds 0.01 --out " + (dir / "run.h5").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("Rayleigh"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "run.h5"));
}

TEST(SimDrumCli, BadParameterFileExitsTwoWithLineAndColumn) {
  const fs::path dir = powdertwin::testing::testFolder();
  std::ofstream(dir / "bad.json") << "{\n  \"rpm\": 44,\n  \"length\": 0.01,,\n}\n";
  const Result r = run("sim drum --params " + (dir / "bad.json").string() + " --out " + (dir / "run.h5").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("bad.json:3:"), std::string::npos) << r.out;
  std::ofstream(dir / "unknown.json") << "{\"rpm\": 44, \"frobnicate\": 1}";
  const Result u = run("sim drum --params " + (dir / "unknown.json").string() + " --out " + (dir / "run.h5").string());
  EXPECT_EQ(u.code, 2) << u.out;
  EXPECT_NE(u.out.find("frobnicate"), std::string::npos) << u.out;
  const Result neg = run("sim drum " + kQuietSmallDrum + " --fill -1 --out " + (dir / "run.h5").string());
  EXPECT_EQ(neg.code, 2) << neg.out;
  EXPECT_NE(neg.out.find("fill"), std::string::npos) << neg.out;
}

TEST(BenchDrumCli, JsonHasTheAgreedKeys) {
  const Result r = run("bench drum --length 0.004 --steps 20 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
  EXPECT_EQ(j["particles"], 656);  // round(0.5 pi 0.027^2 0.004 0.6 / (pi/6 0.002^3))
  EXPECT_EQ(j["steps"], 20);
  EXPECT_GT(j["seconds"].get<double>(), 0.0);
  const double rate = 656 * 20 / j["seconds"].get<double>();
  EXPECT_NEAR(j["particle_steps_per_s"].get<double>() / rate, 1.0, 1e-4);
}
