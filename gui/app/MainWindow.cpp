// SPDX-License-Identifier: Apache-2.0
#include "gui/app/MainWindow.h"

#include <QAbstractItemModel>
#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QJsonArray>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolBar>

#include <algorithm>
#include <functional>
#include <stdexcept>

#include "gui/app/BackgroundTask.h"
#include "gui/app/ChartPanel.h"
#include "gui/app/ErrorDialog.h"
#include "gui/app/ProjectFile.h"
#include "gui/app/RecentFiles.h"
#include "gui/app/TableExport.h"
#include "gui/app/TimeLeft.h"
#include "gui/app/View.h"
#include "libanalysis/common/InputError.h"
#include "powdertwin/Version.h"

namespace powdertwin::gui {
namespace {

bool isProjectFile(const QString& path) {
  return QFileInfo(path).suffix().compare(kProjectSuffix, Qt::CaseInsensitive) == 0;
}

// Views keep absolute paths; the project stores them relative to itself: every "files" array
// (paths that must exist) and "folders" array (places written to, which may not exist yet), at
// any depth of a view's state (a calibration's form keeps its videos, its start and its folder).
QJsonValue mapPaths(const QJsonValue& value, const std::function<QString(const QString&)>& map) {
  if (value.isArray()) {
    QJsonArray out;
    for (const auto& entry : value.toArray()) out.append(mapPaths(entry, map));
    return out;
  }
  if (!value.isObject()) return value;
  QJsonObject state = value.toObject();
  for (auto it = state.begin(); it != state.end(); ++it) {
    if ((it.key() == QLatin1String("files") || it.key() == QLatin1String("folders")) && it.value().isArray()) {
      QJsonArray mapped;
      for (const auto& entry : it.value().toArray()) mapped.append(entry.isString() ? QJsonValue(map(entry.toString())) : entry);
      it.value() = mapped;
    } else {
      it.value() = mapPaths(it.value(), map);
    }
  }
  return state;
}

QJsonObject mapFiles(const QJsonObject& state, const std::function<QString(const QString&)>& map) {
  return mapPaths(state, map).toObject();
}

// The state without the "files" entries that no longer exist (a result folder deleted since),
// each appended to `missing`; the view then opens the rest.
QJsonValue withoutMissing(const QJsonValue& value, QStringList& missing) {
  if (value.isArray()) {
    QJsonArray out;
    for (const auto& entry : value.toArray()) out.append(withoutMissing(entry, missing));
    return out;
  }
  if (!value.isObject()) return value;
  QJsonObject state = value.toObject();
  for (auto it = state.begin(); it != state.end(); ++it) {
    if (it.key() == QLatin1String("files") && it.value().isArray()) {
      QJsonArray kept;
      for (const auto& entry : it.value().toArray()) {
        if (entry.isString() && !entry.toString().isEmpty() && !QFileInfo::exists(entry.toString())) missing << entry.toString();
        else kept.append(entry);
      }
      it.value() = kept;
    } else {
      it.value() = withoutMissing(it.value(), missing);
    }
  }
  return state;
}

// "…/gui/calibration.json (its folder …/gui no longer exists)".
QString describeMissing(const QString& path) {
  const QString folder = QFileInfo(path).absolutePath();
  if (!QFileInfo::exists(folder))
    return QObject::tr("%1 (its folder %2 no longer exists)").arg(QDir::toNativeSeparators(path), QDir::toNativeSeparators(folder));
  return QDir::toNativeSeparators(path);
}

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), task_(new BackgroundTask(this)), tabs_(new QTabWidget(this)) {
  setObjectName("mainWindow");
  tabs_->setObjectName("viewTabs");
  tabs_->setDocumentMode(true);
  setCentralWidget(tabs_);
  setAcceptDrops(true);
  resize(1280, 820);
  buildMenus();
  buildStatusBar();
  updateTitle();
}

MainWindow::~MainWindow() {
  task_->cancel();
  task_->waitForFinished();
}

void MainWindow::addView(View* view) {
  views_.append(view);
  tabs_->addTab(view, view->title());
  connect(view, &View::fileOpened, this, &MainWindow::noteOpened);
  connect(view, &View::contentChanged, this, [this] { setWindowModified(true); });
}

View* MainWindow::view(const QString& key) const {
  for (View* v : views_)
    if (v->key() == key) return v;
  return nullptr;
}

QStringList MainWindow::viewKeys() const {
  QStringList keys;
  for (View* v : views_) keys << v->key();
  return keys;
}

bool MainWindow::showView(const QString& key) {
  View* v = view(key);
  if (v) tabs_->setCurrentWidget(v);
  return v != nullptr;
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(QIcon::fromTheme("document-open"), tr("&Open…"), this, &MainWindow::onOpen);
  open->setShortcut(QKeySequence::Open);
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  recentMenu_->setObjectName("recentMenu");
  rebuildRecentMenu();
  file->addSeparator();
  QAction* openProj = file->addAction(tr("Open &Project…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open project"), QString(),
                                                      tr("PowderTwin projects (*.%1)").arg(kProjectSuffix));
    if (!path.isEmpty()) openProject(path);
  });
  Q_UNUSED(openProj);
  QAction* save = file->addAction(QIcon::fromTheme("document-save"), tr("&Save Project"), this,
                                  &MainWindow::onSaveProject);
  save->setShortcut(QKeySequence::Save);
  file->addAction(tr("Save Project &As…"), this, &MainWindow::onSaveProjectAs)->setShortcut(QKeySequence::SaveAs);
  file->addSeparator();
  QAction* plots = file->addAction(tr("Export &Plots (PNG + SVG)…"), this, &MainWindow::onExportPlots);
  QAction* tables = file->addAction(tr("Export &Tables (CSV)…"), this, &MainWindow::onExportTables);
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close)->setShortcut(QKeySequence::Quit);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About PowderTwin"), this, [this] {
    auto* box = new QMessageBox(QMessageBox::Information, tr("About PowderTwin"),
                                tr("<b>PowderTwin %1</b><br>Shear tests, drum videos and the DEM twin of both "
                                   "instruments for cathode powders.").arg(kVersion),
                                QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
  });

  QToolBar* bar = addToolBar(tr("Main"));
  bar->setObjectName("mainToolBar");
  bar->setMovable(false);
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  bar->addAction(open);
  bar->addAction(save);
  bar->addSeparator();
  bar->addAction(plots);
  bar->addAction(tables);
}

