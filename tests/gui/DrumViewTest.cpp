// SPDX-License-Identifier: Apache-2.0
// The Drum view driven through the real widgets: a drum video opened through the main window
// shows the numbers `powdertwin drum analyze --json` prints for the same file, the frame with
// its overlays, the scrubber, the time-averaged image and charts; a file that is not a video
// gives an error dialog naming it.
#include <gtest/gtest.h>

#include <QChart>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineSeries>
#include <QSlider>
#include <QTabWidget>

#include <cmath>
#include <memory>
#include <vector>

#include <opencv2/videoio.hpp>

#include "GuiTestSupport.h"
#include "gui/app/BackgroundTask.h"
#include "gui/app/ChartPanel.h"
#include "gui/app/DrumFrameView.h"
#include "gui/app/DrumView.h"
#include "gui/app/InstrumentBox.h"
#include "gui/app/MainWindow.h"
#include "gui/app/Quantity.h"
#include "gui/app/ResultTable.h"
#include "libanalysis/drum/DrumCamera.h"

namespace powdertwin::gui {
namespace {

using testing::app;
using testing::findErrorDialog;
using testing::runCli;
using testing::saveScreenshot;
using testing::waitUntil;

// A bundled drum video when there is one, else a short synthetic one written next to the test.
QString drumVideo(const testing::TestDir& dir) {
  QDir bundled(testing::sourcePath("data/drum"));
  const QStringList videos = bundled.entryList({"*.mp4", "*.avi", "*.mkv", "*.mov"}, QDir::Files, QDir::Name);
  // The 44 rpm recording matches the speed the test sets; any other bundled one will do.
  if (videos.contains("exp_44rpm.mp4")) return bundled.filePath("exp_44rpm.mp4");
  if (!videos.isEmpty()) return bundled.filePath(videos.front());
  // A bed at 30° rising to the left, turning slowly: particles on a hexagonal grid below the line.
  const QString path = dir.filePath("synthetic_drum.avi");
  drum::DrumCamera camera;
  camera.noiseSigma = 3.0;
  cv::VideoWriter writer(path.toStdString(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, camera.image, false);
  for (int frame = 0; frame < 12; ++frame) {
    const double angle = (28.0 + 0.4 * frame) * M_PI / 180.0;
    std::vector<drum::DrumParticle> particles;
    const double r = 0.0009, R = camera.drumRadiusM;
    for (double z = -R; z < R; z += r * std::sqrt(3.0)) {
      const int rowIndex = static_cast<int>(std::lround((z + R) / (r * std::sqrt(3.0))));
      for (double x = -R + (rowIndex % 2) * r; x < R; x += 2 * r) {
        if (x * x + z * z < (R - r) * (R - r) && z < -std::tan(angle) * x) particles.push_back({x, 0.0, z, r});
      }
    }
    writer.write(drum::renderDrumFrame(particles, camera, frame));
  }
  writer.release();
  return path;
}

nlohmann::json cliAnalysis(const QString& video) {
  const testing::CliResult cli = runCli({"drum", "analyze", video, "--rpm", "44", "--radius-mm", "27", "--json"});
  EXPECT_EQ(cli.exitCode, 0) << cli.err;
  return nlohmann::json::parse(cli.out);
}

TEST(DrumView, ShowsTheNumbersOfTheCliForTheSameVideo) {
  app();
  testing::TestDir dir;
  const QString video = drumVideo(dir);
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->resize(1400, 860);
  window->show();
  auto* view = qobject_cast<DrumView*>(window->view("drum"));
  ASSERT_NE(view, nullptr);
  view->findChild<QDoubleSpinBox*>("drumRpm")->setValue(44);
  view->findChild<QDoubleSpinBox*>("drumRadiusMm")->setValue(27);
  window->openPaths({video});
  ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }));
  ASSERT_EQ(findErrorDialog(), nullptr) << findErrorDialog()->informativeText().toStdString();
  ASSERT_EQ(view->recordingCount(), 1);
  EXPECT_EQ(window->findChild<QTabWidget*>("viewTabs")->currentWidget(), view);
  saveScreenshot(*window, "drum_view_frame");

