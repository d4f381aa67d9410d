// SPDX-License-Identifier: Apache-2.0
#pragma once
// One tab of the main window. Every view (Shear test, Drum, Simulation, and later Comparison
// and Diagnosis) offers the same few things, so the window can open files into it, save it
// into the project file, and export its plots and tables without knowing what it shows.
#include <QFileInfo>
#include <QJsonObject>
#include <QList>
#include <QString>
#include <QStringList>
#include <QWidget>

class QAbstractItemModel;

namespace powdertwin::gui {

class BackgroundTask;
class ChartPanel;

struct NamedTable {
  QString name;  // file-name stem for the CSV
  const QAbstractItemModel* model;
};

class View : public QWidget {
  Q_OBJECT
 public:
  View(BackgroundTask& task, QWidget* parent = nullptr) : QWidget(parent), task_(task) {}

  // The tab's label and the key of its section in the project file.
  virtual QString title() const = 0;
  virtual QString key() const = 0;
  // File-dialog filter of what this view opens ("Shear-test exports (*.csv *.txt)").
  virtual QString fileFilter() const { return {}; }
  // Whether a dropped or opened file belongs to this view.
  virtual bool accepts(const QFileInfo&) const { return false; }
  // Opens files (usually through the background task). Errors go to a dialog.
  virtual void openFiles(const QStringList&) {}
  // The files currently open, in order.
  virtual QStringList openFilesList() const { return {}; }

  // Project file: what is open, the settings, the results (results are informative; a
  // project reopens by reading the files again so what is shown always comes from the data).
  virtual QJsonObject saveState() const = 0;
  virtual void restoreState(const QJsonObject& state) = 0;
  virtual void clear() {}

  virtual QList<ChartPanel*> charts() const { return {}; }
  virtual QList<NamedTable> tables() const { return {}; }

 signals:
  // A file was opened successfully (for the recent-files list).
  void fileOpened(const QString& path);
  void contentChanged();

 protected:
  BackgroundTask& task() const { return task_; }

 private:
  BackgroundTask& task_;
};

}  // namespace powdertwin::gui
