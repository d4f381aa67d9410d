// SPDX-License-Identifier: Apache-2.0
#include "gui/app/ProjectFile.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QSaveFile>

#include <stdexcept>

#include "libanalysis/common/InputError.h"
#include "libanalysis/common/TextPosition.h"
#include "powdertwin/Version.h"

namespace powdertwin::gui {
void saveProject(const Project& project, const QString& path) {
  QJsonObject root;
  root["format"] = kProjectFormat;
  root["format_version"] = kProjectFormatVersion;
  root["program"] = kProgramName;
  root["version"] = kVersion;
  root["saved"] = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
  root["current_tab"] = project.currentTab;
  root["views"] = project.views;

  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    throw std::runtime_error("cannot write project '" + path.toStdString() + "': " + file.errorString().toStdString());
  }
  const QByteArray bytes = QJsonDocument(root).toJson(QJsonDocument::Indented);
  if (file.write(bytes) != bytes.size() || !file.commit()) {
    throw std::runtime_error("cannot write project '" + path.toStdString() + "': " + file.errorString().toStdString());
  }
}

Project loadProject(const QString& path) {
  const std::string name = path.toStdString();
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) throw InputError(name, "cannot open the project: " + file.errorString().toStdString());
  const QByteArray bytes = file.readAll();
  if (bytes.trimmed().isEmpty()) throw InputError(name, "the project file is empty");

  QJsonParseError parseError;
  const QJsonDocument doc = QJsonDocument::fromJson(bytes, &parseError);
  if (parseError.error != QJsonParseError::NoError) {
    // QJsonParseError gives a byte offset; the user wants line and column.
    const auto [line, column] = lineAndColumn(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())),
                                                static_cast<std::size_t>(parseError.offset));
    throw InputError(name, line, column, "not valid JSON: " + parseError.errorString().toStdString());
  }
  if (!doc.isObject()) throw InputError(name, 1, 1, "expected a JSON object at the top of a project file");
  const QJsonObject root = doc.object();
  if (root.value("format").toString() != kProjectFormat) {
    throw InputError(name, "not a PowderTwin project (expected \"format\": \"" + std::string(kProjectFormat) + "\")");
  }
  if (root.value("format_version").toInt() > kProjectFormatVersion) {
    throw InputError(name, "written by a newer PowderTwin (project format " +
                               std::to_string(root.value("format_version").toInt()) + "); please update");
  }
  if (!root.value("views").isObject()) throw InputError(name, "expected an object \"views\"");
  Project project;
  project.views = root.value("views").toObject();
  project.currentTab = root.value("current_tab").toInt();
  return project;
}

QString toProjectPath(const QString& projectFile, const QString& file) {
  return QFileInfo(projectFile).absoluteDir().relativeFilePath(QFileInfo(file).absoluteFilePath());
}

QString fromProjectPath(const QString& projectFile, const QString& stored) {
  if (QFileInfo(stored).isAbsolute()) return stored;
  return QDir::cleanPath(QFileInfo(projectFile).absoluteDir().absoluteFilePath(stored));
}

}  // namespace powdertwin::gui
