// SPDX-License-Identifier: Apache-2.0
#pragma once
// Diagnosis view: the result of `powdertwin diagnose CONFIG --out DIR` (DIR/diagnosis.json, the
// same JSON as `--json`): the verdict — which effect the model lacked, or none — with the fitted
// parameter and its interval, the error before and after overall and per condition (the paper's
// Tables 5-7), the candidate effects with their scores, the residual features of the starting
// model with their noise, and the overlays found beside it or one folder up (overlay_*.png, where
// `tools/run demo` draws them). Opening a folder that
// holds a diagnosis.json, or the file itself, shows it. *Export report…* writes all of it as one
// self-contained HTML page (DiagnosisReport).
#include <QString>

#include <nlohmann/json.hpp>

#include "gui/app/View.h"

class QCheckBox;
class QLabel;
class QPushButton;
class QScrollArea;
class QTableWidget;
class QTabWidget;
class QVBoxLayout;

namespace powdertwin::gui {

class DiagnosisView : public View {
  Q_OBJECT
 public:
  explicit DiagnosisView(BackgroundTask& task, QWidget* parent = nullptr);

  QString title() const override { return tr("Diagnosis"); }
  QString key() const override { return QStringLiteral("diagnosis"); }
  QString fileFilter() const override;
  bool accepts(const QFileInfo& file) const override;
  void openFiles(const QStringList& paths) override;
  QStringList openFilesList() const override;
  QJsonObject saveState() const override;
  void restoreState(const QJsonObject& state) override;
  void clear() override;
  QList<NamedTable> tables() const override;

  // The result shown (null until one is open).
  const nlohmann::json& result() const { return result_; }

  // Runs the diagnosis of a config (the calibrate/diagnose format) into folder `out` on the
  // background task, as `powdertwin diagnose CONFIG --out OUT --effects ...` does, trying the
  // effects ticked; the result is shown when it is done. A run stopped with Cancel keeps its
  // histories in OUT/history and continues from them when run again.
  void runConfig(const QString& config, const QString& out);
  // The effects to try (names of the library); the rest are unticked.
  void setEffects(const QStringList& names);
  QStringList effects() const;
  // Writes the report of the diagnosis shown (HTML, the overlays embedded), atomically; throws
  // when there is none or it cannot be written.
  void exportReport(const QString& path) const;

 private:
  void show(const QString& path, nlohmann::json result);

  QString path_;
  nlohmann::json result_;
  QStringList overlayFiles_;  // the overlays shown
  QList<QCheckBox*> effectBoxes_;
  QLabel* fileLabel_;
  QPushButton* exportReport_;
  QLabel* verdict_;
  QTabWidget* pages_;
  QTableWidget* perCondition_;
  QTableWidget* candidates_;
  QTableWidget* residual_;
  QWidget* overlays_;
  QVBoxLayout* overlayList_;
};

}  // namespace powdertwin::gui
