// SPDX-License-Identifier: Apache-2.0
// The application frame: tabs, background work with cancel, error dialogs naming file, line and
// column, the project file, the recent-files list, locale-aware numbers and CSV export.
#include <gtest/gtest.h>

#include <QFile>
#include <QJsonDocument>
#include <QJsonArray>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QStandardItemModel>
#include <QTabWidget>
#include <QThread>

#include <atomic>
#include <memory>

#include "gui/app/BackgroundTask.h"
#include "gui/app/ErrorDialog.h"
#include "gui/app/MainWindow.h"
#include "gui/app/ProjectFile.h"
#include "gui/app/Quantity.h"
#include "gui/app/RecentFiles.h"
#include "gui/app/TableExport.h"
#include "gui/app/View.h"
#include "GuiTestSupport.h"
#include "libanalysis/common/InputError.h"

namespace powdertwin::gui {
namespace {

using testing::app;
using testing::findErrorDialog;
using testing::saveScreenshot;
using testing::waitUntil;

TEST(Frame, WindowHasOneTabPerView) {
  app();
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  auto* tabs = window->findChild<QTabWidget*>("viewTabs");
  ASSERT_NE(tabs, nullptr);
  ASSERT_EQ(tabs->count(), 7);
  EXPECT_EQ(tabs->tabText(0), "Shear test");
  EXPECT_EQ(tabs->tabText(1), "Drum");
  EXPECT_EQ(tabs->tabText(2), "Simulation");
  EXPECT_EQ(tabs->tabText(3), "Compare");
  EXPECT_EQ(tabs->tabText(4), "Calibration");
  EXPECT_EQ(tabs->tabText(5), "Diagnosis");
  EXPECT_EQ(tabs->tabText(6), "Parameters");
  EXPECT_NE(window->view("shear"), nullptr);
  EXPECT_NE(window->view("drum"), nullptr);
  EXPECT_NE(window->view("simulation"), nullptr);
  EXPECT_NE(window->view("compare"), nullptr);
  EXPECT_NE(window->view("parameters"), nullptr);
  saveScreenshot(*window, "frame_empty");
}

TEST(Frame, CancelStopsARunningJobAndTheProgressBarShowsIt) {
  app();
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  std::atomic<int> iterations{0};
  std::atomic<bool> stopped{false};
  bool sawCancelled = false;
  QObject::connect(&window->task(), &BackgroundTask::cancelled, [&] { sawCancelled = true; });
  window->task().start("Endless job", [&](TaskContext& context) -> std::function<void()> {
    for (;;) {
      context.checkCancelled();
      ++iterations;
      context.reportProgress(std::min(1.0, iterations / 1000.0), "working");
      QThread::msleep(5);
      if (iterations > 100000) break;  // never reached: the test cancels long before
    }
    stopped = true;
    return {};
  });
  // A second job waits behind the first; Cancel drops it too.
  std::atomic<bool> secondRan{false};
  window->task().start("Second", [&](TaskContext&) {
    secondRan = true;
    return std::function<void()>{};
  });
  auto* progress = window->findChild<QProgressBar*>("taskProgress");
  auto* cancel = window->findChild<QPushButton*>("cancelButton");
  ASSERT_TRUE(progress && cancel);
  ASSERT_TRUE(waitUntil([&] { return iterations > 20; }));
  EXPECT_TRUE(progress->isVisible());
  EXPECT_TRUE(cancel->isVisible());
  EXPECT_GT(progress->value(), 0);
  saveScreenshot(*window, "frame_progress");
  cancel->click();
  ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }, 5000));
  EXPECT_TRUE(sawCancelled);
  EXPECT_FALSE(stopped);
  EXPECT_FALSE(secondRan);
  const int after = iterations;
  QThread::msleep(50);
  EXPECT_EQ(iterations, after) << "the job kept running after it was cancelled";
  EXPECT_FALSE(progress->isVisible());
}