void MainWindow::buildStatusBar() {
  statusLabel_ = new QLabel(tr("Ready"), this);
  statusLabel_->setObjectName("statusLabel");
  progress_ = new QProgressBar(this);
  progress_->setObjectName("taskProgress");
  progress_->setMaximumWidth(260);
  progress_->setRange(0, 1000);
  progress_->setVisible(false);
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setObjectName("cancelButton");
  cancel_->setVisible(false);
  statusBar()->addWidget(statusLabel_, 1);
  timeLeft_ = new QLabel(this);
  timeLeft_->setObjectName("timeLeft");
  timeLeft_->setVisible(false);
  statusBar()->addPermanentWidget(timeLeft_);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);
  connect(cancel_, &QPushButton::clicked, task_, &BackgroundTask::cancel);
  connect(task_, &BackgroundTask::started, this, [this](const QString& title) {
    statusLabel_->setText(title + "…");
    jobClock_.start();
    timeLeft_->clear();
    timeLeft_->setVisible(false);
    progress_->setRange(0, 0);
    progress_->setVisible(true);
    cancel_->setVisible(true);
    cancel_->setEnabled(true);
  });
  connect(task_, &BackgroundTask::progressChanged, this, [this](double fraction, const QString& message) {
    if (fraction < 0) {
      progress_->setRange(0, 0);  // busy indicator
    } else {
      progress_->setRange(0, 1000);
      progress_->setValue(static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 1000));
    }
    const auto left = jobClock_.isValid() ? secondsLeft(jobClock_.elapsed() / 1000.0, fraction) : std::nullopt;
    if (left) timeLeft_->setText(timeLeftText(*left));
    timeLeft_->setVisible(left.has_value());
    if (!message.isEmpty()) statusLabel_->setText(message);
  });
  connect(task_, &BackgroundTask::succeeded, this, [this](const QString& title) {
    statusLabel_->setText(tr("%1: done").arg(title));
  });
  connect(task_, &BackgroundTask::cancelled, this, [this](const QString& title) {
    statusLabel_->setText(tr("%1: cancelled").arg(title));
  });
  connect(task_, &BackgroundTask::failed, this, [this](const QString& title, std::exception_ptr error) {
    statusLabel_->setText(tr("%1: failed").arg(title));
    showErrorFor(title, error);
  });
  connect(task_, &BackgroundTask::idle, this, [this] {
    progress_->setVisible(false);
    cancel_->setVisible(false);
    timeLeft_->setVisible(false);
    if (closeWhenIdle_) {
      // What the jobs finished lands in the project before the window goes.
      if (!projectPath_.isEmpty()) saveProjectAs(projectPath_);
      QMetaObject::invokeMethod(this, &QWidget::close, Qt::QueuedConnection);
    }
  });
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList files = RecentFiles().list();
  for (const QString& path : files) {
    recentMenu_->addAction(QDir::toNativeSeparators(path), this, [this, path] { openPaths({path}); });
  }
  if (files.isEmpty()) recentMenu_->addAction(tr("(none)"))->setEnabled(false);
  recentMenu_->addSeparator();
  recentMenu_->addAction(tr("Clear list"), this, [this] {
    RecentFiles().clear();
    rebuildRecentMenu();
  });
}

