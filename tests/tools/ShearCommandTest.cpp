// SPDX-License-Identifier: Apache-2.0
// powdertwin shear analyze / plot as a lab would run them: exit codes, JSON keys, files.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <utility>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>

#include "libanalysis/shear/ShearExportWriter.h"
#include "libanalysis/shear/SyntheticShearTest.h"
#include "tests/support/TestFolder.h"

namespace fs = std::filesystem;

namespace {

fs::path stderrFile() { return powdertwin::testing::testFolder() / "stderr.txt"; }

struct ShearCliRun {
  int code = -1;
  std::string out;
};

// Runs the CLI with stdout captured (stderr to a file beside it).
ShearCliRun runCli(const std::string& args) {
  const fs::path err = stderrFile();
  const std::string cmd = std::string("QT_QPA_PLATFORM=offscreen '") + POWDERTWIN_CLI + "' " + args + " 2>'" + err.string() + "'";
  ShearCliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string data(const std::string& name) { return std::string("'") + POWDERTWIN_SOURCE_DIR + "/data/shear/" + name + "'"; }

fs::path shearScratch(const std::string& name) { return powdertwin::testing::testFolder() / name; }

}  // namespace

TEST(ShearCommand, AnalyzeJsonHasTheDocumentedKeys) {
  const ShearCliRun r = runCli("shear analyze --json " + data("nmc622-old_04kPa_r1.txt") + " " + data("nmc622-new_flowfunction.txt"));
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("program"), "powdertwin");
  EXPECT_TRUE(j.contains("version"));
  ASSERT_EQ(j.at("loci").size(), 5u);
  for (const auto& l : j.at("loci")) {
    for (const char* key : {"file", "sigma_pre", "tau_pre", "points", "sigma1", "sigma2", "sigma_c", "ffc", "ffc_class",
                            "phi_e_deg", "phi_lin_deg", "tau_c", "friction"})
      EXPECT_TRUE(l.contains(key)) << key;
    EXPECT_EQ(l.at("points").size(), 4u);
    EXPECT_EQ(l.at("points")[0].size(), 2u);
    EXPECT_EQ(l.at("ffc_class"), "easy-flowing");
    EXPECT_GT(l.at("sigma1").get<double>(), l.at("sigma_pre").get<double>());  // stresses in Pa
  }
  EXPECT_GE(j.at("repeats").size(), 4u);
  EXPECT_FALSE(j.at("flow_function").empty());
}

TEST(ShearCommand, JsonCarriesTheNewFlagsBesideTheOldKeys) {
  const ShearCliRun r = runCli("shear analyze --json " + data("nmc622-old_04kPa_r1.txt") + " " + data("nmc622-new_04kPa_typed-points.csv"));
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("options").at("scale_to_mean_preshear"), false);
  ASSERT_EQ(j.at("loci").size(), 3u);
  const auto& series = j.at("loci")[0];
  for (const char* key : {"preshear_points", "steady_points", "valid", "problem", "sigma_t", "r_squared", "cohesionless",
                          "preshear_steady_state", "preshear_checks", "shear_points", "measured_points", "preshear_scaled",
                          "preshear_above_locus", "preshear_above_locus_tolerance", "warnings"})
    EXPECT_TRUE(series.contains(key)) << key;
  EXPECT_EQ(series.at("cohesionless"), false);
  EXPECT_EQ(series.at("preshear_steady_state"), true);
  ASSERT_EQ(series.at("preshear_checks").size(), 4u);  // the first pre-shear and three re-pre-shears
  for (const auto& c : series.at("preshear_checks")) {
    EXPECT_EQ(c.at("steady_state").at("reached"), true);
    EXPECT_LE(c.at("steady_state").at("criterion").get<double>(), 1.0);
  }
  ASSERT_EQ(series.at("shear_points").size(), 4u);
  EXPECT_FALSE(series.at("shear_points")[0].at("tau_steady").is_null());
  EXPECT_TRUE(series.at("warnings").empty());
  // A typed table cannot tell whether its pre-shears were steady: null, not true.
  EXPECT_TRUE(j.at("loci")[1].at("preshear_steady_state").is_null());
  EXPECT_TRUE(j.at("loci")[1].at("preshear_checks")[0].at("steady_state").is_null());
}

