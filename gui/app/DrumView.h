// SPDX-License-Identifier: Apache-2.0
#pragma once
// Drum view: a rotating-drum video (or image sequence, or one averaged image) through the
// drum analysis of libanalysis — the same analyzeDrum() call as `powdertwin drum analyze`.
// Shows each frame with the detected drum, bed mask and free surface drawn over it, a
// scrubber and player, the centroid and angle over time, the time-averaged image, and the
// numbers of `powdertwin drum analyze`. The instrument (twin/Instrument.h) is chosen beside the
// recording, as `drum analyze --instrument` takes it: its radius gives the millimetre figures.
#include <QTimer>

#include <memory>
#include <vector>

#include "gui/app/View.h"
#include "libanalysis/drum/DrumAnalysis.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QTableWidget;
class QToolButton;

namespace powdertwin::gui {

class ChartPanel;
class DrumFrameView;
class InstrumentBox;
struct DrumRecording;
class ResultTable;

class DrumView : public View {
  Q_OBJECT
 public:
  explicit DrumView(BackgroundTask& task, QWidget* parent = nullptr);
  ~DrumView() override;

  QString title() const override { return tr("Drum"); }
  QString key() const override { return QStringLiteral("drum"); }
  QString fileFilter() const override;
  bool accepts(const QFileInfo& file) const override;
  void openFiles(const QStringList& paths) override;
  QStringList openFilesList() const override;
  QJsonObject saveState() const override;
  void restoreState(const QJsonObject& state) override;
  void clear() override;
  QList<ChartPanel*> charts() const override;
  QList<NamedTable> tables() const override;

  // For tests and scripting.
  int recordingCount() const { return static_cast<int>(recordings_.size()); }
  const drum::DrumAnalysis* currentAnalysis() const;
  void showFrame(int index);
  void setShowAverage(bool average);
  int currentFrame() const { return frame_; }

  // The analysis options the settings panel describes (what the CLI's flags set).
  drum::DrumAnalysisOptions options() const;

 private:
  // asSet: with the settings as they are (Analyse again); else the speed from the file's name
  // when it gives one.
  void analyse(const QString& path, bool asSet);
  void addRecording(std::shared_ptr<DrumRecording> recording);
  void selectRecording(int index);
  void fillResults();
  void fillPerFrame();
  void togglePlay();

  std::vector<std::shared_ptr<DrumRecording>> recordings_;
  int current_ = -1;
  int frame_ = 0;
  bool average_ = false;

  QComboBox* recordingCombo_;
  InstrumentBox* instrument_;
  QDoubleSpinBox* rpm_;
  QDoubleSpinBox* radiusMm_;
  QComboBox* polarity_;
  QDoubleSpinBox* angleWindow_;
  QPushButton* reanalyse_;
  ResultTable* results_;
  QTableWidget* perFrame_;
  DrumFrameView* frameView_;
  QSlider* slider_;
  QToolButton* play_;
  QComboBox* display_;
  QLabel* frameLabel_;
  ChartPanel* centroidChart_;
  ChartPanel* angleChart_;
  QTimer player_;
};

}  // namespace powdertwin::gui
