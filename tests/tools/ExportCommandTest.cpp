// SPDX-License-Identifier: Apache-2.0
// powdertwin export, sim import and the backend flags from the outside: files written, JSON keys
// (a contract with users' scripts), exit codes and messages.
#include <gtest/gtest.h>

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

fs::path plainSet(const fs::path& dir) {
  const fs::path p = dir / "plain.json";
  const Result r = run("params new --rolling-friction 0.1 --name plain -o " + p.string());
  EXPECT_EQ(r.code, 0) << r.out;
  return p;
}

const std::string kSmallDrum = "--radius 0.012 --length 0.004 --fill 0.4 --settle-seconds 0.04";

}  // namespace

TEST(ExportCli, WritesADeckAndSaysWhatItHolds) {
  const fs::path dir = powdertwin::testing::testFolder();
  const fs::path p = plainSet(dir);
  const Result r = run("export liggghts " + p.string() + " --scene drum --rpm 98 -o " + (dir / "lig").string() + " --json",
                       false);
  ASSERT_EQ(r.code, 0) << r.out;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["deck"], "drum_liggghts.in");
  EXPECT_EQ(j["particles"], 1968);
  EXPECT_EQ(j["engine"], "liggghts");
  for (const auto& f : j["files"]) EXPECT_TRUE(fs::exists(dir / "lig" / f.get<std::string>())) << f;
  EXPECT_TRUE(fs::exists(dir / "lig" / "export.json"));
  EXPECT_EQ(j["command"], json::array({"liggghts", "-in", "drum_liggghts.in"}));
}

TEST(ExportCli, RefusesWhatCannotBeExported) {
  const fs::path dir = powdertwin::testing::testFolder();
  const fs::path p = plainSet(dir);
  Result r = run("export liggghts " + p.string() + " --scene shear --rpm 44 -o " + (dir / "x").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--rpm belongs to --scene drum"), std::string::npos) << r.out;
  r = run("export gromacs " + p.string() + " -o " + (dir / "x").string());
  EXPECT_EQ(r.code, 2);
  r = run("export liggghts " + (dir / "missing.json").string() + " -o " + (dir / "x").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("missing.json"), std::string::npos) << r.out;
}

TEST(ExportCli, CaveatsGoToStderr) {
  const fs::path dir = powdertwin::testing::testFolder();
  const fs::path p = dir / "mu.json";
  // A calibrated cohesion, with every digit of a double: the caveat shows the ones that mean something.
  ASSERT_EQ(run("params new --static-friction 0.7 --dynamic-friction 0.6 --cohesion 359.2668416594824 -o " + p.string()).code, 0);
  const Result r = run("export lammps " + p.string() + " -o " + (dir / "lmp").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("export: lammps: particle-particle: one friction coefficient, the dynamic 0.6"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("no simplified-JKR cohesion in LAMMPS' pair granular (359 J/m^3 in the twin)"), std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("359.2668"), std::string::npos) << r.out;
}

TEST(SimImportCli, TheTwinsDumpReadsBackToTheSameAnalysis) {
  const fs::path dir = powdertwin::testing::testFolder();
  const Result sim = run("sim drum " + kSmallDrum + " --rpm 60 --seconds 0.2 --fps 25 --frame-interval 0.04 --quiet --dump " +
                             (dir / "run.dump").string() + " --json",
                         false);
  ASSERT_EQ(sim.code, 0) << sim.out;
  const json s = json::parse(sim.out);
  const Result imp = run("sim import " + (dir / "run.dump").string() + " --rpm 60 --radius 0.012 --fps 25 --json", false);
  ASSERT_EQ(imp.code, 0) << imp.out;
  const json i = json::parse(imp.out);
  EXPECT_EQ(i["frames"], s["frames"]);
  EXPECT_EQ(i["particles"], s["particles"]);
  EXPECT_NEAR(i["analysis"]["centroid_r"][0].get<double>(), s["analysis"]["centroid_r"][0].get<double>(), 1e-3);
  EXPECT_NEAR(i["analysis"]["centroid_r"][1].get<double>(), s["analysis"]["centroid_r"][1].get<double>(), 1e-3);
}

TEST(SimImportCli, ABadDumpNamesTheFileAndTheLine) {
  const fs::path dir = powdertwin::testing::testFolder();
  const fs::path dump = dir / "cut.dump";
  std::ofstream(dump) << "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n-1 1\n"
                      << "ITEM: ATOMS id type x y z radius\n1 1 0 0 0 0.001\n2 1 0 0.1 0 0.001\n";
  Result r = run("sim import " + dump.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find(dump.string() + ":12"), std::string::npos) << r.out;
  std::ofstream(dump) << "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff ff\n-1 x\n";
  r = run("sim import " + dump.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("box bounds"), std::string::npos) << r.out;
  std::ofstream(dump) << "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n-1 1\n"
                      << "ITEM: ATOMS id type x y z\n1 1 0 0 0\n";
  r = run("sim import " + dump.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("no column \"radius\""), std::string::npos) << r.out;
}

TEST(BackendCli, BadCombinationsAreRefused) {
  Result r = run("sim drum " + kSmallDrum + " --json --partition gpu");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--partition is for --scheduler slurm"), std::string::npos) << r.out;
  r = run("sim drum " + kSmallDrum + " --json --backend lammps --checkpoint x.ck");
  EXPECT_EQ(r.code, 2);
  r = run("sim shear --backend lammps --json --particles 300 --out run.h5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--out (a trajectory) is for the embedded twin"), std::string::npos) << r.out;
  r = run("sim drum " + kSmallDrum + " --json --ranks 0");
  EXPECT_EQ(r.code, 2);
}
