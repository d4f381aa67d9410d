// SPDX-License-Identifier: Apache-2.0
// The demo's report (tools/report/make_report.py) shows its figures as the CLI does: a
// calibrated set's values with the digits that mean something (it printed "cohesion energy
// density 359.2668416594824 J/m^3" in its parameter table and the decks' caveats), each interval
// to its half-width, by the rule of the library's formatFigure.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "libanalysis/common/Figures.h"
#include "tests/support/TestFolder.h"
#include "tests/tools/CliRun.h"

namespace fs = std::filesystem;
using nlohmann::json;
using powdertwin::clitest::run;

TEST(Report, FiguresHaveTheDigitsThatMeanSomething) {
  if (std::system("command -v python3 > /dev/null 2>&1") != 0) GTEST_SKIP() << "python3 is not installed";
  const fs::path dir = powdertwin::testing::testFolder();
  const fs::path set = dir / "calibrated.json";
  const double cohesion = 359.2668416594824;
  ASSERT_EQ(run("params new --static-friction 0.5912345678 --dynamic-friction 0.5 --cohesion 359.2668416594824 -o " +
                set.string()).code, 0);
  std::ifstream in(set);
  const json parameters = json::parse(in);
  // A diagnosis as `diagnose` writes it, with the estimates' intervals of several widths.
  const std::vector<std::array<double, 3>> estimates = {
      {cohesion, 312.5, 405.9}, {0.5912345678, 0.5801, 0.6023}, {189.8123, 188.7456, 190.9321}, {2.5e-5, 1.0e-5, 4.0e-5}};
  json fitted = json::object();
  for (std::size_t k = 0; k < estimates.size(); ++k)
    fitted["p" + std::to_string(k)] = {{"value", estimates[k][0]}, {"low", estimates[k][1]}, {"high", estimates[k][2]}};
  const json candidate = {{"effect", "cohesion"}, {"objective", 12.345678}, {"removed", 0.8123}, {"parameters", fitted}};
  const json diagnosis = {{"effect", "cohesion"},
                          {"verdict", "cohesion removes most of the residual"},
                          {"objective", {{"start", 63.12345}, {"observations", 6}, {"noise_band", 22.0}}},
                          {"simulations", 12},
                          {"wall_seconds", 600.2},
                          {"existing", candidate},
                          {"candidates", json::array({candidate})},
                          {"per_condition", json::array()},
                          {"error_before", 1.234},
                          {"error_after", 0.2},
                          {"parameters", parameters}};
  fs::create_directories(dir / "diagnosis");
  std::ofstream(dir / "diagnosis" / "diagnosis.json") << diagnosis.dump(2);
  std::ofstream(dir / "start.json") << parameters.dump(2);
  // A deck the calibrated set does not fit whole: its caveat names the cohesion.
  fs::create_directories(dir / "decks");
  const auto deck = run("export lammps " + set.string() + " --scene drum -o " + (dir / "decks" / "lammps_drum").string() +
                        " --json", false);
  ASSERT_EQ(deck.code, 0) << deck.out;
  std::ofstream(dir / "decks" / "lammps_drum.json") << deck.out;

  const std::string cmd = "python3 '" + std::string(POWDERTWIN_SOURCE_DIR) + "/tools/report/make_report.py' '" + dir.string() +
                          "' > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream html(dir / "report.html");
  const std::string report((std::istreambuf_iterator<char>(html)), std::istreambuf_iterator<char>());
  // No figure of the report carries a double's 16 digits.
  EXPECT_EQ(report.find("359.2668"), std::string::npos);
  EXPECT_EQ(report.find("0.5912345"), std::string::npos);
  // The parameter tables: three significant digits (the set says nothing more of them).
  EXPECT_NE(report.find("<td>" + powdertwin::formatFigure(cohesion) + " J/m^3</td>"), std::string::npos);
  EXPECT_NE(report.find("<td>0.591</td>"), std::string::npos);
  // The caveat as the library wrote it.
  EXPECT_NE(report.find("(359 J/m^3 in the twin)"), std::string::npos);
  // Each interval to its half-width, as the CLI prints it.
  for (std::size_t k = 0; k < estimates.size(); ++k) {
    const std::string shown =
        "p" + std::to_string(k) + " " + powdertwin::formatWithInterval(estimates[k][0], estimates[k][1], estimates[k][2]);
    EXPECT_NE(report.find(shown), std::string::npos) << shown;
  }
}
