// SPDX-License-Identifier: Apache-2.0
// The Calibration view driven through the main window: a small calibration run in it fills the
// table of trials and the convergence plot as it goes and ends with the values, intervals and
// objective `powdertwin calibrate --json` gives for the same config; the folder it wrote opens
// again; Cancel keeps the history; a JSON that is no calibration is refused naming the key.
#include <gtest/gtest.h>

#include <QLabel>
#include <QTableWidget>

#include <fstream>
#include <memory>

#include "GuiTestSupport.h"
#include "gui/app/BackgroundTask.h"
#include "gui/app/CalibrationView.h"
#include "gui/app/ChartPanel.h"
#include "gui/app/MainWindow.h"
#include "gui/app/Quantity.h"
#include "tests/tools/SmallDrumConfig.h"

namespace powdertwin::gui {
namespace {

using testing::app;
using testing::findErrorDialog;
using testing::runCli;
using testing::saveScreenshot;
using testing::waitUntil;

TEST(CalibrationView, RunsACalibrationAsTheCommandLineDoesAndShowsItsTrialsAsTheyCome) {
  app();
  testing::TestDir dir;
  const QString config = QString::fromStdString(testconfig::smallDrumConfig(dir.path().toStdString()).string());
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->resize(1400, 900);
  window->show();
  ASSERT_TRUE(window->showView("calibration"));
  auto* view = qobject_cast<CalibrationView*>(window->view("calibration"));
  view->runConfig(config, dir.filePath("gui"));
  // Trials appear while it still runs.
  ASSERT_TRUE(waitUntil([&] { return view->trialsShown() > 0 || !window->task().isRunning(); }, 300000));
  EXPECT_TRUE(window->task().isRunning()) << "the first trial showed only at the end";
  EXPECT_TRUE(view->charts().front()->hasChart());
  ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }, 600000));
  ASSERT_EQ(findErrorDialog(), nullptr) << findErrorDialog()->informativeText().toStdString();
  ASSERT_FALSE(view->result().is_null());
  saveScreenshot(*window, "calibration_view");

  const auto cli = runCli({"calibrate", config, "--json", "--quiet", "--out", dir.filePath("cli")});
  ASSERT_EQ(cli.exitCode, 0) << cli.err;
  const auto j = nlohmann::json::parse(cli.out);
  EXPECT_EQ(view->result().at("uncertainty"), j.at("uncertainty"));
  EXPECT_EQ(view->result().at("objective"), j.at("objective"));
  EXPECT_EQ(view->result().at("warnings"), j.at("warnings"));
  EXPECT_EQ(view->trialsShown(), static_cast<int>(j.at("trials").size()));
  auto* estimates = view->findChild<QTableWidget*>("calibrationEstimates");
  ASSERT_EQ(estimates->rowCount(), 1);
  EXPECT_EQ(estimates->item(0, 0)->text(), "rolling_friction");
  EXPECT_DOUBLE_EQ(estimates->item(0, 2)->data(Qt::UserRole).toDouble(), j["uncertainty"]["rolling_friction"]["value"].get<double>());
  EXPECT_DOUBLE_EQ(estimates->item(0, 3)->data(Qt::UserRole).toDouble(), j["uncertainty"]["rolling_friction"]["low"].get<double>());
  // Shown to the digits of the interval's half-width, as `calibrate` prints it (not to a fixed
  // four decimals).
  const auto& e = j["uncertainty"]["rolling_friction"];
  const double value = e["value"], low = e["low"], high = e["high"];
  EXPECT_EQ(estimates->item(0, 2)->text(), localFigure(value, Precision::uncertainty(0.5 * (high - low))));
  auto* summary = view->findChild<QLabel*>("calibrationSummary");
  EXPECT_TRUE(summary->text().contains("rolling_friction")) << summary->text().toStdString();
  EXPECT_TRUE(summary->text().contains("rolling_friction = " + localInterval(value, low, high))) << summary->text().toStdString();

  // The folder it wrote opens again into a new window as it was.
  std::unique_ptr<MainWindow> again(createMainWindow());
  again->openPaths({dir.filePath("gui/calibration.json")});
  auto* reopened = qobject_cast<CalibrationView*>(again->view("calibration"));
  EXPECT_EQ(reopened->result().at("uncertainty"), j.at("uncertainty"));
  EXPECT_EQ(reopened->trialsShown(), view->trialsShown());
}

TEST(CalibrationView, ACancelledRunKeepsItsHistory) {
  app();
  testing::TestDir dir;
  const QString config = QString::fromStdString(testconfig::smallDrumConfig(dir.path().toStdString()).string());
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  auto* view = qobject_cast<CalibrationView*>(window->view("calibration"));
  view->runConfig(config, dir.filePath("out"));
  ASSERT_TRUE(waitUntil([&] { return view->trialsShown() > 0 || !window->task().isRunning(); }, 300000));
  ASSERT_TRUE(window->task().isRunning());
  window->task().cancel();
  ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }, 30000)) << "Cancel stops it";
  EXPECT_EQ(findErrorDialog(), nullptr);
  EXPECT_TRUE(view->result().is_null());
  std::ifstream history(dir.filePath("out/history.jsonl").toStdString());
  std::string line;
  int lines = 0;
  while (std::getline(history, line)) ++lines;
  EXPECT_GE(lines, 2) << "the header and the trial shown";
}

TEST(CalibrationView, AJsonThatIsNoCalibrationIsRefusedNamingTheKey) {
  app();
  testing::TestDir dir;
  std::ofstream(dir.filePath("calibration.json").toStdString()) << R"({"objective": {}, "trials": []})";
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  window->openPaths({dir.filePath("calibration.json")});
  ASSERT_TRUE(waitUntil([] { return findErrorDialog() != nullptr; }, 5000));
  const QString text = findErrorDialog()->text() + " " + findErrorDialog()->informativeText();
  EXPECT_TRUE(text.contains("calibration.json")) << text.toStdString();
  EXPECT_TRUE(text.contains("\"uncertainty\" is missing")) << text.toStdString();
  findErrorDialog()->close();
}

}  // namespace
}  // namespace powdertwin::gui
