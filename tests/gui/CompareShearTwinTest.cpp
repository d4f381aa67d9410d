// SPDX-License-Identifier: Apache-2.0
// The shear page's "Run twin…": the ring shear cell twin launched against a measured test in the
// small fast cell fills the simulated curve in while it runs, writes its export and opens it, so
// the R² and the phase table are what `powdertwin shear compare --json` prints for the measured
// export and the one the run wrote; a cancelled run stops and leaves no file behind.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>

#include <cmath>
#include <fstream>
#include <memory>
#include <set>

#include "GuiTestSupport.h"
#include "gui/app/BackgroundTask.h"
#include "gui/app/ChartPanel.h"
#include "gui/app/CompareView.h"
#include "gui/app/MainWindow.h"
#include "gui/app/Quantity.h"
#include "gui/app/SimulationView.h"
#include "libanalysis/shear/ShearExportReader.h"
#include "libanalysis/shear/ShearExportWriter.h"
#include "libanalysis/shear/SyntheticShearTest.h"

namespace powdertwin::gui {
namespace {

using testing::app;
using testing::findErrorDialog;
using testing::runCli;
using testing::saveScreenshot;
using testing::waitUntil;

// An instrument's test at a set 3 kPa with shears at 0.3 and 0.7 of it (as the CLI's --match test).
QString writeMeasuredShear(const testing::TestDir& dir) {
  using namespace powdertwin::shear;
  LocusTruth t = locusFromFlowability(3000, 25, 6.0, 0.9, 105);
  t.shearFractions = {0.3, 0.7};
  SynthesisOptions o;
  o.finalPreshear = true;
  ShearSeries s = synthesizeShearTest({t}, o, 3);
  s.metadata.preshearNormalStress = 3000.0;
  const QString path = dir.filePath("measured.txt");
  std::ofstream(path.toStdString(), std::ios::binary) << writeShearSeries(s, englishTabStyle());
  return path;
}

struct ShearTwinWindow {
  std::unique_ptr<MainWindow> window{createMainWindow()};
  CompareView* view = nullptr;
  explicit ShearTwinWindow(const QString& measured) {
    window->resize(1400, 900);
    window->show();
    // The Simulation tab's threads are the twin's: one, so the window's live chart does not stall a
    // team of OpenMP threads on a small machine.
    window->view("simulation")->findChild<QSpinBox*>("sim_threads")->setValue(1);
    EXPECT_TRUE(window->showView("compare"));
    view = qobject_cast<CompareView*>(window->view("compare"));
    window->openPaths({measured});
    EXPECT_TRUE(idle());
    view->findChild<QComboBox*>("compareTwinCell")->setCurrentIndex(1);
  }
  bool idle(int timeoutMs = 60000) { return waitUntil([&] { return !window->task().isRunning(); }, timeoutMs); }
};

// Points of the curve chart's simulated lines (one per phase).
qsizetype simulatedPoints(ChartPanel& panel) {
  qsizetype n = 0;
  if (!panel.chart()) return 0;
  for (QAbstractSeries* s : panel.chart()->series())
    if (auto* line = qobject_cast<QLineSeries*>(s); line && line->name() == QStringLiteral("Simulation")) n += line->count();
  return n;
}

QStringList filesIn(const testing::TestDir& dir) { return QDir(dir.path()).entryList(QDir::Files | QDir::Hidden); }

TEST(CompareShearTwin, ALaunchedTwinFillsInLiveAndIsComparedAsTheCliComparesItsExport) {
  app();
  testing::TestDir dir;
  const QString measured = writeMeasuredShear(dir);
  ShearTwinWindow w(measured);
  CompareView& view = *w.view;
  auto* run = view.findChild<QPushButton*>("compareRunTwin");
  ASSERT_NE(run, nullptr);
  EXPECT_TRUE(run->isEnabled()) << "a measurement is open";
  EXPECT_EQ(view.twinCell(), CompareView::TwinCell::Small);
  EXPECT_EQ(view.twinSetup().particles, 1000);
  EXPECT_EQ(view.twinSetup().threads, 1) << "the Simulation tab's threads";

  const QString exported = dir.filePath("twin.txt");
  view.runTwin(exported);
  EXPECT_TRUE(view.twinRunning());
  EXPECT_FALSE(run->isEnabled());
  // While it runs the curve grows, a few times a second, and the R² waits for its end.
  std::set<std::size_t> seen;
  qsizetype chartPoints = 0;
  bool comparedWhileRunning = false, shot = false;
  ASSERT_TRUE(waitUntil(
      [&] {
        if (view.twinRunning()) {
          if (view.liveSamples() > 0) seen.insert(view.liveSamples());
          if (view.liveComparison()) {
            chartPoints = std::max(chartPoints, simulatedPoints(*view.charts().front()));
            comparedWhileRunning = comparedWhileRunning || view.comparison().has_value();
            if (!shot && view.liveComparison()->phases.size() >= 2) {
              saveScreenshot(*w.window, "compare_view_shear_twin_running");
              shot = true;
            }
          }
        }
        return !w.window->task().isRunning();
      },
      120000));
  ASSERT_EQ(findErrorDialog(), nullptr) << findErrorDialog()->informativeText().toStdString();
  EXPECT_GE(seen.size(), 3u) << "the simulated side filled in live";
  EXPECT_GT(chartPoints, 0) << "the live curve is drawn";
  EXPECT_FALSE(comparedWhileRunning) << "the R² waits for the whole run";
  EXPECT_FALSE(view.twinRunning());
  EXPECT_TRUE(run->isEnabled());

  // The export written is the simulated side, at the measurement's set load, of the small cell.
  ASSERT_TRUE(QFile::exists(exported));
  EXPECT_EQ(filesIn(dir), QStringList({"measured.txt", "twin.txt"})) << "no temporary left";
  EXPECT_EQ(view.openFilesList(), QStringList({measured, exported}));
  EXPECT_EQ(view.findChild<QLabel*>("compareSimulated")->text(), QStringLiteral("twin.txt"));
  const shear::ShearExport twin = shear::readShearExport(exported.toStdString());
  ASSERT_TRUE(twin.metadata.preshearNormalStress.has_value());
  EXPECT_DOUBLE_EQ(*twin.metadata.preshearNormalStress, 3000.0) << "the measured set load";
  ASSERT_TRUE(twin.metadata.shearArea.has_value());
  // The export keeps a few digits of the area.
  EXPECT_NEAR(*twin.metadata.shearArea, M_PI * (0.020 * 0.020 - 0.010 * 0.010), 1e-7) << "the small cell";
  EXPECT_EQ(twin.series.phase.size(), twin.series.size()) << "the twin's phase labels";

  const auto cli = runCli({"shear", "compare", measured, exported, "--json"});
  ASSERT_EQ(cli.exitCode, 0) << cli.err;
  const auto j = nlohmann::json::parse(cli.out);
  ASSERT_TRUE(view.comparison().has_value());
  const auto& c = *view.comparison();
  ASSERT_TRUE(j.at("r2").is_number()) << j.dump();
  EXPECT_NEAR(c.r2, j.at("r2").get<double>(), 1e-12);
  EXPECT_EQ(c.samples, j.at("samples").get<std::size_t>());
  auto* table = view.findChild<QTableWidget*>("comparePhases");
  ASSERT_EQ(static_cast<std::size_t>(table->rowCount()), j.at("phases").size());
  EXPECT_GE(table->rowCount(), 4) << "pre-shear, shear, pre-shear, shear";
  const char* keys[] = {"sigma_measured_pa", "sigma_simulated_pa", "tau_measured_pa", "tau_simulated_pa",
                        "rms_difference_pa"};
  for (int r = 0; r < table->rowCount(); ++r) {
    const auto& p = j.at("phases")[r];
    for (int k = 0; k < 5; ++k)
      EXPECT_EQ(table->item(r, k + 1)->text(), formatNumber(p.at(keys[k]).get<double>() / 1e3, 3))
          << "row " << r << " " << keys[k];
    EXPECT_EQ(table->item(r, 6)->text().toULongLong(), p.at("samples").get<unsigned long long>()) << "row " << r;
  }
  EXPECT_TRUE(view.findChild<QLabel*>("compareSummary")->text().contains(formatNumber(c.r2, 3)));
  for (ChartPanel* chart : view.charts()) EXPECT_TRUE(chart->hasChart()) << chart->name().toStdString();
  saveScreenshot(*w.window, "compare_view_shear_twin_done");
}

TEST(CompareShearTwin, CancelStopsTheRunAndLeavesNoFile) {
  app();
  testing::TestDir dir;
  const QString measured = writeMeasuredShear(dir);
  ShearTwinWindow w(measured);
  CompareView& view = *w.view;
  const QString exported = dir.filePath("twin.txt");
  view.runTwin(exported);
  ASSERT_TRUE(view.twinRunning());
  // Cancel once its first samples are shown: it is well under way and far from done.
  ASSERT_TRUE(waitUntil([&] { return view.liveSamples() > 0 || !view.twinRunning(); }, 60000));
  ASSERT_TRUE(view.twinRunning()) << "the run ended before it could be cancelled";
  EXPECT_TRUE(view.findChild<QLabel*>("compareSimulated")->text().contains("running"));
  w.window->findChild<QPushButton*>("cancelButton")->click();
  ASSERT_TRUE(w.idle(5000)) << "the twin did not stop";
  EXPECT_FALSE(view.twinRunning());
  EXPECT_EQ(findErrorDialog(), nullptr);
  EXPECT_FALSE(QFile::exists(exported)) << "no export of a cancelled run";
  EXPECT_EQ(filesIn(dir), QStringList({"measured.txt"})) << "no half-written file";
  EXPECT_FALSE(view.comparison().has_value());
  EXPECT_EQ(view.openFilesList(), QStringList({measured}));
  EXPECT_EQ(view.findChild<QLabel*>("compareSimulated")->text(), QStringLiteral("(none)"));
  EXPECT_TRUE(view.findChild<QPushButton*>("compareRunTwin")->isEnabled());
}

}  // namespace
}  // namespace powdertwin::gui
