// SPDX-License-Identifier: Apache-2.0
#pragma once
// The project file (JSON): which files each view had open, its settings and its results, plus
// the program version that wrote it. Saved atomically (QSaveFile: temporary file, then rename).
#include <QJsonObject>
#include <QString>

namespace powdertwin::gui {

inline constexpr const char* kProjectFormat = "powdertwin-project";
inline constexpr int kProjectFormatVersion = 1;
inline constexpr const char* kProjectSuffix = "ptproj";

struct Project {
  QJsonObject views;  // view key -> that view's saveState()
  int currentTab = 0;
};

// Throws std::runtime_error naming the file when it cannot be written.
void saveProject(const Project& project, const QString& path);

// Throws powdertwin::InputError (file, line, column, problem) for a file that is not a project
// or is broken JSON.
Project loadProject(const QString& path);

// Paths are stored relative to the project file's folder so a project folder can be moved.
QString toProjectPath(const QString& projectFile, const QString& file);
QString fromProjectPath(const QString& projectFile, const QString& stored);

}  // namespace powdertwin::gui
