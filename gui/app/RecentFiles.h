// SPDX-License-Identifier: Apache-2.0
#pragma once
// The recent-files list, kept in QSettings so it survives restarts.
#include <QString>
#include <QStringList>

namespace powdertwin::gui {

class RecentFiles {
 public:
  static constexpr int kMaxEntries = 10;

  QStringList list() const;
  // Moves path to the top (absolute path), dropping duplicates and the oldest beyond the limit.
  void add(const QString& path);
  void remove(const QString& path);
  void clear();
};

}  // namespace powdertwin::gui
