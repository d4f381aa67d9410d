#include "gui/app/DrumView.h"

#include <QJsonArray>
#include <QListWidget>
#include <QVBoxLayout>

namespace powdertwin::gui {

DrumView::DrumView(BackgroundTask& task, QWidget* parent) : View(task, parent), fileList_(new QListWidget(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(fileList_);
}

QString DrumView::fileFilter() const { return tr("Drum videos and images (*.mp4 *.avi *.mov *.mkv *.png *.bmp *.jpg *.jpeg *.tif *.tiff)"); }

bool DrumView::accepts(const QFileInfo& file) const {
  const QString ext = file.suffix().toLower();
  return QStringList{"mp4", "avi", "mov", "mkv", "png", "bmp", "jpg", "jpeg", "tif", "tiff"}.contains(ext);
}

void DrumView::openFiles(const QStringList& paths) {
  for (const QString& p : paths) {
    files_ << p;
    fileList_->addItem(QFileInfo(p).fileName());
    emit fileOpened(p);
  }
}

QJsonObject DrumView::saveState() const {
  QJsonObject state;
  state["files"] = QJsonArray::fromStringList(files_);
  return state;
}

void DrumView::restoreState(const QJsonObject& state) {
  QStringList files;
  for (const auto& f : state.value("files").toArray()) files << f.toString();
  openFiles(files);
}

void DrumView::clear() {
  files_.clear();
  fileList_->clear();
}

}  // namespace powdertwin::gui