void MainWindow::noteOpened(const QString& path) {
  RecentFiles().add(path);
  rebuildRecentMenu();
}

void MainWindow::updateTitle() {
  const QString name = projectPath_.isEmpty() ? tr("Untitled project") : QFileInfo(projectPath_).fileName();
  setWindowTitle(QStringLiteral("%1[*] — PowderTwin %2").arg(name, kVersion));
}

void MainWindow::showErrorFor(const QString& action, std::exception_ptr error) {
  showError(this, describeError(error, action));
}

void MainWindow::openPaths(const QStringList& given) {
  // A folder stands for the files in it that a view opens, in name order (as on the CLI).
  QStringList paths;
  for (const QString& path : given) {
    const QFileInfo info(path);
    if (!info.isDir()) {
      paths << path;
      continue;
    }
    const QFileInfoList entries = QDir(path).entryInfoList(QDir::Files, QDir::Name);
    QStringList found;
    for (const QFileInfo& entry : entries)
      if (std::any_of(views_.begin(), views_.end(), [&](View* v) { return v->accepts(entry); }))
        found << entry.absoluteFilePath();
    if (found.isEmpty()) {
      showErrorFor(tr("Opening a folder"),
                   std::make_exception_ptr(InputError(path.toStdString(), "the folder holds no file a view opens")));
    }
    paths << found;
  }
  // Group files by view so several shear exports open side by side in one go.
  QList<QPair<View*, QStringList>> groups;
  for (const QString& path : paths) {
    const QFileInfo info(path);
    if (isProjectFile(path)) {
      openProject(path);
      continue;
    }
    if (!info.exists()) {
      showErrorFor(tr("Opening a file"),
                   std::make_exception_ptr(InputError(path.toStdString(), "the file does not exist")));
      RecentFiles().remove(path);
      rebuildRecentMenu();
      continue;
    }
    View* target = nullptr;
    View* current = qobject_cast<View*>(tabs_->currentWidget());
    if (current && current->accepts(info)) target = current;
    for (View* v : views_)
      if (!target && v->accepts(info)) target = v;
    if (!target) {
      showErrorFor(tr("Opening a file"),
                   std::make_exception_ptr(InputError(
                       path.toStdString(), "no view opens files of type '." + info.suffix().toStdString() +
                                               "' (shear-test exports: .csv .txt .tsv .dat; drum videos and "
                                               "images: .mp4 .avi .mov .png .bmp .jpg .tif; parameter sets: .json; calibrations: calibration.json; diagnoses: diagnosis.json; projects: .ptproj)")));
      continue;
    }
    auto it = std::find_if(groups.begin(), groups.end(), [target](const auto& g) { return g.first == target; });
    if (it == groups.end()) groups.append({target, {info.absoluteFilePath()}});
    else it->second.append(info.absoluteFilePath());
  }
  for (const auto& [target, files] : groups) {
    tabs_->setCurrentWidget(target);
    target->openFiles(files);
  }
}