  const nlohmann::json cli = cliAnalysis(video);
  auto* results = view->findChild<ResultTable*>("drumResults");
  ASSERT_NE(results, nullptr);
  // What the table shows is the CLI's number, rounded and formatted with its unit.
  EXPECT_EQ(results->text("frames"), formatQuantity(cli["frames"].get<double>(), "", 0));
  EXPECT_EQ(results->text("skipped_frames"), formatQuantity(cli["skipped_frames"].get<double>(), "", 0));
  EXPECT_EQ(results->text("drum.cx"), formatQuantity(cli["drum"]["cx"].get<double>(), "px", 1));
  EXPECT_EQ(results->text("drum.cy"), formatQuantity(cli["drum"]["cy"].get<double>(), "px", 1));
  EXPECT_EQ(results->text("drum.r"), formatQuantity(cli["drum"]["r"].get<double>(), "px", 1));
  EXPECT_EQ(results->text("centroid_px.x"), formatQuantity(cli["centroid_px"][0].get<double>(), "px", 2));
  EXPECT_EQ(results->text("centroid_px.y"), formatQuantity(cli["centroid_px"][1].get<double>(), "px", 2));
  EXPECT_EQ(results->text("angle_deg"), formatQuantity(cli["angle_deg"].get<double>(), "°", 2));
  EXPECT_EQ(results->text("flowing_angle_deg"), formatQuantity(cli["flowing_angle_deg"].get<double>(), "°", 2));
  EXPECT_EQ(results->text("fill_fraction"), formatQuantity(cli["fill_fraction"].get<double>() * 100, "%", 2));
  EXPECT_EQ(results->text("bed_area_px"), formatQuantity(cli["bed_area_px"].get<double>(), "px²", 0));
  if (cli.contains("froude")) {
    EXPECT_NEAR(results->value("froude"), cli["froude"].get<double>(), 1e-12);
  }

  // The frame view shows the current frame with the detected drum, bed and surface.
  auto* frame = view->findChild<DrumFrameView*>("drumFrame");
  ASSERT_FALSE(frame->frame().isNull());
  EXPECT_TRUE(frame->overlay().hasDrum);
  EXPECT_NEAR(frame->overlay().drumRadius, cli["drum"]["r"].get<double>(), 1e-9);
  EXPECT_FALSE(frame->overlay().bedMask.isNull());
  EXPECT_GT(frame->overlay().surface.size(), 10);
  EXPECT_TRUE(frame->overlay().centroid.has_value());

  // The scrubber moves through the frames; the last frame is reachable.
  auto* slider = view->findChild<QSlider*>("drumFrameSlider");
  ASSERT_GT(slider->maximum(), 0);
  slider->setValue(slider->maximum());
  EXPECT_EQ(view->currentFrame(), slider->maximum());
  EXPECT_TRUE(frame->overlay().caption.contains(QString::number(slider->maximum() + 1)));

  view->setShowAverage(true);
  EXPECT_FALSE(frame->frame().isNull());
  EXPECT_TRUE(frame->overlay().caption.startsWith("Time average"));
  ASSERT_TRUE(frame->overlay().centroid.has_value());
  EXPECT_NEAR(frame->overlay().centroid->x(), cli["centroid_px"][0].get<double>(), 1e-9);
  saveScreenshot(*window, "drum_view_average");

  // Every plot exports as PNG and SVG and every table as CSV.
  testing::TestDir out;
  const QStringList written = window->exportCurrentView(out.path());
  EXPECT_EQ(written.size(), 2 * 2 + 2);
  for (const QString& f : written) EXPECT_GT(QFileInfo(f).size(), 100) << f.toStdString();
}

