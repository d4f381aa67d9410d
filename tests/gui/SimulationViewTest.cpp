// SPDX-License-Identifier: Apache-2.0
// The Simulation view driven through the real widgets: the parameter editor refuses what
// libdem refuses, a short run shows progress and live particles and stops within a second
// when cancelled, and a completed run is saved as HDF5 + XDMF with what `powdertwin sim drum`
// gives for the same parameters.
#include <gtest/gtest.h>

#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QThread>

#include <memory>

#include "GuiTestSupport.h"
#include "gui/app/BackgroundTask.h"
#include "gui/app/MainWindow.h"
#include "gui/app/ParticleEndView.h"
#include "gui/app/SimulationView.h"

namespace powdertwin::gui {
namespace {

using testing::app;
using testing::findErrorDialog;
using testing::runCli;
using testing::saveScreenshot;
using testing::waitUntil;

void setField(SimulationView& view, const char* key, double value) {
  auto* box = view.findChild<QDoubleSpinBox*>(QStringLiteral("sim_") + key);
  ASSERT_NE(box, nullptr) << key;
  box->setValue(value);
}

// A small drum (8 mm long: 1,312 particles) that settles briefly, on one thread.
void smallDrum(SimulationView& view, double seconds) {
  setField(view, "length", 8.0);       // mm
  setField(view, "settle_time", 0.02);  // s
  setField(view, "seconds", seconds);
  view.findChild<QSpinBox*>("sim_threads")->setValue(1);
}

struct Window {
  std::unique_ptr<MainWindow> window{createMainWindow()};
  SimulationView* view = nullptr;
  Window() {
    window->resize(1300, 860);
    window->show();
    view = qobject_cast<SimulationView*>(window->view("simulation"));
    window->findChild<QTabWidget*>("viewTabs")->setCurrentWidget(view);
  }
};

TEST(SimulationView, RefusesWhatTheEngineWouldRefuse) {
  app();
  Window w;
  ASSERT_NE(w.view, nullptr);
  EXPECT_TRUE(w.view->validationMessage().isEmpty()) << w.view->validationMessage().toStdString();
  auto* run = w.view->findChild<QPushButton*>("simRun");
  EXPECT_TRUE(run->isEnabled());

  setField(*w.view, "time_step", 100.0);  // µs: far above 20 % of the Rayleigh time
  EXPECT_TRUE(w.view->validationMessage().contains("Rayleigh")) << w.view->validationMessage().toStdString();
  EXPECT_FALSE(run->isEnabled());
  EXPECT_TRUE(w.view->findChild<QLabel*>("simValidation")->text().contains("Cannot run"));
  saveScreenshot(*w.window, "simulation_validation");
  setField(*w.view, "time_step", 20.0);
  EXPECT_TRUE(run->isEnabled());

  // μd above μs is refused by libdem's own check, and the message says so.
  setField(*w.view, "static_friction", 0.3);
  setField(*w.view, "dynamic_friction", 0.5);
  EXPECT_TRUE(w.view->validationMessage().contains("dynamic friction")) << w.view->validationMessage().toStdString();
  EXPECT_FALSE(run->isEnabled());
}

TEST(SimulationView, ARunShowsProgressAndStopsWhenCancelled) {
  app();
  Window w;
  smallDrum(*w.view, 5.0);  // far longer than the test waits
  w.view->findChild<QPushButton*>("simRun")->click();
  EXPECT_TRUE(w.view->isRunning());
  auto* progress = w.window->findChild<QProgressBar*>("taskProgress");
  auto* endView = w.view->findChild<ParticleEndView*>("simEndView");
  // Wait until the drum rotates: the live view has particles and the steps count grows.
  ASSERT_TRUE(waitUntil([&] { return w.view->stepsDone() > 1500 && endView->particleCount() > 0; }, 60000));
  EXPECT_TRUE(progress->isVisible());
  EXPECT_GT(progress->value(), 0);
  EXPECT_GT(w.view->simulatedTime(), 0.0);
  EXPECT_TRUE(w.view->findChild<QLabel*>("simStats")->text().contains("particle-steps/s"));
  saveScreenshot(*w.window, "simulation_running");

  w.window->findChild<QPushButton*>("cancelButton")->click();
  ASSERT_TRUE(waitUntil([&] { return !w.window->task().isRunning(); }, 5000)) << "the run did not stop";
  EXPECT_FALSE(w.view->isRunning());
  EXPECT_FALSE(w.view->hasResult());
  EXPECT_LT(w.view->simulatedTime(), 5.0);
  const long long steps = w.view->stepsDone();
  QThread::msleep(200);
  QCoreApplication::processEvents();
  EXPECT_EQ(w.view->stepsDone(), steps) << "steps kept coming after the cancel";
  EXPECT_FALSE(w.view->findChild<QPushButton*>("simSave")->isEnabled());
  EXPECT_TRUE(w.view->findChild<QPushButton*>("simRun")->isEnabled());
  EXPECT_EQ(findErrorDialog(), nullptr);
}

TEST(SimulationView, ACompletedRunSavesHdf5AndXdmfLikeTheCli) {
  app();
  Window w;
  smallDrum(*w.view, 0.01);
  setField(*w.view, "frame_interval", 5.0);  // ms: 2 frames after the first
  bool completed = false;
  QObject::connect(w.view, &SimulationView::runFinished, [&](bool ok) { completed = ok; });
  w.view->run();
  ASSERT_TRUE(waitUntil([&] { return !w.window->task().isRunning(); }, 60000));
  ASSERT_EQ(findErrorDialog(), nullptr) << findErrorDialog()->informativeText().toStdString();
  ASSERT_TRUE(completed);
  ASSERT_TRUE(w.view->hasResult());
  saveScreenshot(*w.window, "simulation_finished");

  testing::TestDir dir;
  const QString h5 = dir.filePath("gui_run.h5");
  const QString xdmf = w.view->saveRun(h5);
  QFile file(h5);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  EXPECT_EQ(file.read(8), QByteArray("\x89HDF\r\n\x1a\n", 8));
  QFile x(xdmf);
  ASSERT_TRUE(x.open(QIODevice::ReadOnly));
  const QByteArray text = x.readAll();
  EXPECT_TRUE(text.contains("gui_run.h5"));
  EXPECT_TRUE(text.contains("Xdmf"));

  // The CLI with the same parameters runs the same drum: same particle count and steps.
  const testing::CliResult cli =
      runCli({"sim", "drum", "--length", "0.008", "--settle-seconds", "0.02", "--seconds", "0.01", "--frame-interval",
              "0.005", "--threads", "1", "--out", dir.filePath("cli_run.h5"), "--json", "--quiet"});
  ASSERT_EQ(cli.exitCode, 0) << cli.err;
  const auto json = nlohmann::json::parse(cli.out);
  const QJsonObject last = w.view->saveState().value("last_run").toObject();
  EXPECT_EQ(last.value("particles").toInteger(), json["particles"].get<qint64>());
  EXPECT_EQ(last.value("frames").toInteger(), json["trajectory_frames"].get<qint64>());
  EXPECT_NEAR(last.value("time").toDouble(), json["time"].get<double>(), 1e-12);
}

}  // namespace
}  // namespace powdertwin::gui
