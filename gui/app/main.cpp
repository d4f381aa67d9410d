// powdertwin-gui: the desktop application. Files named on the command line open at start
// (shear-test exports, drum videos or images, a .ptproj project).
#include <QApplication>
#include <QCommandLineParser>
#include <QLocale>
#include <QTimer>

#include "gui/app/MainWindow.h"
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
  parser.addPositionalArgument("files", "Shear-test exports, drum videos/images or a .ptproj project to open.",
                               "[files...]");
  parser.process(app);

  auto* window = powdertwin::gui::createMainWindow();
  window->setAttribute(Qt::WA_DeleteOnClose);
  window->show();
  const QStringList files = parser.positionalArguments();
  if (!files.isEmpty()) QTimer::singleShot(0, window, [window, files] { window->openPaths(files); });
  return QApplication::exec();
}
