// SPDX-License-Identifier: Apache-2.0
// The Parameters view driven through the main window: a bundled set opened into it shows what
// `powdertwin params check --json` reads; a value typed into the table is checked at every
// keystroke with the message `params check` gives for the same file; the set saves atomically and
// reads back; its decks are the ones `powdertwin export` writes; the project keeps an unsaved edit.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QTest>

#include <fstream>
#include <memory>
#include <sstream>

#include "GuiTestSupport.h"
#include "gui/app/BackgroundTask.h"
#include "gui/app/MainWindow.h"
#include "gui/app/ParameterSetView.h"
#include "libanalysis/params/ParameterSetJson.h"

namespace powdertwin::gui {
namespace {

using testing::app;
using testing::findErrorDialog;
using testing::runCli;
using testing::saveScreenshot;
using testing::sourcePath;
using testing::waitUntil;

const char* kRestitution = "contacts.particle_particle.restitution";

struct Opened {
  std::unique_ptr<MainWindow> window;
  ParameterSetView* view = nullptr;
};

Opened openInWindow(const QString& file) {
  Opened o;
  o.window.reset(createMainWindow());
  o.window->resize(1400, 900);
  o.window->show();
  EXPECT_TRUE(o.window->showView("parameters"));
  o.window->openPaths({file});
  EXPECT_TRUE(waitUntil([&] { return !o.window->task().isRunning(); }));
  o.view = qobject_cast<ParameterSetView*>(o.window->view("parameters"));
  return o;
}

int rowOf(QTableWidget* table, const QString& path) {
  for (int row = 0; row < table->rowCount(); ++row)
    if (table->item(row, 0)->text() == path) return row;
  return -1;
}

std::string readText(const QString& path) {
  std::ifstream in(path.toStdString(), std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ParameterSetView, ShowsTheSetAsParamsCheckReadsIt) {
  app();
  const QString file = sourcePath("data/params/nmc622-old_004kPa.json");
  Opened o = openInWindow(file);
  ASSERT_NE(o.view, nullptr);
  ASSERT_EQ(findErrorDialog(), nullptr);
  ASSERT_TRUE(o.view->parameterSet().has_value()) << o.view->problem().toStdString();
  EXPECT_EQ(o.view->openFilesList(), QStringList{file});

  const auto cli = runCli({"params", "check", file, "--json"});
  ASSERT_EQ(cli.exitCode, 0) << cli.err;
  const auto j = nlohmann::json::parse(cli.out);
  EXPECT_EQ(params::toJson(*o.view->parameterSet()), j.at("parameters"));
  // Every value is a row, shown as the set writes it (with its unit).
  auto* table = o.view->findChild<QTableWidget*>("parameterTable");
  ASSERT_NE(table, nullptr);
  EXPECT_GE(table->rowCount(), 25);
  EXPECT_EQ(o.view->value("particles.density").toStdString(), j.at("parameters").at("particles").at("density").get<std::string>());
  EXPECT_DOUBLE_EQ(QLocale().toDouble(o.view->value(kRestitution)),
                   j.at("parameters").at("contacts").at("particle_particle").at("restitution").get<double>());
  auto* status = o.view->findChild<QLabel*>("parameterStatus");
  ASSERT_NE(status, nullptr);
  EXPECT_TRUE(status->text().contains("Valid parameter set")) << status->text().toStdString();
  saveScreenshot(*o.window, "parameters_view");
}

TEST(ParameterSetView, AValueIsCheckedAsItIsTypedWithTheMessageOfParamsCheck) {
  app();
  testing::TestDir dir;
  const QString file = dir.filePath("set.json");
  ASSERT_TRUE(QFile::copy(sourcePath("data/params/nmc622-old_004kPa.json"), file));
  Opened o = openInWindow(file);
  ASSERT_NE(o.view, nullptr);
  auto* table = o.view->findChild<QTableWidget*>("parameterTable");
  auto* status = o.view->findChild<QLabel*>("parameterStatus");
  auto* save = o.view->findChild<QPushButton*>("parameterSave");
  const int row = rowOf(table, kRestitution);
  ASSERT_GE(row, 0);

  // Type "1.5" into the cell, key by key, through the table's own editor.
  table->setCurrentCell(row, 1);
  table->editItem(table->item(row, 1));
  auto* editor = table->findChild<QLineEdit*>("parameterEditor");
  ASSERT_NE(editor, nullptr);
  editor->selectAll();
  QTest::keyClicks(editor, "1");
  EXPECT_TRUE(o.view->parameterSet().has_value()) << "1 is a valid restitution: " << o.view->problem().toStdString();
  QTest::keyClicks(editor, QLocale().decimalPoint() + QStringLiteral("5"));
  ASSERT_FALSE(o.view->parameterSet().has_value()) << "1.5 is not";
  const QString problem = o.view->problem();
  EXPECT_TRUE(status->text().contains(problem.toHtmlEscaped())) << status->text().toStdString();
  EXPECT_TRUE(problem.contains("restitution")) << problem.toStdString();

  // The same value in a file: `params check` names the same key with the same words.
  {
    auto j = nlohmann::json::parse(readText(file));
    j["contacts"]["particle_particle"]["restitution"] = 1.5;
    std::ofstream(dir.filePath("bad.json").toStdString()) << j.dump(2);
  }
  const auto cli = runCli({"params", "check", dir.filePath("bad.json")});
  EXPECT_EQ(cli.exitCode, 2);
  EXPECT_NE(cli.err.find(problem.toStdString()), std::string::npos) << cli.err << "\nview: " << problem.toStdString();

  // Mend it and press Enter: the edit is taken, the set is valid again and can be saved.
  editor->selectAll();
  QTest::keyClicks(editor, QStringLiteral("0") + QLocale().decimalPoint() + QStringLiteral("6"));
  EXPECT_TRUE(o.view->parameterSet().has_value()) << o.view->problem().toStdString();
  QTest::keyClick(editor, Qt::Key_Return);
  ASSERT_TRUE(waitUntil([&] { return o.view->modified(); }, 2000));
  EXPECT_TRUE(save->isEnabled());
  ASSERT_TRUE(o.view->saveTo(file));
  EXPECT_FALSE(o.view->modified());
  EXPECT_DOUBLE_EQ(params::readParameterSet(file.toStdString()).particleParticle.restitution, 0.6);
  EXPECT_FALSE(QDir(dir.path()).entryList(QDir::Files).join(" ").contains(".tmp")) << "no temporary left beside it";
}

TEST(ParameterSetView, AnInvalidSetIsNeitherSavedNorExported) {
  app();
  testing::TestDir dir;
  const QString file = dir.filePath("set.json");
  ASSERT_TRUE(QFile::copy(sourcePath("data/params/nmc622-old_004kPa.json"), file));
  Opened o = openInWindow(file);
  ASSERT_TRUE(o.view->setValue("particles.density", "4700 kg"));
  ASSERT_FALSE(o.view->parameterSet().has_value());
  EXPECT_TRUE(o.view->problem().contains("density")) << o.view->problem().toStdString();
  EXPECT_FALSE(o.view->findChild<QPushButton*>("parameterSave")->isEnabled());
  EXPECT_FALSE(o.view->findChild<QPushButton*>("parameterExport")->isEnabled());
  const std::string before = readText(file);
  EXPECT_FALSE(o.view->saveTo(file));
  ASSERT_TRUE(waitUntil([] { return findErrorDialog() != nullptr; }, 5000));
  findErrorDialog()->close();
  EXPECT_EQ(readText(file), before) << "the file on disk is untouched";
}

TEST(ParameterSetView, ExportsTheDecksThatPowdertwinExportWrites) {
  app();
  testing::TestDir dir;
  const QString file = sourcePath("data/params/nmc622-old_004kPa.json");
  Opened o = openInWindow(file);
  ASSERT_TRUE(o.view->parameterSet().has_value());
  for (const char* engine : {"liggghts", "lammps"})
    for (const char* scene : {"drum", "shear"}) {
      SCOPED_TRACE(std::string(engine) + " " + scene);
      const QString mine = dir.filePath(QString("gui_%1_%2").arg(engine, scene));
      const QString theirs = dir.filePath(QString("cli_%1_%2").arg(engine, scene));
      const auto caveats = o.view->exportDeck(engine, scene, mine);
      ASSERT_TRUE(caveats.has_value());
      const auto cli = runCli({"export", engine, file, "--scene", scene, "-o", theirs, "--json"});
      ASSERT_EQ(cli.exitCode, 0) << cli.err;
      const auto j = nlohmann::json::parse(cli.out);
      EXPECT_EQ(j.at("caveats").get<std::vector<std::string>>(), *caveats);
      for (const auto& name : j.at("files")) {
        const QString f = QString::fromStdString(name.get<std::string>());
        ASSERT_TRUE(QFileInfo::exists(QDir(mine).filePath(f))) << f.toStdString();
        if (f.endsWith(".json")) continue;  // the export record names its folder
        EXPECT_EQ(readText(QDir(mine).filePath(f)), readText(QDir(theirs).filePath(f))) << f.toStdString();
      }
    }
}

TEST(ParameterSetView, TheProjectKeepsAnUnsavedEdit) {
  app();
  testing::TestDir dir;
  const QString file = dir.filePath("set.json");
  ASSERT_TRUE(QFile::copy(sourcePath("data/params/nmc622-old_004kPa.json"), file));
  QJsonObject state;
  {
    Opened o = openInWindow(file);
    ASSERT_TRUE(o.view->setValue(kRestitution, "0.55"));
    ASSERT_TRUE(o.view->modified());
    state = o.view->saveState();
  }
  std::unique_ptr<MainWindow> window(createMainWindow());
  auto* view = qobject_cast<ParameterSetView*>(window->view("parameters"));
  view->restoreState(state);
  EXPECT_TRUE(view->modified());
  ASSERT_TRUE(view->parameterSet().has_value());
  EXPECT_DOUBLE_EQ(view->parameterSet()->particleParticle.restitution, 0.55);
  EXPECT_EQ(view->openFilesList(), QStringList{file});
}

}  // namespace
}  // namespace powdertwin::gui
