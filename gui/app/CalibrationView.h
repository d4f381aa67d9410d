// SPDX-License-Identifier: Apache-2.0
#pragma once
// Calibration view: runs `powdertwin calibrate CONFIG --out DIR` on the background task (the
// library call the command line makes) and shows it as it goes — the table of trials filling in
// and the convergence plot — then the calibrated values with their 95 % intervals and the
// identifiability warnings in words; Cancel stops it with its trials kept for the next run.
// Opening a folder that holds a calibration.json, or the file itself, shows a finished one. The
// form beside it (CalibrationForm) builds a config from measurements and free parameters and
// runs it the same way.
#include <QString>

#include <nlohmann/json.hpp>
#include <vector>

#include "gui/app/View.h"

class QLabel;
class QTableWidget;

namespace powdertwin::gui {

class CalibrationForm;

class CalibrationView : public View {
  Q_OBJECT
 public:
  explicit CalibrationView(BackgroundTask& task, QWidget* parent = nullptr);

  QString title() const override { return tr("Calibration"); }
  QString key() const override { return QStringLiteral("calibration"); }
  QString fileFilter() const override;
  bool accepts(const QFileInfo& file) const override;
  void openFiles(const QStringList& paths) override;
  QStringList openFilesList() const override;
  QJsonObject saveState() const override;
  void restoreState(const QJsonObject& state) override;
  void clear() override;
  QList<ChartPanel*> charts() const override;
  QList<NamedTable> tables() const override;

  // Runs the calibration of a config into folder `out` (a run stopped there continues).
  void runConfig(const QString& config, const QString& out);
  // The result shown (null until one is done or open); the trials seen so far.
  const nlohmann::json& result() const { return result_; }
  int trialsShown() const;
  // The config form; its Run runs here.
  CalibrationForm* form() const { return form_; }

 private:
  struct TrialRow {
    int index = 0;
    std::vector<std::pair<std::string, double>> x;
    double objective = 0.0;
    double wallSeconds = 0.0;
    bool failed = false;
    std::string error, source;
  };
  void addTrial(const TrialRow& t);
  void clearResult();
  void show(const QString& path, nlohmann::json result);
  void redrawConvergence();

  QString path_;
  nlohmann::json result_;
  std::vector<double> objectives_;  // NaN for a failed trial
  CalibrationForm* form_;
  QLabel* fileLabel_;
  QLabel* summary_;
  QTableWidget* estimates_;
  QTableWidget* trials_;
  ChartPanel* convergence_;
};

}  // namespace powdertwin::gui
