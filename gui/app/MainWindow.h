// SPDX-License-Identifier: Apache-2.0
#pragma once
// The main window: one tab per view, files opened by dialog, drag and drop, the command line
// or the recent-files list, the project file, and the progress bar with its Cancel button for
// the one long job that may run at a time.
#include <QMainWindow>
#include <QElapsedTimer>
#include <QString>
#include <QStringList>

#include <exception>

class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QTabWidget;

namespace powdertwin::gui {

class BackgroundTask;
class View;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Adds a view as a new tab (the window takes ownership). Later views (comparison,
  // diagnosis) slot in here.
  void addView(View* view);
  QList<View*> views() const { return views_; }
  View* view(const QString& key) const;
  // Brings the view with this key to the front; false when there is none.
  bool showView(const QString& key);
  // The keys of the views there are, in tab order (--tab takes one of them).
  QStringList viewKeys() const;
  BackgroundTask& task() { return *task_; }

  // Routes each path to the view that opens it; project files load the project.
  void openPaths(const QStringList& paths);
  void openProject(const QString& path);
  // Returns false (after showing the error) when the project could not be written.
  bool saveProjectAs(const QString& path);
  const QString& projectPath() const { return projectPath_; }

  // Writes every plot of the current view as PNG and SVG, and every table as CSV, into folder.
  // Returns the files written.
  QStringList exportCurrentView(const QString& folder);

  void showErrorFor(const QString& action, std::exception_ptr error);

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  // With a job running the window asks first: keep working, close once it is done (the project,
  // when one is open, saved then), or stop it and close.
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildMenus();
  void buildStatusBar();
  void rebuildRecentMenu();
  void noteOpened(const QString& path);
  void updateTitle();
  void onOpen();
  void onSaveProject();
  void onSaveProjectAs();
  void onExportPlots();
  void onExportTables();

  BackgroundTask* task_;
  QTabWidget* tabs_;
  QList<View*> views_;
  QMenu* recentMenu_ = nullptr;
  QLabel* statusLabel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* timeLeft_ = nullptr;       // "about 2 min 10 s left", from the job's progress so far
  QElapsedTimer jobClock_;           // since the running job started
  bool closeWhenIdle_ = false;       // the user chose to close once the jobs are done
  QPushButton* cancel_ = nullptr;
  QString projectPath_;
};

// The standard window with the Shear test, Drum and Simulation views.
MainWindow* createMainWindow();

}  // namespace powdertwin::gui
