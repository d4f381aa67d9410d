// SPDX-License-Identifier: Apache-2.0
// The Compare view driven through the main window: a measured shear test and a twin-like one
// opened into it show the R², the phase table and both charts that `powdertwin shear compare
// --json` computes for the same files; typed points are refused with a dialog naming the file.
#include <gtest/gtest.h>

#include <QLabel>
#include <QTableWidget>

#include <cmath>
#include <fstream>
#include <memory>

#include "GuiTestSupport.h"
#include "gui/app/BackgroundTask.h"
#include "gui/app/ChartPanel.h"
#include "gui/app/CompareView.h"
#include "gui/app/MainWindow.h"
#include "libanalysis/shear/ShearExportWriter.h"
#include "libanalysis/shear/SyntheticShearTest.h"

namespace powdertwin::gui {
namespace {

using testing::app;
using testing::findErrorDialog;
using testing::runCli;
using testing::saveScreenshot;
using testing::sourcePath;
using testing::waitUntil;

// A twin-like run of the bundled 4 kPa test's protocol: a hundred times faster at 100 Hz, its
// phases labelled, τ 8 % above the measurement's locus.
QString writeSimulated(const testing::TestDir& dir) {
  using namespace powdertwin::shear;
  LocusTruth t = locusFromFlowability(4000, 33, 6.0, 0.9, 105);
  SynthesisOptions o;
  o.finalPreshear = true;
  const double k = 0.01;
  o.sampleInterval *= k, o.firstPreshear *= k, o.preshear *= k, o.shear *= k, o.peakTime *= k, o.preshearRise *= k;
  o.unload *= k, o.ramp *= k;
  o.labelPhases = true;
  o.tauScatter = 0.03;
  ShearSeries s = synthesizeShearTest({t}, o, 5);
  for (double& tau : s.shearStress) tau *= 1.08;
  ExportStyle style = englishTabStyle();
  style.phaseColumn = true;
  const QString path = dir.filePath("twin_04kPa.txt");
  std::ofstream(path.toStdString(), std::ios::binary) << writeShearSeries(s, style);
  return path;
}

TEST(CompareView, ShowsTheComparisonOfTheCli) {
  app();
  testing::TestDir dir;
  const QString measured = sourcePath("data/shear/nmc622-old_04kPa_r1.txt");
  const QString simulated = writeSimulated(dir);
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->resize(1400, 900);
  window->show();
  ASSERT_TRUE(window->showView("compare"));
  window->openPaths({measured, simulated});
  ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }));
  ASSERT_EQ(findErrorDialog(), nullptr) << findErrorDialog()->informativeText().toStdString();
  auto* view = qobject_cast<CompareView*>(window->view("compare"));
  ASSERT_NE(view, nullptr);
  ASSERT_TRUE(view->comparison().has_value()) << "both sides open: the curves are compared";
  EXPECT_EQ(view->openFilesList(), QStringList({measured, simulated}));

  const auto cli = runCli({"shear", "compare", measured, simulated, "--json"});
  ASSERT_EQ(cli.exitCode, 0) << cli.err;
  const auto j = nlohmann::json::parse(cli.out);
  EXPECT_NEAR(view->comparison()->r2, j.at("r2").get<double>(), 1e-12);
  auto* table = view->findChild<QTableWidget*>("comparePhases");
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(static_cast<std::size_t>(table->rowCount()), j.at("phases").size());
  auto* summary = view->findChild<QLabel*>("compareSummary");
  ASSERT_NE(summary, nullptr);
  EXPECT_TRUE(summary->text().contains(QStringLiteral("R² = ")));
  EXPECT_TRUE(summary->text().contains(QString::number(j.at("samples").get<int>()))) << summary->text().toStdString();
  for (ChartPanel* chart : view->charts()) EXPECT_TRUE(chart->hasChart()) << chart->name().toStdString();
  saveScreenshot(*window, "compare_view_shear");

  // The project file keeps both sides.
  const QJsonObject state = view->saveState();
  EXPECT_EQ(state.value("measured").toString(), measured);
  EXPECT_EQ(state.value("simulated").toString(), simulated);
  EXPECT_NEAR(state.value("r2").toDouble(), j.at("r2").get<double>(), 1e-12);
}

TEST(CompareView, TypedPointsAreRefusedNamingTheFile) {
  app();
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  ASSERT_TRUE(window->showView("compare"));
  window->openPaths({sourcePath("data/shear/nmc622-old_04kPa_typed-points.txt")});
  ASSERT_TRUE(waitUntil([&] { return findErrorDialog() != nullptr || !window->task().isRunning(); }));
  ASSERT_TRUE(waitUntil([&] { return findErrorDialog() != nullptr; }, 5000));
  const QString text = findErrorDialog()->text() + " " + findErrorDialog()->informativeText();
  EXPECT_TRUE(text.contains("typed-points.txt")) << text.toStdString();
  EXPECT_TRUE(text.contains("not a time series")) << text.toStdString();
  findErrorDialog()->close();
  auto* view = qobject_cast<CompareView*>(window->view("compare"));
  EXPECT_FALSE(view->comparison().has_value());
}

}  // namespace
}  // namespace powdertwin::gui
