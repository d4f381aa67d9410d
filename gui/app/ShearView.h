#pragma once
// Shear test view: ring shear tester exports (RST-01) evaluated into yield loci.
#include "gui/app/View.h"

class QListWidget;

namespace powdertwin::gui {

class ShearView : public View {
  Q_OBJECT
 public:
  explicit ShearView(BackgroundTask& task, QWidget* parent = nullptr);

  QString title() const override { return tr("Shear test"); }
  QString key() const override { return QStringLiteral("shear"); }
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