// A GranuDrum photograph (one time-averaged picture, data/granudrum): the speed its name gives, as
// the CLI reads it; no frame rate and no time series, said as such; each chart shows its one value.
TEST(DrumView, APhotographShowsTheSpeedOfItsNameAndItsOneValue) {
  app();
  const QString photo = testing::sourcePath("data/granudrum/gd_nature_45rpm_averaged.bmp");
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();  // the default size
  auto* view = qobject_cast<DrumView*>(window->view("drum"));
  ASSERT_NE(view, nullptr);
  auto* rpm = view->findChild<QDoubleSpinBox*>("drumRpm");
  ASSERT_EQ(rpm->value(), 0.0) << "the speed starts unknown";
  window->openPaths({photo});
  ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }));
  ASSERT_EQ(findErrorDialog(), nullptr) << findErrorDialog()->informativeText().toStdString();
  ASSERT_EQ(view->recordingCount(), 1);

  const testing::CliResult cli = runCli({"drum", "analyze", photo, "--json"});
  ASSERT_EQ(cli.exitCode, 0) << cli.err;
  const nlohmann::json j = nlohmann::json::parse(cli.out);
  ASSERT_TRUE(j.contains("rpm"));
  EXPECT_EQ(j["rpm"].get<double>(), 45.0);
  EXPECT_EQ(rpm->value(), 45.0);
  EXPECT_NE(rpm->text(), rpm->specialValueText());
  auto* results = view->findChild<ResultTable*>("drumResults");
  EXPECT_EQ(results->text("rpm"), formatQuantity(45.0, "rpm", 1));
  EXPECT_EQ(results->text("frames"), formatQuantity(1, "", 0));
  EXPECT_EQ(results->text("fps"), "none: a single picture");

  // Each chart: its one point, marked, and a title that says a picture has no time series.
  for (ChartPanel* panel : view->charts()) {
    ASSERT_TRUE(panel->hasChart()) << panel->name().toStdString();
    QChart* chart = panel->chart();
    EXPECT_TRUE(chart->title().contains("single picture")) << chart->title().toStdString();
    int points = 0;
    for (QAbstractSeries* s : chart->series()) {
      auto* line = qobject_cast<QLineSeries*>(s);
      ASSERT_NE(line, nullptr);
      EXPECT_EQ(line->count(), 1) << line->name().toStdString();
      EXPECT_TRUE(line->pointsVisible()) << line->name().toStdString();
      points += line->count();
    }
    EXPECT_GE(points, 2) << panel->name().toStdString();
  }
  saveScreenshot(*window, "drum_view_photograph");
}

