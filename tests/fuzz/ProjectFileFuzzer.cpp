// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: any bytes as a desktop project file (.ptproj), opened as File > Open
// project opens it. A file that is not a project, or broken JSON, may only end in
// powdertwin::InputError naming it.
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QJsonDocument>
#include <QString>

#include <cstddef>
#include <cstdint>

#include "gui/app/ProjectFile.h"
#include "libanalysis/common/InputError.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const QString path = QDir::tempPath() + "/powdertwin-fuzz-" + QString::number(::getpid()) + ".ptproj";
  {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) return 0;
    f.write(reinterpret_cast<const char*>(data), static_cast<qint64>(size));
  }
  try {
    const powdertwin::gui::Project project = powdertwin::gui::loadProject(path);
    // What the window does next: each view's state by its key, and the stored paths resolved.
    for (auto it = project.views.begin(); it != project.views.end(); ++it) {
      const QJsonObject state = it.value().toObject();
      for (const auto& file : state.value("files").toArray())
        (void)powdertwin::gui::fromProjectPath(path, file.toString());
    }
    (void)QJsonDocument(project.views).toJson();
  } catch (const powdertwin::InputError&) {
    // The documented outcome for a file that cannot be used.
  }
  return 0;
}
