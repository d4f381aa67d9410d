#pragma once
// Drum view: rotating-drum videos and images.
#include "gui/app/View.h"

class QListWidget;

namespace powdertwin::gui {

class DrumView : public View {
  Q_OBJECT
 public:
  explicit DrumView(BackgroundTask& task, QWidget* parent = nullptr);

  QString title() const override { return tr("Drum"); }
  QString key() const override { return QStringLiteral("drum"); }
  QString fileFilter() const override;
  bool accepts(const QFileInfo& file) const override;
  void openFiles(const QStringList& paths) override;
  QStringList openFilesList() const override { return files_; }
  QJsonObject saveState() const override;
  void restoreState(const QJsonObject& state) override;
  void clear() override;

 private:
  QStringList files_;
  QListWidget* fileList_;
};

}  // namespace powdertwin::gui
