// SPDX-License-Identifier: Apache-2.0
// The Compare view's drum page driven through the main window: a lab video and a simulation
// video opened into it show the deviations `powdertwin drum compare --json` prints for the same
// files, one slider moves both sides to the same frame, the overlay is the one `powdertwin drum
// overlay` writes, the chart holds both recordings; a twin launched from the page fills the
// simulation side while it runs, is cancelled, or completes into a video whose comparison is the
// CLI's; a file that is no video is refused naming it; the project file reopens the page.
#include <gtest/gtest.h>

#include <QChart>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QDoubleSpinBox>
#include <QTabWidget>
#include <QTableWidget>

#include <cmath>
#include <fstream>
#include <map>
#include <memory>

#include <opencv2/imgcodecs.hpp>

#include "GuiTestSupport.h"
#include "gui/app/BackgroundTask.h"
#include "gui/app/ChartPanel.h"
#include "gui/app/CompareView.h"
#include "gui/app/DrumComparePanel.h"
#include "gui/app/DrumFrameView.h"
#include "gui/app/DrumRecording.h"
#include "gui/app/InstrumentBox.h"
#include "gui/app/MainWindow.h"
#include "gui/app/Quantity.h"
#include "gui/app/ResultTable.h"
#include "gui/app/SimulationView.h"
#include "libanalysis/drum/FrameSource.h"

