// SPDX-License-Identifier: Apache-2.0
#include "gui/app/RecentFiles.h"

#include <QFileInfo>
#include <QSettings>

namespace powdertwin::gui {
namespace {
const char* const kKey = "recentFiles";
}

QStringList RecentFiles::list() const { return QSettings().value(kKey).toStringList(); }

void RecentFiles::add(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList files = list();
  files.removeAll(absolute);
  files.prepend(absolute);
  while (files.size() > kMaxEntries) files.removeLast();
  QSettings().setValue(kKey, files);
}

void RecentFiles::remove(const QString& path) {
  QStringList files = list();
  files.removeAll(QFileInfo(path).absoluteFilePath());
  QSettings().setValue(kKey, files);
}

void RecentFiles::clear() { QSettings().remove(kKey); }

}  // namespace powdertwin::gui
