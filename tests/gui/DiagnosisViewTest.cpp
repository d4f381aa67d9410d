// SPDX-License-Identifier: Apache-2.0
// The Diagnosis view driven through the main window: the folder a diagnosis wrote (its
// diagnosis.json is the library's toJson of the result, what `powdertwin diagnose --out DIR` and
// `--json` write) opened into it shows the verdict, the error before and after per condition,
// the candidates with their scores, the residual and the overlays beside it; a JSON file that is
// not a diagnosis is refused naming the file and the missing key; the report exported holds what
// the tab shows.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QTableWidget>

#include <fstream>
#include <memory>

#include "DiagnosisSample.h"
#include "GuiTestSupport.h"
#include "gui/app/BackgroundTask.h"
#include "gui/app/DiagnosisView.h"
#include "gui/app/MainWindow.h"
#include "gui/app/ParameterSetView.h"
#include "gui/app/ResultTable.h"
#include "libanalysis/diagnosis/Diagnosis.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "tests/tools/SmallDrumConfig.h"

namespace powdertwin::gui {
namespace {

using testing::airDragResult;
using testing::writeDiagnosisFolder;
using testing::app;
using testing::runCli;
using testing::findErrorDialog;
using testing::saveScreenshot;
using testing::waitUntil;

TEST(DiagnosisView, ShowsTheResultADiagnosisWrote) {
  app();
  // As the main job leaves them: out/diagnosis/ with the result and the set, out/overlay_*.png.
  testing::TestDir out;
  ASSERT_TRUE(QDir(out.path()).mkdir("diagnosis"));
  const QDir dir(out.filePath("diagnosis"));
  const auto j = diagnosis::toJson(airDragResult());
  std::ofstream(dir.filePath("diagnosis.json").toStdString()) << j.dump(2);
  params::writeParameterSet(dir.filePath("diagnosed.json").toStdString(), airDragResult().parameters);
  QImage overlay(64, 64, QImage::Format_RGB32);
  overlay.fill(Qt::gray);
  ASSERT_TRUE(overlay.save(out.filePath("overlay_after_98rpm.png")));

  std::unique_ptr<MainWindow> window(createMainWindow());
  window->resize(1400, 900);
  window->show();
  window->openPaths({dir.path()});  // the folder: its diagnosis and its diagnosed parameter set
  ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }));
  ASSERT_EQ(findErrorDialog(), nullptr) << findErrorDialog()->informativeText().toStdString();
  auto* view = qobject_cast<DiagnosisView*>(window->view("diagnosis"));
  ASSERT_NE(view, nullptr);
  ASSERT_FALSE(view->result().is_null());
  EXPECT_EQ(view->openFilesList(), QStringList{dir.filePath("diagnosis.json")});
  auto* params = qobject_cast<ParameterSetView*>(window->view("parameters"));
  ASSERT_TRUE(params->parameterSet().has_value()) << "diagnosed.json opens in the Parameters view";
  EXPECT_DOUBLE_EQ(params->parameterSet()->drag.alphaCG, 189.8);

  auto* verdict = view->findChild<QLabel*>("diagnosisVerdict");
  EXPECT_TRUE(verdict->text().contains("air_drag")) << verdict->text().toStdString();
  EXPECT_TRUE(verdict->text().contains(QLocale().toString(3.35, 'f', 2))) << verdict->text().toStdString();
  EXPECT_TRUE(verdict->text().contains(QLocale().toString(0.19, 'f', 2))) << verdict->text().toStdString();
  EXPECT_TRUE(verdict->text().contains("alpha_cg")) << verdict->text().toStdString();

  auto* per = view->findChild<QTableWidget*>("diagnosisPerCondition");
  ASSERT_EQ(static_cast<std::size_t>(per->rowCount()), j.at("per_condition").size());
  for (int row = 0; row < per->rowCount(); ++row) {
    const auto& c = j.at("per_condition")[static_cast<std::size_t>(row)];
    EXPECT_EQ(per->item(row, 0)->text().toStdString(), c.at("condition").get<std::string>());
    EXPECT_DOUBLE_EQ(per->item(row, 2)->data(Qt::UserRole).toDouble(), c["centroid_shift_percent_r"]["before"][0].get<double>());
    EXPECT_DOUBLE_EQ(per->item(row, 9)->data(Qt::UserRole).toDouble(), c["centroid_deviation_percent"]["after"][1].get<double>());
    EXPECT_DOUBLE_EQ(per->item(row, 11)->data(Qt::UserRole).toDouble(), c["angle_difference_deg"]["after"].get<double>());
  }
  auto* cand = view->findChild<QTableWidget*>("diagnosisCandidates");
  ASSERT_EQ(static_cast<std::size_t>(cand->rowCount()), 1 + j.at("candidates").size()) << "the existing model first";
  EXPECT_DOUBLE_EQ(cand->item(1, 3)->data(Qt::UserRole).toDouble(), 100.0 * j["candidates"][0]["removed"].get<double>());
  EXPECT_TRUE(cand->item(1, 0)->font().bold()) << "the chosen effect stands out";
  EXPECT_FALSE(cand->item(2, 0)->font().bold());
  auto* residual = view->findChild<QTableWidget*>("diagnosisResidual");
  EXPECT_EQ(static_cast<std::size_t>(residual->rowCount()), j.at("residual").size());
  EXPECT_NE(view->findChild<QLabel*>("diagnosisOverlay"), nullptr);
  window->showView("diagnosis");
  waitUntil([] { return false; }, 200);  // laid out at its size
  saveScreenshot(*window, "diagnosis_view");

  const QJsonObject state = view->saveState();
  EXPECT_EQ(state.value("effect").toString(), "air_drag");
  EXPECT_DOUBLE_EQ(state.value("error_after").toDouble(), 0.19);
}