void MainWindow::openProject(const QString& path) {
  try {
    const Project project = loadProject(path);
    QStringList gone;  // "Calibration: …" per file or folder of the project that is not there any more
    for (View* v : views_) {
      v->clear();
      if (project.views.contains(v->key())) {
        QStringList missing;
        const QJsonObject state = mapFiles(project.views.value(v->key()).toObject(),
                                           [&](const QString& stored) { return fromProjectPath(path, stored); });
        v->restoreState(withoutMissing(state, missing).toObject());
        for (const QString& m : missing) gone << tr("%1: %2").arg(v->title(), describeMissing(m));
      }
    }
    if (!gone.isEmpty())
      showErrorFor(tr("Opening the project"),
                   std::make_exception_ptr(InputError(
                       path.toStdString(), "the project refers to what no longer exists, and opened without it: " +
                                               gone.join("; ").toStdString())));
    projectPath_ = QFileInfo(path).absoluteFilePath();
    if (project.currentTab >= 0 && project.currentTab < tabs_->count()) tabs_->setCurrentIndex(project.currentTab);
    noteOpened(projectPath_);
    setWindowModified(false);
    updateTitle();
  } catch (...) {
    showErrorFor(tr("Opening the project"), std::current_exception());
  }
}

bool MainWindow::saveProjectAs(const QString& path) {
  QString target = path;
  if (QFileInfo(target).suffix().isEmpty()) target += QStringLiteral(".") + kProjectSuffix;
  try {
    Project project;
    project.currentTab = tabs_->currentIndex();
    for (View* v : views_) {
      project.views[v->key()] =
          mapFiles(v->saveState(), [&](const QString& file) { return toProjectPath(target, file); });
    }
    saveProject(project, target);
  } catch (...) {
    showErrorFor(tr("Saving the project"), std::current_exception());
    return false;
  }
  projectPath_ = QFileInfo(target).absoluteFilePath();
  noteOpened(projectPath_);
  setWindowModified(false);
  updateTitle();
  statusLabel_->setText(tr("Project saved to %1").arg(QDir::toNativeSeparators(projectPath_)));
  return true;
}

QStringList MainWindow::exportCurrentView(const QString& folder) {
  View* current = qobject_cast<View*>(tabs_->currentWidget());
  QStringList written;
  if (!current) return written;
  QDir dir(folder);
  for (ChartPanel* chart : current->charts()) {
    if (!chart->hasChart()) continue;
    for (const char* ext : {"png", "svg"}) {
      const QString path = dir.filePath(QStringLiteral("%1_%2.%3").arg(current->key(), chart->name(), ext));
      chart->exportTo(path);
      written << path;
    }
  }
  for (const NamedTable& table : current->tables()) {
    if (!table.model || table.model->rowCount() == 0) continue;
    const QString path = dir.filePath(QStringLiteral("%1_%2.csv").arg(current->key(), table.name));
    exportTableCsv(*table.model, path);
    written << path;
  }
  return written;
}

void MainWindow::onOpen() {
  QStringList filters;
  for (View* v : views_)
    if (!v->fileFilter().isEmpty()) filters << v->fileFilter();
  filters << tr("PowderTwin projects (*.%1)").arg(kProjectSuffix) << tr("All files (*)");
  const QStringList paths = QFileDialog::getOpenFileNames(this, tr("Open files"), QString(), filters.join(";;"));
  if (!paths.isEmpty()) openPaths(paths);
}

