// SPDX-License-Identifier: Apache-2.0
// powdertwin-gui: the desktop application. Files named on the command line open at start
// (shear-test exports, drum videos or images, a .ptproj project).
#include <QApplication>
#include <QCommandLineParser>
#include <QLocale>
#include <QPointer>
#include <QTimer>

#include <QMessageBox>

#include <cstdio>

#include "gui/app/BackgroundTask.h"
#include "gui/app/InstrumentBox.h"
#include "gui/app/MainWindow.h"
#include "libanalysis/twin/Instrument.h"
#include "powdertwin/Version.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("PowderTwin");
  QApplication::setApplicationName("powdertwin-gui");
  QApplication::setApplicationVersion(powdertwin::kVersion);
  // Numbers follow the user's locale (decimal comma in German, French, ...).
  QLocale::setDefault(QLocale::system());

  QCommandLineParser parser;
  parser.setApplicationDescription("PowderTwin: shear tests, drum videos and the DEM drum twin.");
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption screenshot(
      "screenshot", "Open the files, wait until they are evaluated, save the window as PNG and quit "
                    "(exit 2 when a file could not be opened).", "PNG");
  const QCommandLineOption tab("tab", "Show this view first: shear, drum, simulation, compare, calibration, diagnosis or parameters (an unknown view "
                                 "exits 2; files "
                                 "open into it when it takes them: compare takes a measured and a simulated shear test, or a lab and a "
                                 "simulation drum video, "
                                 "parameters a parameter set).", "VIEW");
  const QCommandLineOption instrument(
      "instrument",
      QString::fromStdString("The drum instrument the drum files were recorded with (" +
                             powdertwin::twin::instrumentNames() + "; default: " +
                             powdertwin::twin::defaultInstrument().name +
                             "), as chosen in the Drum, Compare and Calibration tabs."),
      "NAME");
  parser.addOption(screenshot);
  parser.addOption(tab);
  parser.addOption(instrument);
  parser.addPositionalArgument("files", "Shear-test exports, drum videos/images, parameter sets (.json) or a .ptproj project to open.",
                               "[files...]");
  parser.process(app);

  auto* window = powdertwin::gui::createMainWindow();
  window->setAttribute(Qt::WA_DeleteOnClose);
  const QStringList files = parser.positionalArguments();
  const QString view = parser.value(tab);
  // An unknown view is bad input, never silently the default one.
  if (!view.isEmpty() && !window->viewKeys().contains(view)) {
    std::fprintf(stderr, "powdertwin-gui: error: --tab %s: no such view (the views are: %s)\n", qPrintable(view),
                 qPrintable(window->viewKeys().join(", ")));
    delete window;
    return 2;
  }
  if (parser.isSet(instrument)) {
    const QString name = parser.value(instrument);
    if (!powdertwin::twin::findInstrument(name.toStdString())) {
      std::fprintf(stderr, "powdertwin-gui: error: --instrument %s: no such instrument (the instruments are: %s)\n",
                   qPrintable(name), powdertwin::twin::instrumentNames().c_str());
      delete window;
      return 2;
    }
    for (auto* box : window->findChildren<powdertwin::gui::InstrumentBox*>()) box->setName(name);
  }
  window->show();
  const QString shot = parser.value(screenshot);
  QTimer::singleShot(0, window, [window, files, view, shot] {
    // The view first, so that files it takes open into it (the compare view takes shear tests,
    // which the shear view would take otherwise).
    if (!view.isEmpty()) window->showView(view);
    if (!files.isEmpty()) window->openPaths(files);
    if (!view.isEmpty()) window->showView(view);
    if (shot.isEmpty()) return;
    // Batch mode (demos, reports): grab once every job is done, then leave.
    auto finish = [window, shot, view] {
      if (!view.isEmpty()) window->showView(view);
      // Grabbed once the view's layout has settled (a wrapped label takes its height then).
      QTimer::singleShot(200, window, [window, shot] {
        const bool failed = window->findChild<QMessageBox*>("errorDialog") != nullptr;
        const bool saved = window->grab().save(shot);
        std::fprintf(stderr, "%s %s\n", saved ? "wrote" : "cannot write", qPrintable(shot));
        QApplication::exit(failed ? 2 : saved ? 0 : 1);
      });
    };
    if (window->task().isRunning()) {
      QObject::connect(&window->task(), &powdertwin::gui::BackgroundTask::idle, window, finish);
    } else {
      finish();
    }
  });
  const QPointer<QWidget> alive(window);
  const int code = QApplication::exec();
  // A window still open when the loop ends (--screenshot, a quit from the session) is closed
  // here, so that its views remove their scratch folders from the temporary folder.
  delete alive.data();
  return code;
}