TEST(DiagnosisView, AJsonThatIsNoDiagnosisIsRefusedNamingTheKey) {
  app();
  testing::TestDir dir;
  std::ofstream(dir.filePath("diagnosis.json").toStdString()) << R"({"effect": "none", "error_before": 1.0})";
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  window->openPaths({dir.filePath("diagnosis.json")});
  ASSERT_TRUE(waitUntil([] { return findErrorDialog() != nullptr; }, 5000));
  const QString text = findErrorDialog()->text() + " " + findErrorDialog()->informativeText();
  EXPECT_TRUE(text.contains("diagnosis.json")) << text.toStdString();
  EXPECT_TRUE(text.contains("\"error_after\" is missing")) << text.toStdString();
  findErrorDialog()->close();
  EXPECT_TRUE(qobject_cast<DiagnosisView*>(window->view("diagnosis"))->result().is_null());
}


TEST(DiagnosisView, RunsADiagnosisAsTheCommandLineDoes) {
  app();
  testing::TestDir dir;
  const QString config = QString::fromStdString(testconfig::smallDrumConfig(dir.path().toStdString()).string());
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  ASSERT_TRUE(window->showView("diagnosis"));
  auto* view = qobject_cast<DiagnosisView*>(window->view("diagnosis"));
  view->setEffects({"air_drag", "rolling_resistance"});
  EXPECT_EQ(view->effects(), QStringList({"air_drag", "rolling_resistance"}));
  view->runConfig(config, dir.filePath("gui"));
  ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }, 600000));
  ASSERT_EQ(findErrorDialog(), nullptr) << findErrorDialog()->informativeText().toStdString();
  ASSERT_FALSE(view->result().is_null());
  EXPECT_TRUE(QFileInfo::exists(dir.filePath("gui/diagnosis.json")));
  EXPECT_TRUE(QFileInfo::exists(dir.filePath("gui/diagnosed.json")));

  const auto cli = runCli({"diagnose", config, "--json", "--quiet", "--out", dir.filePath("cli"), "--effects",
                           "air_drag,rolling_resistance"});
  ASSERT_EQ(cli.exitCode, 0) << cli.err;
  const auto j = nlohmann::json::parse(cli.out);
  for (const char* key : {"effect", "error_before", "error_after", "per_condition", "candidates", "residual"})
    EXPECT_EQ(view->result().at(key), j.at(key)) << key;
  auto* per = view->findChild<QTableWidget*>("diagnosisPerCondition");
  ASSERT_EQ(per->rowCount(), 1);
  EXPECT_DOUBLE_EQ(per->item(0, 2)->data(Qt::UserRole).toDouble(),
                   j["per_condition"][0]["centroid_shift_percent_r"]["before"][0].get<double>());
}

