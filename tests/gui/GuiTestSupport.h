// SPDX-License-Identifier: Apache-2.0
#pragma once
// Shared by the GUI tests: one QApplication per test program (offscreen platform, set by CMake),
// settings kept in the program's temporary folder, a folder of the test's own for its files,
// screenshots into $POWDERTWIN_SCREENSHOTS, and a way to run the powdertwin CLI for the values
// the widgets must agree with.
#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QProcess>
#include <QString>
#include <QWidget>

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/TestFolder.h"

namespace powdertwin::gui::testing {

inline QApplication& app() {
  static int argc = 1;
  static char name[] = "test_gui";
  static char* argv[] = {name, nullptr};
  static QApplication* instance = [] {
    const std::filesystem::path settings = powdertwin::testing::programFolder() / "settings";
    std::filesystem::create_directories(settings);
    qputenv("XDG_CONFIG_HOME", QByteArray::fromStdString(settings.string()));
    auto* a = new QApplication(argc, argv);
    QApplication::setOrganizationName("PowderTwinTest");
    QApplication::setApplicationName("test_gui");
    return a;
  }();
  return *instance;
}

// A new empty folder in the running test's own (tests/support/TestFolder.h), with the calls of a
// QTemporaryDir: it stays, and its path is printed, when the test fails.
class TestDir {
 public:
  TestDir() {
    static int made = 0;
    path_ = QString::fromStdString(powdertwin::testing::testFolder("files-" + std::to_string(++made)).string());
  }
  const QString& path() const { return path_; }
  QString filePath(const QString& name) const { return QDir(path_).filePath(name); }

 private:
  QString path_;
};

// Processes events until done() holds or timeoutMs passed; returns done().
inline bool waitUntil(const std::function<bool()>& done, int timeoutMs = 20000) {
  QElapsedTimer timer;
  timer.start();
  while (!done() && timer.elapsed() < timeoutMs) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  return done();
}

// Saves the widget as <name>.png for review into $POWDERTWIN_SCREENSHOTS, or into the build
// folder's screenshots/ when the variable is not set (ctest may not pass it on); returns the path.
inline QString saveScreenshot(QWidget& widget, const QString& name) {
  QString folder = qEnvironmentVariable("POWDERTWIN_SCREENSHOTS");
  if (folder.isEmpty()) folder = QDir(QStringLiteral(POWDERTWIN_BINARY_DIR)).filePath("screenshots");
  QDir().mkpath(folder);
  const QString path = QDir(folder).filePath(name + ".png");
  widget.grab().save(path);
  return path;
}

// The first visible error box under any top-level window, or nullptr.
inline QMessageBox* findErrorDialog() {
  for (QWidget* w : QApplication::topLevelWidgets()) {
    if (auto* box = qobject_cast<QMessageBox*>(w); box && box->objectName() == "errorDialog" && box->isVisible())
      return box;
    for (auto* box : w->findChildren<QMessageBox*>("errorDialog"))
      if (box->isVisible()) return box;
  }
  return nullptr;
}

struct CliResult {
  int exitCode = -1;
  std::string out;
  std::string err;
};

inline CliResult runCli(const QStringList& args) {
  QProcess process;
  process.start(QStringLiteral(POWDERTWIN_CLI), args);
  // A diagnosis takes minutes on a loaded machine; a run that has not ended counts as failed (-1).
  const bool finished = process.waitForFinished(600000);
  return {finished && process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
          process.readAllStandardOutput().toStdString(), process.readAllStandardError().toStdString()};
}

inline QString sourcePath(const QString& relative) {
  return QDir(QStringLiteral(POWDERTWIN_SOURCE_DIR)).filePath(relative);
}

}  // namespace powdertwin::gui::testing
