// SPDX-License-Identifier: Apache-2.0
// The Calibration tab's form driven through its widgets: a small calibration put together from a
// drum video (its rpm from the file name), the Parameters tab's set and one free parameter with
// typed bounds, run, and compared with `powdertwin calibrate --json` on the config the tab wrote;
// a bound typed wrong shows the library's own message and keeps Run disabled; a config opened
// fills the form and the form writes it back as the same calibration. Then the project: a
// calibration and a diagnosis open, saved, reopened as they were, and a result folder deleted
// since is named while the rest opens.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>

#include <fstream>
#include <memory>

#include "DiagnosisSample.h"
#include "GuiTestSupport.h"
#include "gui/app/BackgroundTask.h"
#include "gui/app/CalibrationForm.h"
#include "gui/app/CalibrationView.h"
#include "gui/app/DiagnosisView.h"
#include "gui/app/InstrumentBox.h"
#include "gui/app/MainWindow.h"
#include "gui/app/ParameterSetView.h"
#include "gui/app/Quantity.h"
#include "gui/app/SimulationView.h"
#include "libanalysis/calibration/CalibrationConfig.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/common/JsonFields.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libanalysis/twin/DrumTwin.h"
#include "tests/tools/SmallDrumConfig.h"

namespace powdertwin::gui {
namespace {

using nlohmann::json;
using testing::app;
using testing::findErrorDialog;
using testing::runCli;
using testing::saveScreenshot;
using testing::sourcePath;
using testing::waitUntil;
using testing::writeDiagnosisFolder;

const QString kVideo = sourcePath("data/drum/lab-c_44rpm.mp4");

template <class W>
W* child(QWidget* parent, const char* name) {
  W* w = parent->findChild<W*>(name);
  EXPECT_NE(w, nullptr) << name;
  return w;
}

void typeInto(QLineEdit* edit, const QString& text) {
  edit->selectAll();
  QTest::keyClick(edit, Qt::Key_Backspace);
  QTest::keyClicks(edit, text);
}

// The free-parameter row's widgets.
struct FreeRow {
  QComboBox* name;
  QLineEdit *lower, *upper;
};
FreeRow freeRow(QWidget* form, int row) {
  auto* table = form->findChild<QTableWidget*>("calibrationFree");
  return {qobject_cast<QComboBox*>(table->cellWidget(row, 0)), qobject_cast<QLineEdit*>(table->cellWidget(row, 1)),
          qobject_cast<QLineEdit*>(table->cellWidget(row, 2))};
}

// The library's message for a config file with these bounds (what `calibrate` would say).
std::string libraryMessage(const QString& dir, double lower, double upper) {
  const std::string file = QDir(dir).filePath("bad.json").toStdString();
  std::ofstream(file) << json{{"drum", {{"videos", {{{"file", kVideo.toStdString()}, {"rpm", 44}}}}}},
                              {"free", {{"rolling_friction", {lower, upper}}}}}
                             .dump();
  try {
    calibration::readCalibrationConfig(file, true);
  } catch (const InputError& e) {
    return e.problem();
  }
  return "(the config read)";
}

// One small calibration built in the form and run, shared by the tests that need its result.
struct FormRun {
  testing::TestDir dir;
  QString out, config;
  json result;
  int trials = 0;
};

const FormRun& formRun() {
  static const std::unique_ptr<FormRun> run = [] {
    auto r = std::make_unique<FormRun>();
    // The small drum of the CLI tests as the start set's drum section (the form shows no scene).
    twin::DrumConditions small;
    small.radius = 0.012;
    small.length = 0.004;
    small.fill = 0.4;
    small.settleTime = 0.1;
    params::ParameterSet start = twin::withDrumConditions(params::plainModel(), small);
    start.name = "small drum";
    const QString startFile = r->dir.filePath("start_small.json");
    params::writeParameterSet(startFile.toStdString(), start);

    std::unique_ptr<MainWindow> window(createMainWindow());
    window->resize(1400, 900);
    window->show();
    window->openPaths({startFile});  // into the Parameters tab
    waitUntil([&] { return !window->task().isRunning(); });
    window->showView("calibration");
    auto* view = qobject_cast<CalibrationView*>(window->view("calibration"));
    CalibrationForm* form = view->form();

    form->addVideos({kVideo});  // what "Add videos…" hands over
    child<QPushButton>(form, "calibrationStartFromParameters")->click();
    child<QPushButton>(form, "calibrationAddFree")->click();
    const FreeRow row = freeRow(form, 0);
    row.name->setCurrentText("rolling_friction");
    typeInto(row.lower, "0");
    typeInto(row.upper, "0.3");
    child<QSpinBox>(form, "calibrationBudget")->setValue(3);  // the design alone: 2n + 1
    child<QSpinBox>(form, "calibrationParallel")->setValue(1);
    child<QDoubleSpinBox>(form, "calibrationSpinUp")->setValue(1.0);
    child<QDoubleSpinBox>(form, "calibrationRecord")->setValue(0.4);
    QTest::keyClicks(child<QLineEdit>(form, "calibrationOut"), r->dir.filePath("gui"));
    EXPECT_TRUE(form->problem().isEmpty()) << form->problem().toStdString();
    auto* runButton = child<QPushButton>(form, "calibrationFormRun");
    EXPECT_TRUE(runButton->isEnabled());
    runButton->click();
    EXPECT_TRUE(waitUntil([&] { return !window->task().isRunning(); }, 600000));
    EXPECT_EQ(findErrorDialog(), nullptr);
    saveScreenshot(*window, "calibration_form");
    r->out = r->dir.filePath("gui");
    r->config = QDir(r->out).filePath("config.json");
    r->result = view->result();
    r->trials = view->trialsShown();
    return r;
  }();
  return *run;
}

TEST(CalibrationForm, FilledInAndRunGivesWhatCalibrateGivesForTheConfigItWrote) {
  app();
  const FormRun& run = formRun();
  ASSERT_FALSE(run.result.is_null());
  // The config holds what was filled in.
  const json config = json::parse(std::ifstream(run.config.toStdString()));
  EXPECT_EQ(config.at("drum").at("videos").at(0).at("rpm").get<double>(), 44.0) << "the rpm of the file name";
  EXPECT_EQ(config.at("free").at("rolling_friction"), json::array({0.0, 0.3}));
  EXPECT_EQ(config.at("budget").get<int>(), 3);
  EXPECT_DOUBLE_EQ(config.at("drum").at("record_s").get<double>(), 0.4);
  const std::string start = config.at("start").get<std::string>();
  EXPECT_EQ(QFileInfo(QString::fromStdString(start)).absoluteFilePath(), QDir(run.out).filePath("start.json"));
  EXPECT_EQ(params::readParameterSet(start).name, "small drum") << "the Parameters tab's set, written beside the config";
  EXPECT_EQ(run.result.at("config").get<std::string>(), run.config.toStdString());

  const auto cli = runCli({"calibrate", run.config, "--json", "--quiet", "--out", run.dir.filePath("cli")});
  ASSERT_EQ(cli.exitCode, 0) << cli.err;
  const json j = json::parse(cli.out);
  EXPECT_EQ(run.result.at("uncertainty"), j.at("uncertainty"));
  EXPECT_EQ(run.result.at("objective"), j.at("objective"));
  EXPECT_EQ(run.result.at("simulations"), j.at("simulations"));
  EXPECT_EQ(run.trials, static_cast<int>(j.at("trials").size()));
}

TEST(CalibrationForm, ABoundTypedWrongShowsTheLibrarysMessageAndKeepsRunDisabled) {
  app();
  testing::TestDir dir;
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  window->showView("calibration");
  CalibrationForm* form = qobject_cast<CalibrationView*>(window->view("calibration"))->form();
  auto* runButton = child<QPushButton>(form, "calibrationFormRun");
  auto* status = child<QLabel>(form, "calibrationFormStatus");
  form->addVideos({kVideo});
  QTest::keyClicks(child<QLineEdit>(form, "calibrationOut"), dir.filePath("out"));
  EXPECT_FALSE(runButton->isEnabled()) << "no free parameter yet: " << status->text().toStdString();
  child<QPushButton>(form, "calibrationAddFree")->click();
  const FreeRow row = freeRow(form, 0);
  row.name->setCurrentText("rolling_friction");
  typeInto(row.lower, "0.5");
  typeInto(row.upper, "0.2");
  EXPECT_FALSE(runButton->isEnabled());
  EXPECT_EQ(status->text().toStdString(), libraryMessage(dir.path(), 0.5, 0.2));
  EXPECT_EQ(row.upper->toolTip(), status->text()) << "the row says it too";
  typeInto(row.upper, "1.5");  // above rolling friction's physical range
  EXPECT_FALSE(runButton->isEnabled());
  EXPECT_EQ(status->text().toStdString(), libraryMessage(dir.path(), 0.5, 1.5));
  typeInto(row.upper, "0.6");
  EXPECT_TRUE(runButton->isEnabled()) << status->text().toStdString();
  EXPECT_TRUE(row.upper->toolTip().isEmpty());
  // A video without a speed: the library's words again.
  typeInto(child<QLineEdit>(form, "videoRpm"), "");
  EXPECT_FALSE(runButton->isEnabled());
  EXPECT_TRUE(status->text().contains("rpm")) << status->text().toStdString();
  saveScreenshot(*window, "calibration_form_bad_bound");
}

TEST(CalibrationForm, AnOpenedConfigFillsTheFormAndIsWrittenBackAsTheSameCalibration) {
  app();
  testing::TestDir dir;
  const auto file = testconfig::smallDrumConfig(dir.path().toStdString());
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  CalibrationForm* form = qobject_cast<CalibrationView*>(window->view("calibration"))->form();
  form->loadConfig(QString::fromStdString(file.string()));  // what "Open config…" hands over
  auto* videos = child<QTableWidget>(form, "calibrationVideos");
  ASSERT_EQ(videos->rowCount(), 1);
  EXPECT_EQ(videos->item(0, 0)->text(), "lab-c_44rpm.mp4");
  EXPECT_EQ(child<QLineEdit>(form, "videoRpm")->text(), QLocale().toString(44));
  const FreeRow row = freeRow(form, 0);
  EXPECT_EQ(row.name->currentText(), "rolling_friction");
  EXPECT_EQ(parseNumber(row.upper->text()), 0.3);
  EXPECT_EQ(child<QSpinBox>(form, "calibrationBudget")->value(), 6);
  EXPECT_EQ(child<QSpinBox>(form, "calibrationParallel")->value(), 1);
  EXPECT_DOUBLE_EQ(child<QDoubleSpinBox>(form, "calibrationRecord")->value(), 0.4);
  EXPECT_EQ(child<QLineEdit>(form, "calibrationOut")->text(), dir.filePath("calibration")) << "calibrate's default";
  EXPECT_TRUE(form->problem().isEmpty()) << form->problem().toStdString();

  const QString written = form->writeConfig();
  const auto a = calibration::readCalibrationConfig(file, true);
  const auto b = calibration::readCalibrationConfig(written.toStdString(), true);
  ASSERT_EQ(b.videos.size(), a.videos.size());
  EXPECT_EQ(b.videos[0].file, a.videos[0].file);
  EXPECT_EQ(b.videos[0].rpm, a.videos[0].rpm);
  ASSERT_EQ(b.free.size(), 1u);
  EXPECT_EQ(b.free[0].name, a.free[0].name);
  EXPECT_EQ(b.free[0].lower, a.free[0].lower);
  EXPECT_EQ(b.free[0].upper, a.free[0].upper);
  EXPECT_EQ(b.budget, a.budget);
  EXPECT_EQ(b.parallel, a.parallel);
  EXPECT_EQ(twin::toJson(b.drum), twin::toJson(a.drum)) << "the scene kept as the config had it";
  EXPECT_EQ(b.weights, a.weights);
  EXPECT_EQ(b.seed, a.seed);
}

// The GranuDrum's config (photographs, held-out ones, the instrument) fills the form and is written
// back as the same calibration; photographs added by hand go under "photographs", and the
// instrument chosen gives every drum simulation its drum (the GranuDrum's 42 mm).
TEST(CalibrationForm, TakesPhotographsAndTheInstrument) {
  app();
  testing::TestDir dir;
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  window->showView("calibration");
  CalibrationForm* form = qobject_cast<CalibrationView*>(window->view("calibration"))->form();
  auto* instrument = child<InstrumentBox>(form, "calibrationInstrument");
  EXPECT_TRUE(instrument->name().isEmpty()) << "none: the start set's drum";
  const QString bundledConfig = sourcePath("data/granudrum/calibrate.json");
  form->loadConfig(bundledConfig);
  EXPECT_EQ(instrument->name(), "granudrum");
  auto* videos = child<QTableWidget>(form, "calibrationVideos");
  ASSERT_EQ(videos->rowCount(), 2);
  EXPECT_EQ(videos->item(0, 0)->text(), "gd_nature_15rpm_averaged.bmp");
  EXPECT_EQ(videos->item(1, 2)->text(), "photograph");
  form->setOutFolder(dir.filePath("out"));
  EXPECT_TRUE(form->problem().isEmpty()) << form->problem().toStdString();
  const QString written = form->writeConfig();
  const json back = readJsonFile(written.toStdString());
  EXPECT_EQ(back["instrument"], "granudrum");
  EXPECT_FALSE(back["drum"].contains("videos")) << back["drum"].dump();
  ASSERT_EQ(back["drum"]["photographs"].size(), 2u);
  const auto a = calibration::readCalibrationConfig(bundledConfig.toStdString(), true);
  const auto b = calibration::readCalibrationConfig(written.toStdString(), true);
  ASSERT_EQ(b.videos.size(), a.videos.size());
  for (std::size_t k = 0; k < a.videos.size(); ++k) {
    EXPECT_EQ(b.videos[k].file, a.videos[k].file);
    EXPECT_EQ(b.videos[k].rpm, a.videos[k].rpm);
  }
  ASSERT_EQ(b.heldOut.size(), 2u) << "held-out photographs kept";
  EXPECT_EQ(twin::toJson(b.drum), twin::toJson(a.drum)) << "the instrument's drum and the scene";
  EXPECT_DOUBLE_EQ(b.drum.radius, 0.042);
  saveScreenshot(*window, "calibration_form_photographs");

  // By hand: a photograph and the instrument chosen.
  form->clear();
  form->addVideos({sourcePath("data/granudrum/gd_nature_30rpm_averaged.bmp")});
  form->addFreeParameter("rolling_friction");
  form->setOutFolder(dir.filePath("hand"));
  ASSERT_EQ(videos->rowCount(), 1);
  EXPECT_EQ(qobject_cast<QLineEdit*>(videos->cellWidget(0, 1))->text(), QLocale().toString(30));
  json config = form->configJson();
  EXPECT_FALSE(config.contains("instrument"));
  ASSERT_EQ(config["drum"]["photographs"].size(), 1u);
  EXPECT_FALSE(config["drum"].contains("videos"));
  const double plainRadius = calibration::calibrationConfigFromJson(config, "form", true).drum.radius;
  ASSERT_TRUE(instrument->setName("granudrum"));
  config = form->configJson();
  EXPECT_EQ(config["instrument"], "granudrum");
  EXPECT_DOUBLE_EQ(calibration::calibrationConfigFromJson(config, "form", true).drum.radius, 0.042);
  EXPECT_NE(plainRadius, 0.042);
  EXPECT_TRUE(form->problem().isEmpty()) << form->problem().toStdString();

  // The project keeps the choice; one from before it has none.
  const QJsonObject state = form->saveState();
  EXPECT_EQ(state.value("instrument").toString(), "granudrum");
  form->clear();
  form->restoreState(state);
  EXPECT_EQ(instrument->name(), "granudrum");
  QJsonObject old = state;
  old.remove("instrument");
  form->restoreState(old);
  EXPECT_TRUE(instrument->name().isEmpty());
  EXPECT_EQ(findErrorDialog(), nullptr);
}

// The project keeps the calibration (its result and the form) and the diagnosis (its result, the
// page and the effects ticked) and the Simulation tab's saved runs; a folder deleted since is named.
TEST(CalibrationProject, KeepsTheRunsAndNamesAResultFolderThatIsGone) {
  app();
  const FormRun& run = formRun();
  ASSERT_FALSE(run.result.is_null());
  testing::TestDir dir;
  const QString diagnosisFolder = writeDiagnosisFolder(dir.filePath("demo"));
  const QString runFile = dir.filePath("runs/drum_run.h5");
  QDir().mkpath(dir.filePath("runs"));
  QFile(runFile).open(QIODevice::WriteOnly);

  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  window->openPaths({QDir(run.out).filePath("calibration.json"), QDir(diagnosisFolder).filePath("diagnosis.json")});
  auto* calibration = qobject_cast<CalibrationView*>(window->view("calibration"));
  auto* diagnosis = qobject_cast<DiagnosisView*>(window->view("diagnosis"));
  ASSERT_EQ(calibration->result().at("uncertainty"), run.result.at("uncertainty"));
  ASSERT_FALSE(diagnosis->result().is_null());
  // The form shows the config the result came from; an edit not run yet is kept too.
  EXPECT_EQ(freeRow(calibration->form(), 0).name->currentText(), "rolling_friction");
  child<QSpinBox>(calibration->form(), "calibrationBudget")->setValue(5);
  diagnosis->setEffects({"air_drag", "cohesion"});
  diagnosis->findChild<QTabWidget*>()->setCurrentIndex(1);
  // A run saved in the Simulation tab, as the project records it.
  auto* simulation = qobject_cast<SimulationView*>(window->view("simulation"));
  QJsonObject simState = simulation->saveState();
  simState["saved_runs"] = QJsonArray{QJsonObject{{"files", QJsonArray{runFile}}, {"particles", 900}, {"steps", 4000},
                                                  {"frames", 11}, {"time", 0.125}, {"angle_deg", 31.5}}};
  simulation->restoreState(simState);
  ASSERT_EQ(simulation->savedRuns().size(), 1);
  const QString project = dir.filePath("study.ptproj");
  ASSERT_TRUE(window->saveProjectAs(project));
  {
    QFile f(project);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QJsonObject views = QJsonDocument::fromJson(f.readAll()).object().value("views").toObject();
    const QJsonObject form = views.value("calibration").toObject().value("form").toObject();
    EXPECT_FALSE(QFileInfo(form.value("videos").toArray().at(0).toObject().value("files").toArray().at(0).toString()).isAbsolute())
        << "paths relative to the project";
  }

  const auto cellTexts = [](QTableWidget* t) {
    QStringList cells;
    for (int r = 0; r < t->rowCount(); ++r)
      for (int c = 0; c < t->columnCount(); ++c) cells << (t->item(r, c) ? t->item(r, c)->text() : QString());
    return cells;
  };
  std::unique_ptr<MainWindow> again(createMainWindow());
  again->show();
  again->openProject(project);
  ASSERT_EQ(findErrorDialog(), nullptr) << findErrorDialog()->informativeText().toStdString();
  auto* calibration2 = qobject_cast<CalibrationView*>(again->view("calibration"));
  auto* diagnosis2 = qobject_cast<DiagnosisView*>(again->view("diagnosis"));
  EXPECT_EQ(calibration2->result(), calibration->result());
  EXPECT_EQ(cellTexts(child<QTableWidget>(calibration2, "calibrationEstimates")),
            cellTexts(child<QTableWidget>(calibration, "calibrationEstimates")));
  EXPECT_EQ(calibration2->trialsShown(), calibration->trialsShown());
  EXPECT_EQ(child<QSpinBox>(calibration2->form(), "calibrationBudget")->value(), 5);
  EXPECT_EQ(calibration2->form()->configJson(), calibration->form()->configJson());
  EXPECT_EQ(diagnosis2->result(), diagnosis->result());
  EXPECT_EQ(cellTexts(child<QTableWidget>(diagnosis2, "diagnosisPerCondition")),
            cellTexts(child<QTableWidget>(diagnosis, "diagnosisPerCondition")));
  EXPECT_EQ(child<QLabel>(diagnosis2, "diagnosisVerdict")->text(), child<QLabel>(diagnosis, "diagnosisVerdict")->text());
  EXPECT_EQ(diagnosis2->effects(), QStringList({"air_drag", "cohesion"}));
  EXPECT_EQ(diagnosis2->findChild<QTabWidget*>()->currentIndex(), 1);
  auto* simulation2 = qobject_cast<SimulationView*>(again->view("simulation"));
  ASSERT_EQ(simulation2->savedRuns().size(), 1);
  EXPECT_EQ(simulation2->savedRuns()[0].file, runFile);
  EXPECT_EQ(simulation2->savedRuns()[0].particles, 900);
  EXPECT_EQ(child<QListWidget>(simulation2, "simSavedRuns")->item(0)->text(),
            child<QListWidget>(simulation, "simSavedRuns")->item(0)->text());
  again->showView("calibration");
  saveScreenshot(*again, "project_reopened_calibration");

  // The diagnosis folder deleted: named, and the calibration still opens.
  ASSERT_TRUE(QDir(diagnosisFolder).removeRecursively());
  std::unique_ptr<MainWindow> third(createMainWindow());
  third->show();
  third->openProject(project);
  ASSERT_TRUE(waitUntil([] { return findErrorDialog() != nullptr; }, 5000));
  const QString text = findErrorDialog()->text() + " " + findErrorDialog()->informativeText();
  EXPECT_TRUE(text.contains(QDir::toNativeSeparators(diagnosisFolder))) << text.toStdString();
  EXPECT_TRUE(text.contains("Diagnosis")) << text.toStdString();
  EXPECT_FALSE(text.contains("drum_run.h5")) << "only what is gone: " << text.toStdString();
  findErrorDialog()->close();
  EXPECT_TRUE(qobject_cast<DiagnosisView*>(third->view("diagnosis"))->result().is_null());
  EXPECT_EQ(qobject_cast<CalibrationView*>(third->view("calibration"))->result(), calibration->result());
  EXPECT_EQ(qobject_cast<SimulationView*>(third->view("simulation"))->savedRuns().size(), 1);
}

}  // namespace
}  // namespace powdertwin::gui
