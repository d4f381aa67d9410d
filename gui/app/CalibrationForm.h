// SPDX-License-Identifier: Apache-2.0
#pragma once
// The config of a calibration put together in the Calibration tab instead of a text editor: the
// measurements (drum videos and time-averaged photographs with the rpm each was recorded at, the
// drum instrument they were made in, ring shear exports), the starting
// parameter set (a file, or the set the Parameters tab holds), the free parameters with their
// bounds (names from the library's params::parameterCatalogue), the budget, the simulations at
// once and the drum runs' spin-up and recorded time. Every change is checked by the library's own
// reading of a config (calibration::calibrationConfigFromJson), whose message is shown and keeps
// Run disabled. Run writes the config into the result folder (config.json, atomically) and hands
// it to the view, which runs it as `powdertwin calibrate DIR/config.json --out DIR` does.
// Opening a config fills the form; keys the form does not show (scene, cell, weights, fixed, seed)
// are kept as they were.
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <QWidget>

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>

#include "libanalysis/params/ParameterSet.h"

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace powdertwin::gui {

class InstrumentBox;

class CalibrationForm : public QWidget {
  Q_OBJECT
 public:
  // The parameter set another tab holds, when it holds a valid one.
  using StartSetSource = std::function<std::optional<params::ParameterSet>()>;

  explicit CalibrationForm(QWidget* parent = nullptr);
  void setStartSetSource(StartSetSource source) { startSource_ = std::move(source); }

  // Fills the form from a config file; throws the library's InputError when it does not read.
  void loadConfig(const QString& path);
  // Drum videos and photographs (the rpm from a '<N>rpm' token of the name, editable; a picture
  // goes into the config's "photographs", a video into its "videos") and shear exports.
  void addVideos(const QStringList& files);
  void addExports(const QStringList& files);
  void setStartFile(const QString& path);
  // Takes a copy of the Parameters tab's set as the start; false (the reason shown) without one.
  bool takeStartSetFromSource();
  // A row of the free-parameter table, by default over the name's whole physical range.
  void addFreeParameter(const QString& name);
  void setOutFolder(const QString& folder);

  // Empty when the form can run; else the library's message for the config it makes.
  QString problem() const { return problem_; }
  // The config the form makes (absolute paths; bounds that are no numbers go in as text, for the
  // library's reading to name).
  nlohmann::json configJson() const;
  // Writes DIR/config.json (and DIR/start.json when the start is the Parameters tab's set),
  // atomically; returns the config's path. Throws when the form cannot run or a write fails.
  QString writeConfig();

  QJsonObject saveState() const;
  void restoreState(const QJsonObject& state);
  void clear();

 signals:
  // Run was pressed and the config written: the view runs it into `out`.
  void runRequested(const QString& config, const QString& out);

 private:
  void addVideo(const QString& file, const QString& rpm);
  void addFreeRow(const QString& name, const QString& lower, const QString& upper);
  void takeStartDefaults();
  void useStartSet(const params::ParameterSet& set);
  QString startPath() const;
  QString configPath() const;
  void check();

  StartSetSource startSource_;
  std::optional<params::ParameterSet> startSet_;  // the Parameters tab's set, when taken
  QTemporaryDir scratch_;                         // that set as a file, for the checks
  nlohmann::json extra_ = nlohmann::json::object();  // an opened config's keys the form keeps
  QString problem_;
  bool filling_ = false;

  InstrumentBox* instrument_;
  QTableWidget* videos_;
  QListWidget* exports_;
  QLineEdit* start_;
  QLabel* startNote_;
  QTableWidget* free_;
  QSpinBox* budget_;
  QSpinBox* parallel_;
  QDoubleSpinBox* spinUp_;
  QDoubleSpinBox* record_;
  QLineEdit* out_;
  QLabel* status_;
  QPushButton* run_;
};

}  // namespace powdertwin::gui