TEST(ShearCommand, ReadsATwinSeriesAndFlagsUnsteadyPreshears) {
  using namespace powdertwin::shear;
  LocusTruth t = locusFromFlowability(4000, 31, 6.0, 0.9, 105);
  t.shearFractions = {0.4, 0.6, 0.8};
  SynthesisOptions o;
  o.sampleInterval = 0.01;  // 100 Hz, as the twin writes
  o.tauScatter = 0.04;
  o.scatterCorrelation = 0.1;
  o.normalOvershoot = 0.07;
  o.unloadCreep = 250;
  o.preshearOvershoot = 0.15;
  ShearSeries s = synthesizeShearTest({t}, o, 4);
  s.metadata.sample = "twin";
  const fs::path steady = shearScratch("twin-100Hz.txt");
  std::ofstream(steady, std::ios::binary) << writeShearSeries(s, englishTabStyle());
  const ShearCliRun good = runCli("shear analyze --json '" + steady.string() + "'");
  ASSERT_EQ(good.code, 0) << good.out;
  const auto j = nlohmann::json::parse(good.out);
  ASSERT_EQ(j.at("loci").size(), 1u);
  EXPECT_EQ(j.at("loci")[0].at("points").size(), 3u);
  EXPECT_EQ(j.at("loci")[0].at("preshear_steady_state"), true);

  o.tauScatter = 0.02;
  o.scatterCorrelation = 0;
  o.preshearOvershoot = 0.5;
  o.preshearPeakTime = 6;
  o.firstPreshear = o.preshear = 16;
  s = synthesizeShearTest({t}, o, 4);
  const fs::path unsteady = shearScratch("twin-short-preshears.txt");
  std::ofstream(unsteady, std::ios::binary) << writeShearSeries(s, englishTabStyle());
  const ShearCliRun bad = runCli("shear analyze --json '" + unsteady.string() + "'");
  ASSERT_EQ(bad.code, 0) << bad.out;
  const auto badJson = nlohmann::json::parse(bad.out);
  const auto& l = badJson.at("loci")[0];
  EXPECT_EQ(l.at("preshear_steady_state"), false);
  EXPECT_EQ(l.at("preshear_checks")[0].at("steady_state").at("reached"), false);
  EXPECT_FALSE(l.at("warnings").empty());
  const ShearCliRun table = runCli("shear analyze '" + unsteady.string() + "'");
  ASSERT_EQ(table.code, 0);
  EXPECT_NE(table.out.find("NO 3/3"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("did not reach steady state"), std::string::npos) << table.out;
  const ShearCliRun csv = runCli("shear analyze --csv '" + unsteady.string() + "'");
  EXPECT_NE(csv.out.find(",preshear_steady_state,cohesionless,preshear_scaled,warnings"), std::string::npos);
  EXPECT_NE(csv.out.find(",false,false,false,"), std::string::npos) << csv.out;
}

TEST(ShearCommand, CohesionlessLocusHasNullStrengthsAndItsOwnClass) {
  const fs::path file = shearScratch("cohesionless.csv");
  {
    std::ofstream f(file);
    f << "Test,σ_pre (kPa),τ_pre (kPa),σ_sh (kPa),τ_sh (kPa)\n";
    for (double s : {0.8, 1.6, 2.4, 3.2}) f << "1,4.0,2.25," << s << "," << 0.6 * s - 0.02 << "\n";
  }
  const ShearCliRun r = runCli("shear analyze --json '" + file.string() + "'");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto parsed = nlohmann::json::parse(r.out);
  const auto& l = parsed.at("loci")[0];
  EXPECT_EQ(l.at("valid"), true);
  EXPECT_EQ(l.at("cohesionless"), true);
  EXPECT_TRUE(l.at("sigma_c").is_null());
  EXPECT_TRUE(l.at("ffc").is_null());
  EXPECT_TRUE(l.at("sigma_t").is_null());
  EXPECT_FALSE(l.at("sigma1").is_null());
  EXPECT_EQ(l.at("ffc_class"), "cohesionless (free-flowing)");
  const ShearCliRun table = runCli("shear analyze '" + file.string() + "'");
  ASSERT_EQ(table.code, 0);
  EXPECT_NE(table.out.find("cohesionless (free-flowing)"), std::string::npos) << table.out;
  EXPECT_EQ(table.out.find("free-flowing  "), std::string::npos);
  const ShearCliRun scaled = runCli("shear analyze --json --scale-to-mean-preshear '" + file.string() + "'");
  ASSERT_EQ(scaled.code, 0);
  const auto js = nlohmann::json::parse(scaled.out);
  EXPECT_EQ(js.at("options").at("scale_to_mean_preshear"), true);
  EXPECT_EQ(js.at("loci")[0].at("preshear_scaled"), true);
}

TEST(ShearCommand, AnalyzeAFolderAsTableAndCsv) {
  const ShearCliRun table = runCli("shear analyze " + std::string("'") + POWDERTWIN_SOURCE_DIR + "/data/shear'");
  ASSERT_EQ(table.code, 0);
  EXPECT_NE(table.out.find("Repeats: mean ± standard deviation"), std::string::npos);
  EXPECT_NE(table.out.find("easy-flowing"), std::string::npos);
  const ShearCliRun csv = runCli("shear analyze --csv " + data("nmc622-old_03kPa_r3.csv"));
  ASSERT_EQ(csv.code, 0);
  EXPECT_NE(csv.out.find("file,sample,locus,sigma_pre"), std::string::npos);
}

TEST(ShearCommand, BadInputExitsTwoAndPrintsNoNumbers) {
  const fs::path bad = shearScratch("truncated.txt");
  {
    std::ofstream f(bad);
    f << "Time [s];Normal stress [Pa];Shear stress [Pa]\n0;4000;10\n1;4000\n";
  }
  const ShearCliRun r = runCli("shear analyze --json " + data("nmc622-old_04kPa_r1.txt") + " '" + bad.string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(runCli("shear analyze '" + shearScratch("missing.txt").string() + "'").code, 2);
  EXPECT_EQ(runCli("shear analyze --json --csv " + data("nmc622-old_04kPa_r1.txt")).code, 2);
  EXPECT_EQ(runCli("shear analyze --columns 'speed=3' " + data("nmc622-old_04kPa_r1.txt")).code, 2);
  const ShearCliRun keep = runCli("shear analyze --keep-going --csv " + data("nmc622-old_04kPa_r1.txt") + " '" + bad.string() + "'");
  EXPECT_EQ(keep.code, 2);
  EXPECT_NE(keep.out.find("nmc622-old_04kPa_r1.txt"), std::string::npos);
  EXPECT_EQ(keep.out.find("truncated.txt"), std::string::npos);
}

TEST(ShearCommand, AFileOfNoBreakSpacesIsBadInputNotACrash) {
  for (const auto& [name, bytes] : {std::pair<std::string, std::string>{"nbsp-utf8.txt", "\xC2\xA0\xC2\xA0\n"},
                                    std::pair<std::string, std::string>{"nbsp-latin1.txt", "\xA0\r\n\xA0"}}) {
    const fs::path file = shearScratch(name);
    std::ofstream(file, std::ios::binary) << bytes;
    const ShearCliRun r = runCli("shear analyze '" + file.string() + "'");
    EXPECT_EQ(r.code, 2) << name;
    EXPECT_TRUE(r.out.empty()) << r.out;
    std::ifstream err(stderrFile());
    const std::string message((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
    EXPECT_NE(message.find(name), std::string::npos) << message;
    EXPECT_NE(message.find("white space"), std::string::npos) << message;
  }
}

TEST(ShearCommand, PlotWritesPngAndSvg) {
  for (const char* ext : {"png", "svg"}) {
    const fs::path out = shearScratch(std::string("plot.") + ext);
    fs::remove(out);
    const ShearCliRun r = runCli("shear plot " + data("nmc622-new_flowfunction.txt") + " --locus 2 -o '" + out.string() + "'");
    ASSERT_EQ(r.code, 0) << ext;
    ASSERT_TRUE(fs::exists(out));
    EXPECT_GT(fs::file_size(out), 5000u);
  }
  EXPECT_EQ(runCli("shear plot " + data("nmc622-new_flowfunction.txt") + " --locus 9 -o '" + shearScratch("x.png").string() + "'").code, 2);
  EXPECT_EQ(runCli("shear plot " + data("nmc622-new_flowfunction.txt") + " -o '" + shearScratch("x.pdf").string() + "'").code, 2);
}

TEST(ShearCommand, CompareGivesTheR2OfTheWholeCurvesAndAnOverlay) {
  using namespace powdertwin::shear;
  // A twin-like run of the bundled 4 kPa test's protocol: a hundred times faster, at 100 Hz, with
  // labelled phases, τ 10 % above the measurement's.
  LocusTruth t = locusFromFlowability(4000, 31, 6.0, 0.9, 105);
  t.shearFractions = {0.4, 0.6, 0.8};
  SynthesisOptions o;
  o.finalPreshear = true;
  const fs::path measured = shearScratch("compare-measured.txt");
  std::ofstream(measured, std::ios::binary) << writeShearSeries(synthesizeShearTest({t}, o, 1), englishTabStyle());
  const double k = 0.01;
  o.sampleInterval *= k, o.firstPreshear *= k, o.preshear *= k, o.shear *= k, o.peakTime *= k, o.preshearRise *= k;
  o.unload *= k, o.ramp *= k;
  o.labelPhases = true;
  ShearSeries fast = synthesizeShearTest({t}, o, 2);
  for (double& tau : fast.shearStress) tau *= 1.1;
  ExportStyle style = englishTabStyle();
  style.phaseColumn = true;
  const fs::path simulated = shearScratch("compare-simulated.txt");
  std::ofstream(simulated, std::ios::binary) << writeShearSeries(fast, style);

  const fs::path plot = shearScratch("compare.png");
  fs::remove(plot);
  const ShearCliRun r = runCli("shear compare '" + measured.string() + "' '" + simulated.string() + "' --json --plot '" +
                          plot.string() + "'");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"r2", "rms_difference_pa", "samples", "measured_phases", "simulated_phases", "phases", "warnings",
                          "measured", "simulated", "plot"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j.at("phases").size(), 7u);
  EXPECT_EQ(j.at("phases").size(), j.at("measured_phases").get<std::size_t>());
  const double r2 = j.at("r2").get<double>();
  EXPECT_GT(r2, 0.5);
  EXPECT_LT(r2, 0.95) << "a τ 10 % high is not a match";
  for (const auto& p : j.at("phases"))
    EXPECT_NEAR(p.at("tau_simulated_pa").get<double>(), 1.1 * p.at("tau_measured_pa").get<double>(),
                0.03 * p.at("tau_measured_pa").get<double>());
  EXPECT_GT(fs::file_size(plot), 5000u);
  // A file against itself agrees exactly; the text output says so.
  const ShearCliRun self = runCli("shear compare '" + measured.string() + "' '" + measured.string() + "'");
  ASSERT_EQ(self.code, 0) << self.out;
  EXPECT_NE(self.out.find("R^2 1.000"), std::string::npos) << self.out;
  // Typed points hold no curve.
  const ShearCliRun typed = runCli("shear compare " + data("nmc622-old_04kPa_typed-points.txt") + " '" + simulated.string() + "'");
  EXPECT_EQ(typed.code, 2);
  std::ifstream err(stderrFile());
  const std::string message((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_NE(message.find("typed-points.txt"), std::string::npos) << message;
  EXPECT_NE(message.find("not a time series"), std::string::npos) << message;
}