TEST(Frame, AJobThatThrowsAnInputErrorShowsFileLineAndColumn) {
  app();
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  window->task().start("Reading", [](TaskContext&) -> std::function<void()> {
    throw InputError("/data/broken.csv", 12, 7, "expected a number, found 'abc'");
  });
  ASSERT_TRUE(waitUntil([] { return findErrorDialog() != nullptr; }));
  QMessageBox* box = findErrorDialog();
  EXPECT_TRUE(box->text().contains("broken.csv, line 12, column 7")) << box->text().toStdString();
  EXPECT_TRUE(box->informativeText().contains("expected a number, found 'abc'"));
  EXPECT_TRUE(box->informativeText().contains("/data/broken.csv"));
  saveScreenshot(*box, "frame_error_dialog");
  box->close();
}

TEST(Frame, DescribeErrorSeparatesBadInputFromInternalFailures) {
  const ErrorReport bad = describeError(std::make_exception_ptr(std::invalid_argument("rpm must be positive")), "Run");
  EXPECT_EQ(bad.summary, "Invalid input");
  EXPECT_EQ(bad.detail, "rpm must be positive");
  const ErrorReport internal = describeError(std::make_exception_ptr(std::runtime_error("disk full")), "Save");
  EXPECT_EQ(internal.summary, "Internal error");
  EXPECT_EQ(internal.title, "Save failed");
}

TEST(Frame, OpeningAFileOfUnknownTypeSaysSo) {
  app();
  testing::TestDir dir;
  const QString path = dir.filePath("notes.xyz");
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write("hello");
  f.close();
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  window->openPaths({path});
  QMessageBox* box = findErrorDialog();
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->informativeText().contains("no view opens files of type '.xyz'"))
      << box->informativeText().toStdString();
  box->close();
}

TEST(Frame, ProjectRoundTripsAndABrokenProjectNamesLineAndColumn) {
  app();
  testing::TestDir dir;
  const QString projectPath = dir.filePath("study.ptproj");
  Project project;
  project.currentTab = 2;
  project.views["shear"] = QJsonObject{{"files", QJsonArray{"a.csv"}}, {"setting", 3}};
  saveProject(project, projectPath);
  const Project back = loadProject(projectPath);
  EXPECT_EQ(back.currentTab, 2);
  EXPECT_EQ(back.views.value("shear").toObject().value("setting").toInt(), 3);
  EXPECT_EQ(fromProjectPath(projectPath, "a.csv"), QDir(dir.path()).filePath("a.csv"));
  EXPECT_EQ(toProjectPath(projectPath, QDir(dir.path()).filePath("sub/b.csv")), "sub/b.csv");

  const QString broken = dir.filePath("broken.ptproj");
  QFile f(broken);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write("{\n  \"format\": \"powdertwin-project\",\n  \"views\": {,}\n}\n");
  f.close();
  try {
    loadProject(broken);
    FAIL() << "a broken project loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3u);
    EXPECT_GT(e.column(), 10u);
  }
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  window->openProject(broken);
  QMessageBox* box = findErrorDialog();
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->text().contains("broken.ptproj, line 3, column")) << box->text().toStdString();
  box->close();
}

TEST(Frame, RecentFilesKeepsTheNewestFirstWithoutDuplicates) {
  app();
  RecentFiles recent;
  recent.clear();
  for (int i = 0; i < RecentFiles::kMaxEntries + 3; ++i) recent.add(QStringLiteral("/tmp/f%1.csv").arg(i));
  recent.add("/tmp/f5.csv");
  const QStringList list = recent.list();
  ASSERT_EQ(list.size(), RecentFiles::kMaxEntries);
  EXPECT_EQ(list.front(), "/tmp/f5.csv");
  EXPECT_EQ(list.count("/tmp/f5.csv"), 1);
  EXPECT_EQ(list.at(1), QStringLiteral("/tmp/f%1.csv").arg(RecentFiles::kMaxEntries + 2));
  recent.clear();
}