namespace powdertwin::gui {
namespace {

using testing::app;
using testing::findErrorDialog;
using testing::runCli;
using testing::saveScreenshot;
using testing::sourcePath;
using testing::waitUntil;

QString bundled(const char* name) { return sourcePath(QStringLiteral("data/drum/") + name); }

struct Window {
  std::unique_ptr<MainWindow> window{createMainWindow()};
  CompareView* view = nullptr;
  DrumComparePanel* drum = nullptr;
  Window() {
    window->resize(1400, 960);
    window->show();
    EXPECT_TRUE(window->showView("compare"));
    view = qobject_cast<CompareView*>(window->view("compare"));
    drum = view->drum();
  }
  bool idle(int timeoutMs = 60000) { return waitUntil([&] { return !window->task().isRunning(); }, timeoutMs); }
};

// The table's cell (1 experiment, 2 simulation, 3 deviation) of the row with this key.
double cell(const QTableWidget& table, const QString& key, int column) {
  for (int r = 0; r < table.rowCount(); ++r)
    if (table.item(r, 0)->data(kKeyRole).toString() == key) return table.item(r, column)->data(Qt::UserRole).toDouble();
  ADD_FAILURE() << "no row " << key.toStdString();
  return std::nan("");
}

double num(const nlohmann::json& j) { return j.is_null() ? std::nan("") : j.get<double>(); }

// Every number of the deviation table against `drum compare --json` of the same two files.
void expectTableIsTheCli(const QTableWidget& t, const nlohmann::json& j) {
  const auto& e = j.at("experiment");
  const auto& s = j.at("simulation");
  const auto same = [&](const char* key, int column, double expected) {
    const double got = cell(t, key, column);
    EXPECT_NEAR(got, expected, 1e-9 * std::max(1.0, std::abs(expected))) << key << " column " << column;
  };
  for (int axis : {0, 1}) {
    const QString k = axis == 0 ? "x" : "y";
    same(qPrintable("centroid_" + k), 1, num(j.at("experiment_centroid_px")[axis]));
    same(qPrintable("centroid_" + k), 2, num(j.at("simulation_centroid_px")[axis]));
    same(qPrintable("centroid_" + k), 3, num(j.at("centroid_deviation_percent")[axis]));
    same(qPrintable("centroid_shift_" + k), 1, num(e.at("centroid_r")[axis]));
    same(qPrintable("centroid_shift_" + k), 2, num(s.at("centroid_r")[axis]));
    same(qPrintable("centroid_shift_" + k), 3, num(j.at("centroid_shift_r")[axis]));
  }
  same("angle", 1, num(e.at("angle_deg")));
  same("angle", 2, num(s.at("angle_deg")));
  same("angle", 3, num(j.at("angle_difference_deg")));
  same("flowing_angle", 1, num(e.at("flowing_angle_deg")));
  same("flowing_angle", 2, num(s.at("flowing_angle_deg")));
  same("flowing_angle", 3, num(j.at("flowing_angle_difference_deg")));
  same("fill", 1, 100 * num(e.at("fill_fraction")));
  same("fill", 2, 100 * num(s.at("fill_fraction")));
  same("fill", 3, 100 * num(j.at("expansion_difference")));
  same("mismatch_area", 3, num(j.at("mismatch_area_px")));
  same("mismatch_fraction", 3, 100 * num(j.at("mismatch_fraction")));
  same("image_difference_mm2", 3, num(j.at("image_difference_mm2")));
}

nlohmann::json cliCompare(const QString& experiment, const QString& simulation, const QString& instrument = {}) {
  QStringList args{"drum", "compare", experiment, simulation, "--json"};
  if (!instrument.isEmpty()) args << "--instrument" << instrument;
  const auto cli = runCli(args);
  EXPECT_EQ(cli.exitCode, 0) << cli.err;
  return nlohmann::json::parse(cli.out);
}

// The series of the chart by name, with their point counts.
std::map<QString, qsizetype> seriesOf(ChartPanel& panel) {
  std::map<QString, qsizetype> out;
  if (!panel.chart()) return out;
  for (QAbstractSeries* s : panel.chart()->series())
    if (auto* line = qobject_cast<QLineSeries*>(s)) out[line->name()] = line->count();
  return out;
}

QImage decodedFrame(const QString& path, int index) {
  drum::FrameSource source(path.toStdString());
  cv::Mat gray;
  for (int i = 0; i <= index; ++i)
    if (!source.next(gray)) return {};
  return grayToImage(gray.data, gray.cols, gray.rows, gray.step);
}

TEST(CompareDrum, ShowsTheDeviationsOfTheCliAndReopensFromTheProject) {
  app();
  const QString lab = bundled("exp_44rpm.mp4"), sim = bundled("sim-lab_44rpm.mp4");
  Window w;
  // Videos opened while Compare is current go to its drum page, the first as the experiment.
  w.window->openPaths({lab, sim});
  ASSERT_TRUE(w.idle());
  ASSERT_EQ(findErrorDialog(), nullptr) << findErrorDialog()->informativeText().toStdString();
  EXPECT_EQ(w.view->findChild<QTabWidget*>("comparePages")->currentWidget(), w.drum);
  ASSERT_TRUE(w.drum->comparison().has_value());
  EXPECT_EQ(w.view->openFilesList(), QStringList({lab, sim}));
  EXPECT_EQ(w.view->findChild<QLabel*>("compareDrumExperiment")->text(), "exp_44rpm.mp4");
  EXPECT_EQ(w.view->findChild<QLabel*>("compareDrumSimulation")->text(), "sim-lab_44rpm.mp4");

  const nlohmann::json j = cliCompare(lab, sim);
  auto* table = w.view->findChild<QTableWidget*>("compareDrumDeviations");
  ASSERT_NE(table, nullptr);
  expectTableIsTheCli(*table, j);
  EXPECT_TRUE(w.view->findChild<QLabel*>("compareDrumSummary")->text().contains("Centroid deviation"));

  // One chart: centroid x, y and the angle of both, every analysed frame.
  const auto series = seriesOf(*w.drum->chart());
  for (const char* who : {"experiment", "simulation"}) {
    const auto& a = j.at(who);
    for (const char* what : {"centroid x", "centroid y", "dynamic angle"}) {
      const QString name = QString(who) + " " + what;
      ASSERT_TRUE(series.count(name)) << name.toStdString();
      EXPECT_EQ(series.at(name), a.at("frames").get<qsizetype>()) << name.toStdString();
    }
  }
  saveScreenshot(*w.window, "compare_view_drum");

  // The project keeps both files and the page; reopened, it shows the same comparison.
  testing::TestDir dir;
  const QString project = dir.filePath("drum.ptproj");
  ASSERT_TRUE(w.window->saveProjectAs(project));
  const QJsonObject state = w.view->saveState();
  EXPECT_EQ(state.value("page").toString(), "drum");
  EXPECT_EQ(state.value("drum").toObject().value("experiment").toString(), lab);
  EXPECT_EQ(state.value("drum").toObject().value("simulation").toString(), sim);
  Window reopened;
  reopened.window->openProject(project);
  ASSERT_TRUE(reopened.idle());
  ASSERT_EQ(findErrorDialog(), nullptr);
  EXPECT_EQ(reopened.view->openFilesList(), QStringList({lab, sim}));
  EXPECT_EQ(reopened.view->findChild<QTabWidget*>("comparePages")->currentWidget(), reopened.drum);
  ASSERT_TRUE(reopened.drum->comparison().has_value());
  expectTableIsTheCli(*reopened.view->findChild<QTableWidget*>("compareDrumDeviations"), j);
}

// A GranuDrum photograph opens as a video does: its analysis, the deviations and, with the
// GranuDrum chosen, the publishers' image difference inside r^2 < 0.6 R^2 as `drum compare
// --instrument granudrum` prints it; the overlay shows the two pictures that difference compared.
// (Another speed's photograph stands in for the simulation's residence picture.)
TEST(CompareDrum, AGranuDrumPhotographShowsTheImageDifferenceOfTheCli) {
  app();
  const QString photo = sourcePath("data/granudrum/gd_nature_45rpm_averaged.bmp");
  const QString other = sourcePath("data/granudrum/gd_nature_10rpm_averaged.bmp");
  Window w;
  auto* instrument = w.view->findChild<InstrumentBox*>("compareDrumInstrument");
  ASSERT_NE(instrument, nullptr);
  EXPECT_EQ(instrument->name(), "paper-drum");
  ASSERT_TRUE(instrument->setName("granudrum"));
  w.window->openPaths({photo, other});
  ASSERT_TRUE(w.idle());
  ASSERT_EQ(findErrorDialog(), nullptr) << findErrorDialog()->informativeText().toStdString();
  ASSERT_TRUE(w.drum->comparison().has_value());
  ASSERT_TRUE(w.drum->imageDifference().has_value());
  EXPECT_EQ(w.drum->experiment()->analysis.frames, 1);

  const nlohmann::json j = cliCompare(photo, other, "granudrum");
  ASSERT_EQ(j["instrument"], "granudrum");
  auto* table = w.view->findChild<QTableWidget*>("compareDrumDeviations");
  expectTableIsTheCli(*table, j);
  const double area = j["image_difference_mm2"].get<double>();
  EXPECT_GT(area, 0.0);
  EXPECT_NEAR(w.drum->imageDifference()->mmPerPx, j["image_difference"]["mm_per_px"].get<double>(), 1e-12);
  EXPECT_NEAR(w.drum->imageDifference()->maskAreaMm2, j["image_difference"]["mask_area_mm2"].get<double>(), 1e-9);
  const QString summary = w.view->findChild<QLabel*>("compareDrumSummary")->text();
  EXPECT_TRUE(summary.contains("image difference " + formatQuantity(j["image_difference_mm2"].get<double>(), "mm²", 1)))
      << summary.toStdString();

  // The overlay: the photograph's size, the mask's circle, the area in its caption.
  auto* overlay = w.view->findChild<DrumFrameView*>("compareDrumOverlay");
  ASSERT_FALSE(w.drum->overlayImage().isNull());
  EXPECT_EQ(w.drum->overlayImage().size(), QSize(w.drum->experiment()->analysis.imageSize.width,
                                                  w.drum->experiment()->analysis.imageSize.height));
  EXPECT_NEAR(overlay->overlay().drumRadius, std::sqrt(0.6) * j["experiment"]["drum"]["r"].get<double>(), 1e-9);
  EXPECT_TRUE(overlay->overlay().caption.contains(formatQuantity(area, "mm²", 1))) << overlay->overlay().caption.toStdString();
  // Two pictures have no time series: the chart shows each one's values as points, and says so.
  ChartPanel& chart = *w.drum->chart();
  ASSERT_TRUE(chart.hasChart());
  EXPECT_TRUE(chart.chart()->title().contains("single picture")) << chart.chart()->title().toStdString();
  int points = 0;
  for (QAbstractSeries* series : chart.chart()->series()) {
    auto* line = qobject_cast<QLineSeries*>(series);
    ASSERT_NE(line, nullptr);
    EXPECT_EQ(line->count(), 1) << line->name().toStdString();
    EXPECT_TRUE(line->pointsVisible()) << line->name().toStdString();
    points += line->count();
  }
  EXPECT_EQ(points, 6);
  saveScreenshot(*w.window, "compare_view_photograph");

  // The paper's drum compares over its whole drum with its own radius: another figure, the CLI's.
  ASSERT_TRUE(instrument->setName("paper-drum"));
  ASSERT_TRUE(w.drum->imageDifference().has_value());
  const nlohmann::json paper = cliCompare(photo, other);
  EXPECT_NEAR(cell(*table, "image_difference_mm2", 3), paper["image_difference_mm2"].get<double>(), 1e-9 * area);
  EXPECT_NE(paper["image_difference_mm2"].get<double>(), area);

  // The project keeps the instrument.
  testing::TestDir dir;
  ASSERT_TRUE(instrument->setName("granudrum"));
  const QString project = dir.filePath("photograph.ptproj");
  ASSERT_TRUE(w.window->saveProjectAs(project));
  Window reopened;
  reopened.window->openProject(project);
  ASSERT_TRUE(reopened.idle());
  ASSERT_EQ(findErrorDialog(), nullptr);
  EXPECT_EQ(reopened.view->findChild<InstrumentBox*>("compareDrumInstrument")->name(), "granudrum");
  expectTableIsTheCli(*reopened.view->findChild<QTableWidget*>("compareDrumDeviations"), j);
}

TEST(CompareDrum, OneSliderMovesBothSidesAndTheOverlayIsTheLibrarys) {
  app();
  const QString lab = bundled("exp_44rpm.mp4"), sim = bundled("sim_44rpm.mp4");
  Window w;
  w.window->openPaths({lab, sim});
  ASSERT_TRUE(w.idle());
  ASSERT_EQ(findErrorDialog(), nullptr);
  auto* slider = w.view->findChild<QSlider*>("compareDrumFrameSlider");
  ASSERT_NE(slider, nullptr);
  EXPECT_EQ(slider->maximum(), static_cast<int>(w.drum->experiment()->frames.size()) - 1);
  slider->setValue(17);
  EXPECT_EQ(w.drum->currentFrame(), 17);
  EXPECT_EQ(w.drum->simulationFrame(), 17) << "same rate, same count: the same frame";
  // Each side shows its own file's 18th frame as decoded independently here.
  auto* expView = w.view->findChild<DrumFrameView*>("compareDrumExperimentFrame");
  auto* simView = w.view->findChild<DrumFrameView*>("compareDrumSimulationFrame");
  EXPECT_EQ(expView->frame(), decodedFrame(lab, 17));
  EXPECT_EQ(simView->frame(), decodedFrame(sim, 17));
  EXPECT_NE(simView->frame(), decodedFrame(sim, 3));
  EXPECT_TRUE(expView->overlay().caption.contains("Frame 18")) << expView->overlay().caption.toStdString();
  EXPECT_TRUE(simView->overlay().caption.contains("Frame 18")) << simView->overlay().caption.toStdString();
  // The frame's overlay changes with the frame.
  const QImage at17 = w.drum->overlayImage();
  slider->setValue(40);
  EXPECT_EQ(w.drum->simulationFrame(), 40);
  EXPECT_NE(w.drum->overlayImage(), at17);

  // The time-averaged overlay is the very picture `powdertwin drum overlay` writes.
  w.view->findChild<QComboBox*>("compareDrumDisplay")->setCurrentIndex(1);
  testing::TestDir dir;
  const QString png = dir.filePath("overlay.png");
  const auto cli = runCli({"drum", "overlay", lab, sim, "-o", png});
  ASSERT_EQ(cli.exitCode, 0) << cli.err;
  const cv::Mat written = cv::imread(png.toStdString(), cv::IMREAD_COLOR);
  ASSERT_FALSE(written.empty());
  EXPECT_EQ(w.drum->overlayImage(), matToImage(written));
  EXPECT_EQ(w.view->findChild<DrumFrameView*>("compareDrumOverlay")->frame(), matToImage(written));
  saveScreenshot(*w.window, "compare_view_drum_average");
}

TEST(CompareDrum, RecordingsOfDifferentLengthArePairedByTime) {
  app();
  // 41 frames of a 448 px camera against 51 of a 400 px one, both at 25 fps.
  const QString lab = bundled("lab-c_44rpm.mp4"), sim = bundled("sim-lab_44rpm.mp4");
  Window w;
  w.window->openPaths({lab, sim});
  ASSERT_TRUE(w.idle());
  ASSERT_EQ(findErrorDialog(), nullptr);
  const int labFrames = static_cast<int>(w.drum->experiment()->frames.size());
  const int simFrames = static_cast<int>(w.drum->simulation()->frames.size());
  ASSERT_NE(labFrames, simFrames);
  auto* slider = w.view->findChild<QSlider*>("compareDrumFrameSlider");
  EXPECT_EQ(slider->maximum(), labFrames - 1);
  slider->setValue(labFrames - 1);
  EXPECT_EQ(w.drum->simulationFrame(), labFrames - 1);
  const QString note = w.view->findChild<QLabel*>("compareDrumSummary")->text();
  EXPECT_TRUE(note.contains("by time")) << note.toStdString();
  EXPECT_TRUE(note.contains(QString::number(labFrames)) && note.contains(QString::number(simFrames))) << note.toStdString();
  // The other camera's bed is warped onto the lab's drum: the overlay has the lab's size.
  EXPECT_EQ(w.drum->overlayImage().size(), w.view->findChild<DrumFrameView*>("compareDrumExperimentFrame")->frame().size());
  expectTableIsTheCli(*w.view->findChild<QTableWidget*>("compareDrumDeviations"), cliCompare(lab, sim));
}

void setField(SimulationView& view, const char* key, double value) {
  auto* box = view.findChild<QDoubleSpinBox*>(QStringLiteral("sim_") + key);
  ASSERT_NE(box, nullptr) << key;
  box->setValue(value);
}

// The Simulation tab set to a small drum (8 mm long, 1,312 particles) on one thread.
void smallTwin(MainWindow& window, double seconds) {
  auto* sim = qobject_cast<SimulationView*>(window.view("simulation"));
  ASSERT_NE(sim, nullptr);
  setField(*sim, "length", 8.0);        // mm
  setField(*sim, "settle_time", 0.02);  // s
  setField(*sim, "seconds", seconds);
  setField(*sim, "rpm", 10.0);          // the twin must take the lab video's instead
  sim->findChild<QSpinBox*>("sim_threads")->setValue(1);
}

TEST(CompareDrum, ALaunchedTwinFillsInLiveAndStopsWhenCancelled) {
  app();
  const QString lab = bundled("lab-c_44rpm.mp4");
  Window w;
  smallTwin(*w.window, 5.0);  // far longer than the test waits
  ASSERT_TRUE(w.window->showView("compare"));
  w.window->openPaths({lab});
  ASSERT_TRUE(w.idle());
  ASSERT_NE(w.drum->experiment(), nullptr);
  EXPECT_TRUE(w.view->findChild<QPushButton*>("compareDrumRunTwin")->isEnabled());
  EXPECT_DOUBLE_EQ(w.drum->twinSettings().conditions.rpm, 44.0) << "the lab video's rpm";
  EXPECT_DOUBLE_EQ(w.drum->twinSettings().conditions.length, 0.008) << "the Simulation tab's drum";

  testing::TestDir dir;
  const QString video = dir.filePath("twin_44rpm.mp4");
  w.drum->runTwin(video);
  EXPECT_TRUE(w.drum->twinRunning());
  EXPECT_FALSE(w.view->findChild<QPushButton*>("compareDrumRunTwin")->isEnabled());
  // Frames arrive while it runs: the simulation side, the chart and the overlay fill in.
  ASSERT_TRUE(waitUntil([&] { return w.drum->simulation() && w.drum->simulation()->frames.size() >= 3; }, 60000));
  EXPECT_TRUE(w.drum->twinRunning());
  EXPECT_FALSE(w.drum->comparison().has_value()) << "the table waits for the whole video";
  const QImage live = w.view->findChild<DrumFrameView*>("compareDrumSimulationFrame")->frame();
  EXPECT_EQ(live.size(), QSize(w.drum->experiment()->analysis.imageSize.width, w.drum->experiment()->analysis.imageSize.height))
      << "the camera is matched to the lab video";
  EXPECT_FALSE(w.drum->overlayImage().isNull());
  const auto series = seriesOf(*w.drum->chart());
  ASSERT_TRUE(series.count("simulation centroid x"));
  EXPECT_GE(series.at("simulation centroid x"), 3);
  EXPECT_GT(series.at("experiment centroid x"), 3);
  EXPECT_TRUE(w.view->findChild<QLabel*>("compareDrumSimulation")->text().contains("running"));
  saveScreenshot(*w.window, "compare_view_drum_twin_running");

  w.window->findChild<QPushButton*>("cancelButton")->click();
  ASSERT_TRUE(w.idle(5000)) << "the twin did not stop";
  EXPECT_FALSE(w.drum->twinRunning());
  EXPECT_EQ(w.drum->simulation(), nullptr) << "a cancelled run keeps nothing";
  EXPECT_FALSE(QFile::exists(video)) << "no half video";
  EXPECT_EQ(findErrorDialog(), nullptr);
  EXPECT_TRUE(w.view->findChild<QPushButton*>("compareDrumRunTwin")->isEnabled());
}

TEST(CompareDrum, ACompletedTwinRunIsComparedAsTheCliComparesItsVideo) {
  app();
  const QString lab = bundled("lab-c_44rpm.mp4");
  Window w;
  smallTwin(*w.window, 0.3);  // 8 frames at 25 fps
  ASSERT_TRUE(w.window->showView("compare"));
  w.window->openPaths({lab});
  ASSERT_TRUE(w.idle());
  testing::TestDir dir;
  const QString video = dir.filePath("twin_44rpm.mp4");
  w.view->findChild<QTabWidget*>("comparePages")->setCurrentWidget(w.drum);
  w.drum->runTwin(video);
  ASSERT_TRUE(w.idle(120000));
  ASSERT_EQ(findErrorDialog(), nullptr) << findErrorDialog()->informativeText().toStdString();
  EXPECT_FALSE(w.drum->twinRunning());
  ASSERT_TRUE(QFile::exists(video));
  ASSERT_TRUE(w.drum->comparison().has_value());
  EXPECT_EQ(w.view->openFilesList(), QStringList({lab, video}));
  const nlohmann::json j = cliCompare(lab, video);
  expectTableIsTheCli(*w.view->findChild<QTableWidget*>("compareDrumDeviations"), j);
  // Seen as the lab camera sees it: the drum circle the analysis finds in the twin's video is the lab's.
  const auto& e = j.at("experiment").at("drum");
  const auto& s = j.at("simulation").at("drum");
  EXPECT_NEAR(s.at("cx").get<double>(), e.at("cx").get<double>(), 1.5);
  EXPECT_NEAR(s.at("cy").get<double>(), e.at("cy").get<double>(), 1.5);
  EXPECT_NEAR(s.at("r").get<double>(), e.at("r").get<double>(), 1.5);
  EXPECT_EQ(j.at("simulation").at("frames").get<int>(), 8);
  saveScreenshot(*w.window, "compare_view_drum_twin_done");
}

TEST(CompareDrum, AFileThatIsNotAVideoGivesAnErrorNamingIt) {
  app();
  testing::TestDir dir;
  const QString broken = dir.filePath("broken_44rpm.mp4");
  std::ofstream(broken.toStdString()) << "this is not a video\n";
  Window w;
  w.window->openPaths({broken});
  ASSERT_TRUE(waitUntil([&] { return findErrorDialog() != nullptr; }, 10000));
  const QString text = findErrorDialog()->text() + " " + findErrorDialog()->informativeText();
  EXPECT_TRUE(text.contains("broken_44rpm.mp4")) << text.toStdString();
  findErrorDialog()->close();
  EXPECT_EQ(w.drum->experiment(), nullptr);
  EXPECT_FALSE(w.drum->comparison().has_value());
}

}  // namespace
}  // namespace powdertwin::gui