TEST(DiagnosisView, ACancelledRunKeepsItsHistoriesAndWritesNoResult) {
  app();
  testing::TestDir dir;
  const QString config = QString::fromStdString(testconfig::smallDrumConfig(dir.path().toStdString()).string());
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  auto* view = qobject_cast<DiagnosisView*>(window->view("diagnosis"));
  view->setEffects({"air_drag"});
  view->runConfig(config, dir.filePath("out"));
  // Cancelled once its first calibration keeps a history (the video analysed, simulations begun).
  ASSERT_TRUE(waitUntil([&] { return !QDir(dir.filePath("out/history")).isEmpty(QDir::Files); }, 120000));
  ASSERT_TRUE(window->task().isRunning());
  window->task().cancel();
  ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }, 30000)) << "Cancel stops it";
  EXPECT_EQ(findErrorDialog(), nullptr);
  EXPECT_FALSE(QFileInfo::exists(dir.filePath("out/diagnosis.json")));
  EXPECT_TRUE(QFileInfo(dir.filePath("out/history")).isDir());
  EXPECT_TRUE(view->result().is_null());
}

// Export report writes the tab as one HTML page: every cell the tables show, the verdict, and the
// overlay embedded as a PNG that decodes to the image beside the result.
TEST(DiagnosisView, ExportsItsReportWithTheNumbersAndImagesItShows) {
  app();
  testing::TestDir out;
  const QString folder = writeDiagnosisFolder(out.path());
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  auto* view = qobject_cast<DiagnosisView*>(window->view("diagnosis"));
  auto* button = view->findChild<QPushButton*>("diagnosisExportReport");
  EXPECT_FALSE(button->isEnabled()) << "nothing to report yet";
  EXPECT_THROW(view->exportReport(out.filePath("none.html")), std::invalid_argument);
  window->openPaths({QDir(folder).filePath("diagnosis.json")});
  ASSERT_FALSE(view->result().is_null());
  EXPECT_TRUE(button->isEnabled());

  const QString report = out.filePath("report/diagnosis.html");
  ASSERT_TRUE(QDir().mkpath(out.filePath("report")));
  view->exportReport(report);
  EXPECT_EQ(QDir(out.filePath("report")).entryList(QDir::Files), QStringList{"diagnosis.html"}) << "no temporary left";
  QFile file(report);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  const QString html = QString::fromUtf8(file.readAll());
  for (const char* name : {"diagnosisPerCondition", "diagnosisCandidates", "diagnosisResidual"}) {
    auto* table = view->findChild<QTableWidget*>(name);
    ASSERT_GT(table->rowCount(), 0) << name;
    for (int r = 0; r < table->rowCount(); ++r)
      for (int c = 0; c < table->columnCount(); ++c)
        EXPECT_TRUE(html.contains("<td>" + table->item(r, c)->text().toHtmlEscaped() + "</td>") ||
                    html.contains("<td><b>" + table->item(r, c)->text().toHtmlEscaped() + "</b></td>"))
            << name << " row " << r << " column " << c << ": " << table->item(r, c)->text().toStdString();
    EXPECT_TRUE(html.contains("<th>" + table->horizontalHeaderItem(0)->text().toHtmlEscaped() + "</th>"));
  }
  EXPECT_TRUE(html.contains("<td><b>air_drag</b></td>")) << "the chosen effect stands out";
  EXPECT_TRUE(html.contains(QLocale().toString(3.35, 'f', 2)) && html.contains(QLocale().toString(0.19, 'f', 2)));
  EXPECT_TRUE(html.contains(view->findChild<QLabel*>("diagnosisVerdict")->text()));

  // The overlay is in the page itself and is the image the folder holds.
  const QRegularExpression uri("src='data:image/png;base64,([A-Za-z0-9+/=]+)'");
  const auto match = uri.match(html);
  ASSERT_TRUE(match.hasMatch());
  QImage embedded;
  ASSERT_TRUE(embedded.loadFromData(QByteArray::fromBase64(match.captured(1).toLatin1()), "PNG"));
  const QImage original(out.filePath("overlay_after_98rpm.png"));
  EXPECT_EQ(embedded.size(), original.size());
  EXPECT_EQ(embedded.pixel(10, 10), original.pixel(10, 10));
  EXPECT_TRUE(html.contains("overlay_after_98rpm.png"));
  saveScreenshot(*window, "diagnosis_report_exported");
}

}  // namespace
}  // namespace powdertwin::gui