void MainWindow::onSaveProject() {
  if (projectPath_.isEmpty()) onSaveProjectAs();
  else saveProjectAs(projectPath_);
}

void MainWindow::onSaveProjectAs() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save project"), projectPath_,
                                                    tr("PowderTwin projects (*.%1)").arg(kProjectSuffix));
  if (!path.isEmpty()) saveProjectAs(path);
}

void MainWindow::onExportPlots() {
  const QString folder = QFileDialog::getExistingDirectory(this, tr("Export plots and tables into folder"));
  if (folder.isEmpty()) return;
  try {
    const QStringList written = exportCurrentView(folder);
    statusLabel_->setText(tr("Exported %n file(s) to %1", nullptr, static_cast<int>(written.size()))
                              .arg(QDir::toNativeSeparators(folder)));
  } catch (...) {
    showErrorFor(tr("Exporting plots"), std::current_exception());
  }
}

void MainWindow::onExportTables() {
  View* current = qobject_cast<View*>(tabs_->currentWidget());
  if (!current) return;
  for (const NamedTable& table : current->tables()) {
    if (!table.model || table.model->rowCount() == 0) continue;
    const QString path = QFileDialog::getSaveFileName(this, tr("Export table “%1”").arg(table.name),
                                                      table.name + ".csv", tr("CSV table (*.csv)"));
    if (path.isEmpty()) continue;
    try {
      exportTableCsv(*table.model, path);
    } catch (...) {
      showErrorFor(tr("Exporting a table"), std::current_exception());
    }
  }
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) {
    for (const QUrl& url : event->mimeData()->urls()) {
      if (url.isLocalFile()) {
        event->acceptProposedAction();
        return;
      }
    }
  }
}

void MainWindow::dropEvent(QDropEvent* event) {
  QStringList paths;
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile()) paths << url.toLocalFile();
  if (!paths.isEmpty()) {
    event->acceptProposedAction();
    openPaths(paths);
  }
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (task_->isRunning() && closeWhenIdle_) {
    event->ignore();  // it closes by itself once the job is done (or stopped)
    return;
  }
  if (task_->isRunning()) {
    // A long run or a calibration is not thrown away by a stray click: ask, without blocking.
    event->ignore();
    if (findChild<QMessageBox*>("closeQuestion")) return;
    auto* box = new QMessageBox(QMessageBox::Question, tr("A job is running"),
                                tr("“%1” is still running%2.").arg(task_->title(),
                                                                   timeLeft_->isVisible() ? " (" + timeLeft_->text() + ")" : QString()),
                                QMessageBox::NoButton, this);
    box->setObjectName("closeQuestion");
    box->setInformativeText(
        projectPath_.isEmpty()
            ? tr("Close the window once it is done, or stop it now and close (what it has not finished is lost)?")
            : tr("Close the window once it is done (the project is saved then), or stop it now and close (what it has "
                 "not finished is lost)?"));
    auto* wait = box->addButton(tr("Close when done"), QMessageBox::AcceptRole);
    wait->setObjectName("closeWhenDone");
    auto* stop = box->addButton(tr("Stop and close"), QMessageBox::DestructiveRole);
    stop->setObjectName("stopAndClose");
    auto* keep = box->addButton(tr("Keep working"), QMessageBox::RejectRole);
    keep->setObjectName("keepWorking");
    box->setDefaultButton(keep);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setWindowModality(Qt::WindowModal);
    connect(box, &QMessageBox::buttonClicked, this, [this, wait, stop](QAbstractButton* clicked) {
      if (clicked == wait) {
        closeWhenIdle_ = true;
        statusLabel_->setText(tr("The window closes when the running job is done"));
      } else if (clicked == stop) {
        closeWhenIdle_ = true;
        task_->cancel();
      }
    });
    box->open();
    return;
  }
  // Stop what still runs (nothing, unless the user chose to stop it): its results would land in
  // a window that is going away.
  task_->cancel();
  task_->waitForFinished();
  event->accept();
}

}  // namespace powdertwin::gui
