// SPDX-License-Identifier: Apache-2.0
// The ring shear cell twin against LIGGGHTS 3.8 on the same cell (tools/bench/shear_cell): the
// default cell with a bed of 2,600 spheres (the full one holds 4,148), consolidated at 4 kPa; the
// first pre-shear's stress over its last 0.4 s (the steady part) agrees within 10 %, without
// rolling resistance (pre-shorn 0.8 s) and with EPSD2 rolling resistance 0.3 on every pair and
// wall (pre-shorn 1.6 s: LIGGGHTS' bed with rolling resistance is still stiffening at 0.8 s,
// 2277 Pa against 2777 Pa at 1.6 s, while the twin's is steady at 2600 Pa from 0.8 s on). The full
// bed and 1.2 s agreed within 2.4 %, docs/shear-twin.md. (The yield locus slope needs several beds
// per code to beat a single bed's scatter: tools/bench/shear_twin_vs_liggghts.sh.)
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "libanalysis/shear/ShearExportReader.h"
#include "libanalysis/twin/ShearTwin.h"
#include "tests/reference/LiggghtsRun.h"
#include "tests/support/TestFolder.h"

using namespace powdertwin;
namespace fs = std::filesystem;

namespace {
constexpr int kParticles = 2600;  // spheres of 2 mm, on both sides
constexpr double kWindow = 0.4;  // s, the steady part averaged

// LIGGGHTS' steady pre-shear stress: the deck's record as an export, read by the measurement's
// reader, the mean shear stress of the first pre-shear's last window. `vars`: more deck variables.
double liggghtsPreshearStress(const std::string& name, double preshear, const std::string& vars) {
  const fs::path dir = powdertwin::testing::testFolder() / ("liggghts-" + name);
  fs::remove_all(dir);
  const std::string script = std::string(POWDERTWIN_SOURCE_DIR) + "/tools/bench/shear_cell/shear_cell_liggghts.sh";
  const std::string cmd = script + " --particles " + std::to_string(kParticles) + " --fractions 0.5 --t-pre1 " +
                          std::to_string(preshear) + " --t-shear 0.05 --var final_pre=0 " + vars + " " + dir.string() +
                          " > " + (dir.string() + ".log") + " 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    ADD_FAILURE() << "the LIGGGHTS run failed; see " << dir.string() << ".log";
    return NAN;
  }
  const shear::ShearExport ex = shear::readShearExport(dir / "shear_export.txt");
  const auto& series = ex.series;
  EXPECT_EQ(series.phase.size(), series.size()) << "the export has no phase column";
  double end = 0.0;
  for (std::size_t i = 0; i < series.size() && (end == 0.0 || series.phase[i] == shear::ShearPhase::PreShear); ++i)
    if (series.phase[i] == shear::ShearPhase::PreShear) end = series.time[i];
  EXPECT_GT(end, preshear - 0.1);
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < series.size() && series.time[i] <= end; ++i)
    if (series.phase[i] == shear::ShearPhase::PreShear && series.time[i] > end - kWindow) sum += series.shearStress[i], ++n;
  EXPECT_GT(n, 30);
  fs::remove_all(dir);
  fs::remove(dir.string() + ".log");
  return n > 0 ? sum / n : NAN;
}

// The twin on the same cell and protocol: the pre-shear's τ is the mean of its last window.
double twinPreshearStress(const params::ParameterSet& set, double preshear) {
  twin::ShearCellSetup s;  // the default cell, as the deck's
  s.particles = kParticles;
  s.fractions = {0.5};
  s.preshearMin = s.preshearMax = preshear;
  s.steadyWindow = kWindow;
  s.shearMin = 0.0;
  s.shearMax = 0.05;
  s.threads = 1;
  const twin::ShearTwinResult r = twin::runShearTwin(set, s);
  EXPECT_FALSE(r.preshears.empty());
  return r.preshears.empty() ? NAN : r.preshears[0].tau;
}

params::ParameterSet deckMaterials() {
  params::ParameterSet set = params::plainModel();
  set.particleParticle.staticFriction = set.particleParticle.dynamicFriction = 0.6;
  set.wall.staticFriction = set.wall.dynamicFriction = 0.5;
  return set;
}

void expectSameSteadyPreshear(const std::string& name, const params::ParameterSet& set, double preshear,
                              const std::string& deckVars) {
  if (reference::liggghtsExecutable().empty()) GTEST_SKIP() << "liggghts is not installed (Debian package liggghts)";
  if (std::system("command -v python3 > /dev/null 2>&1") != 0) GTEST_SKIP() << "python3 is not installed";
  const double liggghts = liggghtsPreshearStress(name, preshear, deckVars);
  const double ours = twinPreshearStress(set, preshear);
  std::printf("steady pre-shear stress at 4 kPa, %s: twin %.0f Pa, LIGGGHTS %.0f Pa (%+.1f %%)\n", name.c_str(), ours,
              liggghts, 100.0 * (ours - liggghts) / liggghts);
  EXPECT_NEAR(ours / liggghts, 1.0, 0.10);
}

}  // namespace

TEST(ShearCellVsLiggghts, SteadyPreshearStressAgrees) { expectSameSteadyPreshear("plain", deckMaterials(), 0.8, ""); }

TEST(ShearCellVsLiggghts, SteadyPreshearStressAgreesWithRollingResistance) {
  params::ParameterSet set = deckMaterials();
  for (auto* c : {&set.particleParticle, &set.wall}) {
    c->rolling = dem::RollingModel::EPSD2;
    c->rollingFriction = 0.3;
  }
  expectSameSteadyPreshear("epsd2", set, 1.6, "--var rf_pp=0.3 --var rf_pw=0.3");
}
