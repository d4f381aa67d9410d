// SPDX-License-Identifier: Apache-2.0
#pragma once
// The drum page of the Compare view: a lab video and a twin run of the same rpm, both analysed
// by analyzeDrum with the options of `powdertwin drum compare` (the rpm from a '<N>rpm' token in
// each file name), shown side by side on one frame slider, with the overlay of libanalysis's
// overlayBeds (experiment light gray, simulation black, as the paper's Figures 8-10), the
// deviations of compareDrums (Tables 5-7) and the centroid and angle of both over time.
//
// *Run twin…* runs the drum twin with the Simulation tab's parameter set at the lab video's rpm,
// through a camera matched to the lab video (twin::matchedCamera, what `sim drum --match`
// uses), into a video file; the simulation side and the chart fill in as its frames come, and
// once the video is whole it is analysed like an opened one.
//
// The instrument (twin/Instrument.h, chosen on the page as `drum compare --instrument` takes it)
// gives the image difference of the two (drum/ImageDifference.h, the publishers' comparison of a
// photograph with a residence picture: image_difference_mm2), shown beside the other deviations;
// when the experiment is a single picture (a GranuDrum photograph) the overlay shows the two
// pictures that comparison binarised, inside its mask.
#include <QImage>
#include <QJsonObject>
#include <QList>
#include <QString>
#include <QStringList>
#include <QWidget>

#include <functional>
#include <memory>
#include <optional>

#include "gui/app/SimulationView.h"
#include "gui/app/View.h"
#include "libanalysis/drum/DrumComparison.h"
#include "libanalysis/drum/ImageDifference.h"

class QComboBox;
class QLabel;
class QPushButton;
class QSlider;
class QTableWidget;

namespace powdertwin::gui {

class BackgroundTask;
class ChartPanel;
class DrumFrameView;
struct DrumRecording;
class InstrumentBox;

class DrumComparePanel : public QWidget {
  Q_OBJECT
 public:
  enum class Side { Experiment, Simulation };
  // Where "Run twin…" takes its parameter set and drum conditions from.
  using TwinSettingsSource = std::function<DrumRunSettings()>;

  explicit DrumComparePanel(BackgroundTask& task, QWidget* parent = nullptr);
  ~DrumComparePanel() override;

  // The first file is the experiment unless one is open; then each is the simulation.
  void openFiles(const QStringList& paths);
  void open(const QString& path, Side side);
  QStringList openFilesList() const;
  QJsonObject saveState() const;
  void restoreState(const QJsonObject& state);
  void clear();
  ChartPanel* chart() const { return chart_; }
  QTableWidget* deviationTable() const { return deviations_; }

  void setTwinSettingsSource(TwinSettingsSource source) { twinSettings_ = std::move(source); }
  // Runs the twin matched to the open experiment into videoPath (.mp4, .mkv or .avi).
  void runTwin(const QString& videoPath);
  bool twinRunning() const { return twinRunning_; }
  // The settings a twin run would take now (rpm from the lab video's name).
  DrumRunSettings twinSettings() const;

  // For tests and scripting.
  const std::optional<drum::DrumComparison>& comparison() const { return comparison_; }
  // The image difference of the two open files (none while a twin runs or when one is missing).
  const std::optional<drum::ImageDifference>& imageDifference() const { return imageDifference_; }
  InstrumentBox* instrumentBox() const { return instrument_; }
  const DrumRecording* experiment() const { return experiment_.get(); }
  // The simulation shown: the live twin while it runs, else the opened or finished video.
  const DrumRecording* simulation() const;
  void showFrame(int index);
  void setShowAverage(bool average);
  int currentFrame() const { return frame_; }
  // The simulation's frame shown beside the experiment's current one (-1 when none).
  int simulationFrame() const { return simulationFrameFor(frame_); }
  // The overlay panel's picture (overlayBeds of the two masks shown).
  const QImage& overlayImage() const { return overlayImage_; }

 signals:
  void fileOpened(const QString& path);
  void contentChanged();

 private:
  void chooseFile(Side side);
  void chooseTwinVideo();
  void set(std::shared_ptr<const DrumRecording> recording, Side side);
  void showLive(std::shared_ptr<const DrumRecording> live);
  void refresh();
  void fillTable();
  void updateChart();
  int frameCount() const;
  int simulationFrameFor(int experimentFrame) const;

  BackgroundTask& task_;
  TwinSettingsSource twinSettings_;
  std::shared_ptr<const DrumRecording> experiment_, simulation_, live_;
  std::optional<drum::DrumComparison> comparison_;
  std::optional<drum::ImageDifference> imageDifference_;
  QString imageProblem_;  // why there is no image difference of two open files
  bool twinRunning_ = false;
  QString twinNote_;  // the speed and camera the running twin took
  bool average_ = false;
  int frame_ = 0;
  QImage overlayImage_;

  QLabel* experimentLabel_;
  QLabel* simulationLabel_;
  InstrumentBox* instrument_;
  QPushButton* runTwin_;
  QLabel* summary_;
  DrumFrameView* experimentView_;
  DrumFrameView* simulationView_;
  DrumFrameView* overlayView_;
  QSlider* slider_;
  QLabel* frameLabel_;
  QComboBox* display_;
  QTableWidget* deviations_;
  ChartPanel* chart_;
};

}  // namespace powdertwin::gui