// The instrument chosen beside the recording gives the millimetre figures, as `drum analyze
// --instrument` does (the GranuDrum's 42 mm, not the paper drum's 27 mm); a project keeps the
// choice, and one saved before there was a choice opens with the paper's drum.
TEST(DrumView, TheInstrumentGivesTheMillimetresAndTheProjectKeepsIt) {
  app();
  testing::TestDir dir;
  const QString photo = testing::sourcePath("data/granudrum/gd_nature_45rpm_averaged.bmp");
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  auto* view = qobject_cast<DrumView*>(window->view("drum"));
  ASSERT_NE(view, nullptr);
  auto* instrument = view->findChild<InstrumentBox*>("drumInstrument");
  auto* radius = view->findChild<QDoubleSpinBox*>("drumRadiusMm");
  ASSERT_NE(instrument, nullptr);
  EXPECT_EQ(instrument->name(), "paper-drum");
  EXPECT_EQ(radius->value(), 27.0);
  ASSERT_TRUE(instrument->setName("granudrum"));
  EXPECT_EQ(radius->value(), 42.0);
  window->openPaths({photo});
  ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }));
  ASSERT_EQ(findErrorDialog(), nullptr) << findErrorDialog()->informativeText().toStdString();
  ASSERT_EQ(view->recordingCount(), 1);

  const testing::CliResult cli = runCli({"drum", "analyze", photo, "--instrument", "granudrum", "--json"});
  ASSERT_EQ(cli.exitCode, 0) << cli.err;
  const nlohmann::json j = nlohmann::json::parse(cli.out);
  ASSERT_EQ(j["radius_mm"].get<double>(), 42.0);
  auto* results = view->findChild<ResultTable*>("drumResults");
  const auto expectMillimetres = [&](const char* what) {
    SCOPED_TRACE(what);
    for (int axis = 0; axis < 2; ++axis) {
      const QString key = axis == 0 ? "centroid_mm.x" : "centroid_mm.y";
      const double mm = j["centroid_mm"][axis].get<double>();
      EXPECT_NEAR(results->value(key), mm, 1e-9 * std::abs(mm)) << key.toStdString();
      EXPECT_EQ(results->text(key), formatQuantity(mm, "mm", 2)) << key.toStdString();
    }
    EXPECT_NEAR(results->value("froude"), j["froude"].get<double>(), 1e-12);
  };
  expectMillimetres("granudrum chosen before opening");

  // Back to the paper's drum: the recording is analysed again with its 27 mm.
  ASSERT_TRUE(instrument->setName("paper-drum"));
  ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }));
  const double paperX = results->value("centroid_mm.x");
  EXPECT_NEAR(paperX, j["centroid_mm"][0].get<double>() * 27.0 / 42.0, 1e-9 * std::abs(paperX));
  ASSERT_TRUE(instrument->setName("granudrum"));
  ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }));
  expectMillimetres("granudrum chosen with the photograph open");

  // The project keeps the choice.
  const QString project = dir.filePath("granudrum.ptproj");
  ASSERT_TRUE(window->saveProjectAs(project));
  std::unique_ptr<MainWindow> again(createMainWindow());
  again->openProject(project);
  ASSERT_TRUE(waitUntil([&] { return !again->task().isRunning(); }));
  ASSERT_EQ(findErrorDialog(), nullptr) << findErrorDialog()->informativeText().toStdString();
  auto* reopened = qobject_cast<DrumView*>(again->view("drum"));
  EXPECT_EQ(reopened->findChild<InstrumentBox*>("drumInstrument")->name(), "granudrum");
  ASSERT_EQ(reopened->recordingCount(), 1);
  results = reopened->findChild<ResultTable*>("drumResults");
  expectMillimetres("reopened");

  // A project written before the instrument was kept: the paper's drum.
  QFile file(project);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  QJsonObject root = QJsonDocument::fromJson(file.readAll()).object();
  file.close();
  QJsonObject views = root["views"].toObject(), drumState = views["drum"].toObject();
  QJsonObject settings = drumState["settings"].toObject();
  ASSERT_TRUE(settings.contains("instrument"));
  settings.remove("instrument");
  settings.remove("radius_mm");
  drumState["settings"] = settings;
  views["drum"] = drumState;
  root["views"] = views;
  const QString old = dir.filePath("old.ptproj");
  QFile out(old);
  ASSERT_TRUE(out.open(QIODevice::WriteOnly));
  out.write(QJsonDocument(root).toJson());
  out.close();
  std::unique_ptr<MainWindow> third(createMainWindow());
  third->openProject(old);
  ASSERT_TRUE(waitUntil([&] { return !third->task().isRunning(); }));
  ASSERT_EQ(findErrorDialog(), nullptr) << findErrorDialog()->informativeText().toStdString();
  auto* oldView = qobject_cast<DrumView*>(third->view("drum"));
  EXPECT_EQ(oldView->findChild<InstrumentBox*>("drumInstrument")->name(), "paper-drum");
  EXPECT_EQ(oldView->findChild<QDoubleSpinBox*>("drumRadiusMm")->value(), 27.0);
  ASSERT_EQ(oldView->recordingCount(), 1);
  EXPECT_NEAR(oldView->findChild<ResultTable*>("drumResults")->value("centroid_mm.x"), paperX, 1e-9 * std::abs(paperX));
}

TEST(DrumView, AFileThatIsNotAVideoGivesAnErrorNamingIt) {
  app();
  testing::TestDir dir;
  const QString path = dir.filePath("not_a_video.mp4");
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write("this is a text file, not footage\n");
  f.close();
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  window->openPaths({path});
  ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }));
  QMessageBox* box = findErrorDialog();
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->text().contains("not_a_video.mp4")) << box->text().toStdString();
  EXPECT_FALSE(box->informativeText().isEmpty());
  saveScreenshot(*box, "drum_error_dialog");
  box->close();
  EXPECT_EQ(qobject_cast<DrumView*>(window->view("drum"))->recordingCount(), 0);
}

}  // namespace
}  // namespace powdertwin::gui
