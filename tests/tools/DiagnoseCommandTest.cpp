// SPDX-License-Identifier: Apache-2.0
// powdertwin diagnose from the outside: bad input refused with exit 2 and what was wrong named.
// (The diagnosis itself on the bundled LIGGGHTS-made sets: tests/loop/DiagnosisOnBundledSetsTest.cpp.)
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/TestFolder.h"
#include "tests/tools/CliRun.h"

namespace fs = std::filesystem;
using powdertwin::clitest::Result;
using powdertwin::clitest::run;

namespace {

fs::path writeConfig(const std::string& name, const std::string& text) {
  const fs::path file = powdertwin::testing::testFolder() / name;
  std::ofstream(file) << text;
  return file;
}

}  // namespace

TEST(DiagnoseCli, BadConfigsAreRefusedNamingTheProblem) {
  const fs::path missing = writeConfig("missing.json", R"({"drum": {"videos": [{"file": "nosuch.mp4", "rpm": 44}]}})");
  const Result a = run("diagnose --quiet " + missing.string());
  EXPECT_EQ(a.code, 2) << a.out;
  EXPECT_NE(a.out.find("nosuch.mp4"), std::string::npos) << a.out;

  const std::string video = (fs::path(POWDERTWIN_SOURCE_DIR) / "data/drum/lab-c_44rpm.mp4").string();
  const fs::path typo =
      writeConfig("typo.json", R"({"drum": {"videos": [{"file": ")" + video + R"(", "rpm": 44}], "spinup_s": 1}})");
  const Result b = run("diagnose --quiet " + typo.string());
  EXPECT_EQ(b.code, 2) << b.out;
  EXPECT_NE(b.out.find("spinup_s"), std::string::npos) << b.out;

  const fs::path broken = writeConfig("broken.json", "{\"drum\": ");
  const Result c = run("diagnose --quiet " + broken.string());
  EXPECT_EQ(c.code, 2) << c.out;
  EXPECT_NE(c.out.find("broken.json"), std::string::npos) << c.out;

  const fs::path control = fs::path(POWDERTWIN_SOURCE_DIR) / "data/drum/lab-c.json";
  const Result d = run("diagnose --quiet --effects air_drag,magic " + control.string());
  EXPECT_EQ(d.code, 2) << d.out;
  EXPECT_NE(d.out.find("unknown effect 'magic'"), std::string::npos) << d.out;
  EXPECT_NE(d.out.find("rolling_resistance"), std::string::npos) << d.out;  // the library is listed

  const Result help = run("diagnose --help");
  EXPECT_EQ(help.code, 0);
  for (const char* flag : {"--json", "--out", "--effects", "--parallel"}) EXPECT_NE(help.out.find(flag), std::string::npos) << flag;
}
