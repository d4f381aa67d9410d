#include "gui/app/ShearView.h"

#include <QJsonArray>
#include <QListWidget>
#include <QVBoxLayout>

namespace powdertwin::gui {

ShearView::ShearView(BackgroundTask& task, QWidget* parent) : View(task, parent), fileList_(new QListWidget(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(fileList_);
}

QString ShearView::fileFilter() const { return tr("Shear-test exports (*.csv *.txt *.tsv *.dat)"); }

bool ShearView::accepts(const QFileInfo& file) const {
  const QString ext = file.suffix().toLower();
  return ext == "csv" || ext == "txt" || ext == "tsv" || ext == "dat";
}

void ShearView::openFiles(const QStringList& paths) {
  for (const QString& p : paths) {
    files_ << p;
    fileList_->addItem(QFileInfo(p).fileName());
    emit fileOpened(p);
  }
}

QJsonObject ShearView::saveState() const {
  QJsonObject state;
  state["files"] = QJsonArray::fromStringList(files_);
  return state;
}

void ShearView::restoreState(const QJsonObject& state) {
  QStringList files;
  for (const auto& f : state.value("files").toArray()) files << f.toString();
  openFiles(files);
}

void ShearView::clear() {
  files_.clear();
  fileList_->clear();
}

}  // namespace powdertwin::gui
