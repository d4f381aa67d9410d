// SPDX-License-Identifier: Apache-2.0
// The ring shear cell twin against LIGGGHTS 3.8 on the same cell (tools/bench/shear_cell): the
// default cell with a bed of 2,600 spheres (the full one holds 4,148), consolidated at 4 kPa and
// pre-shorn for 0.8 s (smaller and shorter so that the check fits CI; the full bed and 1.2 s agreed
// within 2.4 %, docs/shear-twin.md); the pre-shear stress over the last 0.4 s (the steady part)
// agrees within 10 %. (The yield locus slope needs several beds per code to beat a single
// bed's scatter: tools/bench/shear_twin_vs_liggghts.sh, figures in docs/shear-twin.md.)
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
}

TEST(ShearCellVsLiggghts, SteadyPreshearStressAgrees) {
  if (reference::liggghtsExecutable().empty()) GTEST_SKIP() << "liggghts is not installed (Debian package liggghts)";
  if (std::system("command -v python3 > /dev/null 2>&1") != 0) GTEST_SKIP() << "python3 is not installed";
  const fs::path dir = powdertwin::testing::testFolder() / "liggghts";
  fs::remove_all(dir);
  const std::string script = std::string(POWDERTWIN_SOURCE_DIR) + "/tools/bench/shear_cell/shear_cell_liggghts.sh";
  const double preshear = 0.8, window = 0.4;  // s
  const std::string cmd = script + " --particles " + std::to_string(kParticles) + " --fractions 0.5 --t-pre1 " + std::to_string(preshear) +
                          " --t-shear 0.05 --var final_pre=0 " + dir.string() +
                          " > " + (dir.string() + ".log") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "the LIGGGHTS run failed; see " << dir.string() << ".log";
  // The deck's record as an export, read by the measurement's reader: the mean shear stress of
  // the first pre-shear's last window.
  const shear::ShearExport ex = shear::readShearExport(dir / "shear_export.txt");
  const auto& series = ex.series;
  ASSERT_EQ(series.phase.size(), series.size()) << "the export has no phase column";
  double end = 0.0;
  for (std::size_t i = 0; i < series.size() && (end == 0.0 || series.phase[i] == shear::ShearPhase::PreShear); ++i)
    if (series.phase[i] == shear::ShearPhase::PreShear) end = series.time[i];
  ASSERT_GT(end, preshear - 0.1);
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < series.size() && series.time[i] <= end; ++i)
    if (series.phase[i] == shear::ShearPhase::PreShear && series.time[i] > end - window) sum += series.shearStress[i], ++n;
  ASSERT_GT(n, 30);
  const double liggghts = sum / n;

  params::ParameterSet set = params::plainModel();
  set.particleParticle.staticFriction = set.particleParticle.dynamicFriction = 0.6;
  set.wall.staticFriction = set.wall.dynamicFriction = 0.5;
  twin::ShearCellSetup s;  // the default cell, as the deck's
  s.particles = kParticles;
  s.fractions = {0.5};
  s.preshearMin = s.preshearMax = preshear;
  s.steadyWindow = window;  // the pre-shear's tau is the mean of its last window
  s.shearMax = 0.05;
  s.threads = 1;
  const twin::ShearTwinResult r = twin::runShearTwin(set, s);
  ASSERT_FALSE(r.preshears.empty());
  const double ours = r.preshears[0].tau;
  std::printf("steady pre-shear stress at 4 kPa: twin %.0f Pa, LIGGGHTS %.0f Pa (%+.1f %%)\n", ours, liggghts,
              100.0 * (ours - liggghts) / liggghts);
  EXPECT_NEAR(ours / liggghts, 1.0, 0.10);
}