TEST(Frame, NumbersFollowTheLocaleAndCarryUnits) {
  app();
  const QLocale saved;
  QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
  EXPECT_EQ(formatStress(4520.0), QStringLiteral("4,52\u00A0kPa"));
  EXPECT_EQ(formatAngle(31.24, 1), QStringLiteral("31,2°"));
  QStandardItemModel model(1, 2);
  model.setHorizontalHeaderLabels({"σ1 [kPa]", "class"});
  auto* value = new QStandardItem(formatStress(4520.0));
  value->setData(4.52, Qt::UserRole);
  model.setItem(0, 0, value);
  model.setItem(0, 1, new QStandardItem("easy-flowing"));
  EXPECT_EQ(tableToCsv(model), QStringLiteral("σ1 [kPa];class\n4,52;easy-flowing\n"));
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
  EXPECT_EQ(formatStress(4520.0), QStringLiteral("4.52\u00A0kPa"));
  EXPECT_EQ(tableToCsv(model), QStringLiteral("σ1 [kPa],class\n4.52,easy-flowing\n"));
  QLocale::setDefault(saved);
}

}  // namespace
}  // namespace powdertwin::gui

// Opening files by drag and drop, saving the project and reopening it in a new window brings
// back the same files, settings and results.
#include <QDropEvent>
#include <QMimeData>
#include <QTableWidget>
#include <QUrl>

#include "gui/app/ShearView.h"

namespace powdertwin::gui {
namespace {

TEST(Frame, DroppedFilesOpenAndAProjectBringsThemBack) {
  app();
  testing::TestDir dir;
  const QStringList files = {testing::sourcePath("data/shear/nmc622-new_05kPa_r1.txt"),
                             testing::sourcePath("data/shear/nmc622-new_05kPa_r2.txt")};
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  QMimeData mime;
  QList<QUrl> urls;
  for (const QString& f : files) urls << QUrl::fromLocalFile(f);
  mime.setUrls(urls);
  QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(window.get(), &enter);
  EXPECT_TRUE(enter.isAccepted());
  QDropEvent drop(QPointF(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(window.get(), &drop);
  ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }));
  ASSERT_EQ(findErrorDialog(), nullptr);
  auto* shear = qobject_cast<ShearView*>(window->view("shear"));
  ASSERT_EQ(shear->openFilesList(), files);
  // Both files are on the recent-files list, newest first.
  EXPECT_EQ(RecentFiles().list().mid(0, 2), (QStringList{files[1], files[0]}));

  const QString project = dir.filePath("study.ptproj");
  ASSERT_TRUE(window->saveProjectAs(project));
  QFile saved(project);
  ASSERT_TRUE(saved.open(QIODevice::ReadOnly));
  const QJsonObject root = QJsonDocument::fromJson(saved.readAll()).object();
  EXPECT_EQ(root.value("format").toString(), "powdertwin-project");
  EXPECT_FALSE(root.value("version").toString().isEmpty());
  const QJsonObject state = root.value("views").toObject().value("shear").toObject();
  ASSERT_EQ(state.value("files").toArray().size(), 2);
  EXPECT_FALSE(QFileInfo(state.value("files").toArray().at(0).toString()).isAbsolute());  // relative to the project
  ASSERT_EQ(state.value("results").toArray().size(), 2);
  const double sigma1 = state.value("results").toArray().at(0).toObject().value("sigma1").toDouble();
  EXPECT_GT(sigma1, 0.0);

  std::unique_ptr<MainWindow> reopened(createMainWindow());
  reopened->show();
  reopened->openProject(project);
  ASSERT_TRUE(waitUntil([&] { return !reopened->task().isRunning(); }));
  ASSERT_EQ(findErrorDialog(), nullptr);
  auto* again = qobject_cast<ShearView*>(reopened->view("shear"));
  EXPECT_EQ(again->openFilesList(), files);
  ASSERT_EQ(again->loci().size(), 2u);
  EXPECT_DOUBLE_EQ(again->loci().front().result.sigma1, sigma1);
  EXPECT_EQ(reopened->projectPath(), QFileInfo(project).absoluteFilePath());
}

}  // namespace
}  // namespace powdertwin::gui
