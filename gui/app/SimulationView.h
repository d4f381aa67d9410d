// SPDX-License-Identifier: Apache-2.0
#pragma once
// Simulation view: the drum twin (libanalysis/twin/DrumTwin, what `powdertwin sim drum` runs).
// An editor of the parameter set and the drum conditions with validation, a live end view of
// the particles coloured by speed, the simulated time and particle-steps per second while it
// runs, Cancel, and saving the run as HDF5 + XDMF and the parameters as a parameter set.
#include <QElapsedTimer>
#include <QList>
#include <QTemporaryDir>

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "gui/app/View.h"
#include "libanalysis/params/ParameterSet.h"
#include "libanalysis/twin/DrumTwin.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QListWidget;
class QPushButton;
class QSpinBox;

namespace powdertwin::gui {

class ParticleEndView;
struct EndViewParticle;

// What one drum run needs: the parameter set, the drum and its run, the trajectory's frames.
struct DrumRunSettings {
  params::ParameterSet set = params::plainModel();
  twin::DrumConditions conditions{.spinUp = 0.0, .record = 1.0};
  double frameInterval = 0.01;  // s between trajectory frames
};

class SimulationView : public View {
  Q_OBJECT
 public:
  explicit SimulationView(BackgroundTask& task, QWidget* parent = nullptr);
  ~SimulationView() override;

  QString title() const override { return tr("Simulation"); }
  QString key() const override { return QStringLiteral("simulation"); }
  QJsonObject saveState() const override;
  void restoreState(const QJsonObject& state) override;

  // The editor's current settings; setSettings fills the editor.
  DrumRunSettings settings() const;
  void setSettings(const DrumRunSettings& s);
  // Empty when the settings can run; else what is wrong (also shown under the editor).
  QString validationMessage() const { return validation_; }

  void run();
  bool isRunning() const { return running_; }
  bool hasResult() const { return result_ != nullptr; }
  // Simulated time and steps of the run in progress or the last one.
  double simulatedTime() const { return liveTime_; }
  long long stepsDone() const { return liveSteps_; }
  // Writes the last completed run to path (.h5) and the XDMF file beside it, atomically, and
  // lists it among the saved runs (which the project keeps). Throws on failure. Returns the XDMF
  // path.
  QString saveRun(const QString& path);
  // The runs saved (their .h5 files), oldest first, with what each run gave.
  struct SavedRun {
    QString file;
    qint64 particles = 0, steps = 0, frames = 0;
    double time = 0.0, angleDeg = 0.0;
  };
  const QList<SavedRun>& savedRuns() const { return savedRuns_; }

 signals:
  void runFinished(bool completed);

 private:
  struct Result;
  struct Field;

  void buildEditor(QFormLayout* geometry, QFormLayout* particles, QFormLayout* contact, QFormLayout* drag,
                   QFormLayout* runForm);
  void validate();
  void listSavedRuns();
  void showLive(const std::vector<EndViewParticle>& particles, double time, long long steps, double pps,
                const QString& phase);

  std::vector<std::unique_ptr<Field>> fields_;
  QComboBox* rollingModel_;
  QComboBox* airFrame_;
  DrumRunSettings base_;  // what the editor does not show (a size distribution, wall pairs' other values)
  QSpinBox* seed_;
  QSpinBox* threads_;
  QCheckBox* forceDt_;
  QLabel* derived_;
  QLabel* validationLabel_;
  QLabel* stats_;
  QListWidget* savedList_;
  QList<SavedRun> savedRuns_;
  QPushButton* run_;
  QPushButton* save_;
  QPushButton* saveParams_;
  ParticleEndView* endView_;

  QString validation_;
  bool running_ = false;
  double liveTime_ = 0.0;
  long long liveSteps_ = 0;
  std::shared_ptr<const Result> result_;
  QTemporaryDir scratch_;  // trajectories of runs not saved yet
  int runCounter_ = 0;
};

}  // namespace powdertwin::gui
