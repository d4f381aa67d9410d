// SPDX-License-Identifier: Apache-2.0
#include "gui/app/DrumView.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

#include "gui/app/BackgroundTask.h"
#include "gui/app/ChartPanel.h"
#include "gui/app/DrumFrameView.h"
#include "gui/app/DrumRecording.h"
#include "gui/app/EmptyHint.h"
#include "gui/app/InstrumentBox.h"
#include "gui/app/QtJson.h"
#include "gui/app/Quantity.h"
#include "gui/app/ResultTable.h"
#include "gui/charts/DrumCharts.h"
#include "libanalysis/drum/RecordingName.h"
#include "libanalysis/twin/Instrument.h"

namespace powdertwin::gui {

DrumView::DrumView(BackgroundTask& task, QWidget* parent) : View(task, parent) {
  // Left: recording, settings and results.
  recordingCombo_ = new QComboBox;
  recordingCombo_->setObjectName("drumRecording");
  instrument_ = new InstrumentBox;
  instrument_->setObjectName("drumInstrument");
  instrument_->setToolTip(tr("The drum the recordings were made in, as drum analyze --instrument takes it: its inner "
                             "radius gives the millimetre figures and the Froude number"));
  rpm_ = new QDoubleSpinBox;
  rpm_->setObjectName("drumRpm");
  rpm_->setRange(0, 500);
  rpm_->setDecimals(1);
  rpm_->setSuffix(" rpm");
  rpm_->setSpecialValueText(tr("unknown"));
  rpm_->setToolTip(tr("Drum speed of the recording shown, for the Froude number and flow regime: a file opens with the "
                      "speed its name gives (\"…_45rpm.bmp\", as powdertwin drum analyze reads it), else with this one; "
                      "change it and Analyse again to correct it"));
  radiusMm_ = new QDoubleSpinBox;
  radiusMm_->setObjectName("drumRadiusMm");
  radiusMm_->setRange(0, 2000);
  radiusMm_->setDecimals(2);
  radiusMm_->setValue(twin::defaultInstrument().radius * 1e3);
  radiusMm_->setSuffix(" mm");
  radiusMm_->setSpecialValueText(tr("unknown"));
  radiusMm_->setToolTip(tr("Inner drum radius, for the Froude number and millimetre output: the instrument's "
                            "unless changed here"));
  polarity_ = new QComboBox;
  polarity_->setObjectName("drumPolarity");
  polarity_->addItem(tr("Automatic"), int(drum::BedPolarity::Auto));
  polarity_->addItem(tr("Dark bed on light drum"), int(drum::BedPolarity::DarkOnLight));
  polarity_->addItem(tr("Light bed on dark drum"), int(drum::BedPolarity::LightOnDark));
  angleWindow_ = new QDoubleSpinBox;
  angleWindow_->setObjectName("drumAngleWindow");
  angleWindow_->setRange(10, 100);
  angleWindow_->setDecimals(0);
  angleWindow_->setValue(50);
  angleWindow_->setSuffix(tr(" % of D"));
  angleWindow_->setToolTip(tr("Central part of the diameter over which the surface line is fitted"));
  reanalyse_ = new QPushButton(tr("Analyse again"));
  reanalyse_->setObjectName("drumReanalyse");
  reanalyse_->setEnabled(false);

  auto* settings = new QGroupBox(tr("Analysis settings"));
  auto* form = new QFormLayout(settings);
  form->addRow(tr("Instrument"), instrument_);
  form->addRow(tr("Recording"), recordingCombo_);
  form->addRow(tr("Drum speed"), rpm_);
  form->addRow(tr("Drum radius"), radiusMm_);
  form->addRow(tr("Bed"), polarity_);
  form->addRow(tr("Angle window"), angleWindow_);
  form->addRow(reanalyse_);

  results_ = new ResultTable;
  results_->setObjectName("drumResults");
  addEmptyHint(results_, tr("<b>No drum recording open.</b><br>Open a drum video, an image sequence or a photograph "
                            "(File ▸ Open…, or drop it on the window). A speed in its name (\"exp_44rpm.mp4\") is "
                            "taken as the drum speed."));
  perFrame_ = new QTableWidget(0, 8);
  perFrame_->setObjectName("drumPerFrame");
  perFrame_->setHorizontalHeaderLabels({tr("Time [s]"), tr("Centroid x [px]"), tr("Centroid y [px]"),
                                        tr("Centroid x [R]"), tr("Centroid y [R]"), tr("Fill [%]"),
                                        tr("Angle [°]"), tr("Flowing angle [°]")});
  perFrame_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  perFrame_->setAlternatingRowColors(true);
  perFrame_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  auto* tables = new QTabWidget;
  tables->addTab(results_, tr("Results"));
  tables->addTab(perFrame_, tr("Per frame"));

  auto* left = new QWidget;
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  leftLayout->addWidget(settings);
  leftLayout->addWidget(tables, 1);

  // Centre: the frame with overlays, and the player.
  frameView_ = new DrumFrameView;
  frameView_->setObjectName("drumFrame");
  play_ = new QToolButton;
  play_->setObjectName("drumPlay");
  play_->setText(tr("▶ Play"));
  play_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  slider_ = new QSlider(Qt::Horizontal);
  slider_->setObjectName("drumFrameSlider");
  slider_->setEnabled(false);
  frameLabel_ = new QLabel(tr("no recording"));
  frameLabel_->setMinimumWidth(150);
  display_ = new QComboBox;
  display_->setObjectName("drumDisplay");
  display_->addItem(tr("Frame with detection"));
  display_->addItem(tr("Time-averaged image"));
  auto* playerRow = new QHBoxLayout;
  playerRow->addWidget(play_);
  playerRow->addWidget(slider_, 1);
  playerRow->addWidget(frameLabel_);
  playerRow->addWidget(display_);
  auto* centre = new QWidget;
  auto* centreLayout = new QVBoxLayout(centre);
  centreLayout->setContentsMargins(0, 0, 0, 0);
  centreLayout->addWidget(frameView_, 1);
  centreLayout->addLayout(playerRow);

  // Right: the time series.
  centroidChart_ = new ChartPanel("centroid");
  angleChart_ = new ChartPanel("angle");
  angleChart_->setEmptyText(tr("The dynamic angle of repose over time shows here once a drum video is open."));
  centroidChart_->setEmptyText(tr("The bed centroid over time shows here once a drum video is open."));
  auto* right = new QSplitter(Qt::Vertical);
  right->addWidget(angleChart_);
  right->addWidget(centroidChart_);

  auto* splitter = new QSplitter(Qt::Horizontal);
  splitter->addWidget(left);
  splitter->addWidget(centre);
  splitter->addWidget(right);
  splitter->setStretchFactor(0, 0);
  splitter->setStretchFactor(1, 3);
  splitter->setStretchFactor(2, 2);
  splitter->setSizes({330, 560, 420});
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->addWidget(splitter);

  connect(slider_, &QSlider::valueChanged, this, &DrumView::showFrame);
  connect(play_, &QToolButton::clicked, this, &DrumView::togglePlay);
  connect(display_, &QComboBox::currentIndexChanged, this, [this](int i) { setShowAverage(i == 1); });
  connect(recordingCombo_, &QComboBox::currentIndexChanged, this, &DrumView::selectRecording);
  // Another instrument: its radius, and the recording shown analysed again with it.
  connect(instrument_, &QComboBox::currentIndexChanged, this, [this] {
    if (const twin::Instrument* i = instrument_->instrument()) radiusMm_->setValue(i->radius * 1e3);
    if (current_ >= 0) analyse(recordings_[static_cast<std::size_t>(current_)]->path, true);
  });
  connect(reanalyse_, &QPushButton::clicked, this, [this] {
    if (current_ >= 0) analyse(recordings_[static_cast<std::size_t>(current_)]->path, true);
  });
  connect(&player_, &QTimer::timeout, this, [this] {
    if (slider_->maximum() <= 0) return;
    slider_->setValue(slider_->value() >= slider_->maximum() ? 0 : slider_->value() + 1);
  });
}

DrumView::~DrumView() { player_.stop(); }

QString DrumView::fileFilter() const { return drumRecordingFilter(); }

bool DrumView::accepts(const QFileInfo& file) const { return isDrumRecordingFile(file); }

QStringList DrumView::openFilesList() const {
  QStringList files;
  for (const auto& r : recordings_) files << r->path;
  return files;
}

drum::DrumAnalysisOptions DrumView::options() const {
  drum::DrumAnalysisOptions o;
  if (rpm_->value() > 0) o.rpm = rpm_->value();
  if (radiusMm_->value() > 0) o.radiusM = radiusMm_->value() / 1000.0;
  o.bed.polarity = static_cast<drum::BedPolarity>(polarity_->currentData().toInt());
  o.windows.angleWindow = angleWindow_->value() / 100.0;
  return o;
}

void DrumView::openFiles(const QStringList& paths) {
  for (const QString& path : paths) analyse(path, false);
}

void DrumView::analyse(const QString& path, bool asSet) {
  drum::DrumAnalysisOptions base = options();
  // A file opens with the speed its name gives, as `powdertwin drum analyze` reads it; "Analyse
  // again" takes the speed as set.
  if (!asSet) {
    if (const auto rpm = drum::rpmFromFileName(path.toStdString())) base.rpm = rpm;
  }
  task().start(tr("Analysing %1").arg(QFileInfo(path).fileName()), [this, path, base](TaskContext& context) {
    std::shared_ptr<DrumRecording> recording = loadDrumRecording(path, base, context);
    return std::function<void()>([this, recording] { addRecording(recording); });
  });
}

void DrumView::addRecording(std::shared_ptr<DrumRecording> recording) {
  // Analysing a file again replaces its earlier result.
  auto same = std::find_if(recordings_.begin(), recordings_.end(),
                           [&](const auto& r) { return r->path == recording->path; });
  int index;
  if (same != recordings_.end()) {
    *same = recording;
    index = static_cast<int>(same - recordings_.begin());
  } else {
    recordings_.push_back(recording);
    index = static_cast<int>(recordings_.size()) - 1;
    const QSignalBlocker block(recordingCombo_);
    recordingCombo_->addItem(QFileInfo(recording->path).fileName(), recording->path);
  }
  {
    const QSignalBlocker block(recordingCombo_);
    recordingCombo_->setCurrentIndex(index);
  }
  selectRecording(index);
  emit fileOpened(recording->path);
  emit contentChanged();
}

const drum::DrumAnalysis* DrumView::currentAnalysis() const {
  if (current_ < 0) return nullptr;
  return &recordings_[static_cast<std::size_t>(current_)]->analysis;
}

void DrumView::selectRecording(int index) {
  player_.stop();
  play_->setText(tr("▶ Play"));
  current_ = index;
  if (index < 0 || index >= static_cast<int>(recordings_.size())) {
    current_ = -1;
    results_->clearRows();
    perFrame_->setRowCount(0);
    centroidChart_->setFactory({});
    angleChart_->setFactory({});
    frameView_->clearFrame();
    slider_->setEnabled(false);
    reanalyse_->setEnabled(false);
    frameLabel_->setText(tr("no recording"));
    return;
  }
  const auto recording = recordings_[static_cast<std::size_t>(index)];
  reanalyse_->setEnabled(true);
  {
    // The settings show what this recording was analysed with.
    const QSignalBlocker block(rpm_);
    rpm_->setValue(recording->options.rpm.value_or(0.0));
  }
  fillResults();
  fillPerFrame();
  centroidChart_->setFactory([recording] { return charts::drumCentroidChart(recording->analysis); });
  angleChart_->setFactory([recording] { return charts::drumAngleChart(recording->analysis); });
  const QSignalBlocker block(slider_);
  slider_->setRange(0, std::max(0, static_cast<int>(recording->frames.size()) - 1));
  slider_->setValue(0);
  slider_->setEnabled(recording->frames.size() > 1);
  play_->setEnabled(recording->frames.size() > 1);
  showFrame(0);
}

void DrumView::setShowAverage(bool average) {
  average_ = average;
  if (display_->currentIndex() != (average ? 1 : 0)) display_->setCurrentIndex(average ? 1 : 0);
  showFrame(frame_);
}

void DrumView::showFrame(int index) {
  if (current_ < 0) return;
  const DrumRecording& rec = *recordings_[static_cast<std::size_t>(current_)];
  if (rec.frames.empty()) return;
  frame_ = std::clamp(index, 0, static_cast<int>(rec.frames.size()) - 1);
  if (slider_->value() != frame_) {
    const QSignalBlocker block(slider_);
    slider_->setValue(frame_);
  }

  if (average_) {
    const DrumPicture picture = averagePicture(rec);
    frameLabel_->setText(tr("average"));
    frameView_->setFrame(picture.image, picture.overlay);
    return;
  }
  const DrumPicture picture = detectionPicture(rec, frame_);
  frameLabel_->setText(tr("frame %1 / %2").arg(frame_ + 1).arg(rec.frames.size()));
  frameView_->setFrame(picture.image, picture.overlay);
}

void DrumView::togglePlay() {
  if (player_.isActive()) {
    player_.stop();
    play_->setText(tr("▶ Play"));
    return;
  }
  const drum::DrumAnalysis* a = currentAnalysis();
  if (!a) return;
  if (average_) setShowAverage(false);
  const double fps = a->fps > 0 ? std::min(a->fps, 30.0) : 10.0;
  player_.start(static_cast<int>(1000.0 / fps));
  play_->setText(tr("❚❚ Pause"));
}

void DrumView::fillResults() {
  const drum::DrumAnalysis& a = *currentAnalysis();
  ResultTable& t = *results_;
  t.clearRows();
  t.addSection(tr("Recording"));
  t.addQuantity("frames", tr("Frames analysed"), double(a.frames), "", 0);
  t.addQuantity("skipped_frames", tr("Skipped frames"), double(a.skippedFrames), "", 0);
  if (a.fps > 0)
    t.addQuantity("fps", tr("Frame rate"), a.fps, "1/s", 2);
  else
    t.addText("fps", tr("Frame rate"), a.frames <= 1 ? tr("none: a single picture") : tr("unknown (images)"));
  if (a.rpm)
    t.addQuantity("rpm", tr("Drum speed"), *a.rpm, "rpm", 1);
  else
    t.addText("rpm", tr("Drum speed"), tr("unknown: set it under Analysis settings"));
  t.addText("bed_polarity", tr("Bed"), a.darkBed ? tr("dark on light") : tr("light on dark"));
  t.addSection(tr("Drum (image)"));
  t.addQuantity("drum.cx", tr("Centre x"), a.drum.cx, "px", 1);
  t.addQuantity("drum.cy", tr("Centre y"), a.drum.cy, "px", 1);
  t.addQuantity("drum.r", tr("Inner radius"), a.drum.r, "px", 1);
  t.addSection(tr("Bed (time average)"));
  t.addQuantity("centroid_px.x", tr("Centroid x"), a.centroidPx.x, "px", 2);
  t.addQuantity("centroid_px.y", tr("Centroid y"), a.centroidPx.y, "px", 2);
  t.addQuantity("centroid_r.x", tr("Centroid x from centre"), a.centroidR.x, "R", 4);
  t.addQuantity("centroid_r.y", tr("Centroid y from centre"), a.centroidR.y, "R", 4);
  if (a.radiusM) {
    t.addQuantity("centroid_mm.x", tr("Centroid x from centre"), a.centroidR.x * *a.radiusM * 1e3, "mm", 2);
    t.addQuantity("centroid_mm.y", tr("Centroid y from centre"), a.centroidR.y * *a.radiusM * 1e3, "mm", 2);
  }
  t.addQuantity("bed_area_px", tr("Bed area"), a.bedAreaPx, "px²", 0);
  t.addQuantity("fill_fraction", tr("Fill fraction"), a.fillFraction * 100.0, "%", 2);
  t.addSection(tr("Free surface"));
  t.addQuantity("angle_deg", tr("Dynamic angle of repose"), a.angleDeg, "°", 2);
  if (a.frames > 1)
    t.addQuantity("angle_std_deg", tr("Dynamic angle, std over frames"), a.angleStdDeg, "°", 2);
  else
    t.addText("angle_std_deg", tr("Dynamic angle, std over frames"), tr("none: a single picture"));
  t.addQuantity("flowing_angle_deg", tr("Flowing angle (chord D/5)"), a.flowingAngleDeg, "°", 2);
  t.addQuantity("surface.curvature", tr("Curvature c₂"), a.curvature, "1/R", 4);
  t.addQuantity("surface.s_shape", tr("S-shape c₃"), a.sShape, "1/R²", 4);
  t.addQuantity("surface.max_deviation_r", tr("Largest deviation from line"), a.maxDeviationR, "R", 4);
  if (a.frames > 1) {
    t.addSection(tr("Avalanches"));
    t.addQuantity("avalanches.count", tr("Count"), double(a.avalanches.count()), "", 0);
    t.addQuantity("avalanches.frequency_hz", tr("Frequency"), a.avalanches.frequencyHz, "Hz", 3);
    t.addQuantity("avalanches.mean_amplitude_deg", tr("Mean amplitude"), a.avalanches.meanAmplitudeDeg, "°", 2);
  }
  if (a.froude) {
    t.addSection(tr("Regime"));
    t.addQuantity("froude", tr("Froude number ω²R/g"), *a.froude, "", 4);
    t.addText("regime", tr("Flow regime"), QString::fromStdString(a.regime));
  }
}

void DrumView::fillPerFrame() {
  const drum::DrumAnalysis& a = *currentAnalysis();
  perFrame_->setRowCount(0);
  perFrame_->setRowCount(static_cast<int>(a.perFrame.size()));
  QStringList rows;
  for (std::size_t i = 0; i < a.perFrame.size(); ++i) {
    const auto& f = a.perFrame[i];
    const int r = static_cast<int>(i);
    rows << QString::number(f.index + 1);
    const double nan = std::nan("");
    perFrame_->setItem(r, 0, quantityItem(a.fps > 0 ? double(f.index) / a.fps : nan, "", 3));
    perFrame_->setItem(r, 1, quantityItem(f.moments.valid() ? f.moments.centroidPx.x : nan, "", 2));
    perFrame_->setItem(r, 2, quantityItem(f.moments.valid() ? f.moments.centroidPx.y : nan, "", 2));
    perFrame_->setItem(r, 3, quantityItem(f.moments.valid() ? f.moments.centroidR.x : nan, "", 4));
    perFrame_->setItem(r, 4, quantityItem(f.moments.valid() ? f.moments.centroidR.y : nan, "", 4));
    perFrame_->setItem(r, 5, quantityItem(f.moments.fillFraction * 100, "", 2));
    perFrame_->setItem(r, 6, quantityItem(f.surface.valid ? f.surface.angleDeg : nan, "", 2));
    perFrame_->setItem(r, 7, quantityItem(f.surface.valid ? f.surface.flowingAngleDeg : nan, "", 2));
  }
  perFrame_->setVerticalHeaderLabels(rows);
}

QJsonObject DrumView::saveState() const {
  QJsonObject state;
  QJsonArray files, results;
  for (const auto& r : recordings_) {
    files.append(r->path);
    results.append(toQJson(drum::toJson(r->analysis)));
  }
  state["files"] = files;
  state["results"] = results;
  state["current"] = current_;
  state["settings"] = QJsonObject{{"instrument", instrument_->name()},
                                  {"rpm", rpm_->value()},
                                  {"radius_mm", radiusMm_->value()},
                                  {"polarity", polarity_->currentIndex()},
                                  {"angle_window_percent", angleWindow_->value()}};
  return state;
}

void DrumView::restoreState(const QJsonObject& state) {
  const QJsonObject s = state.value("settings").toObject();
  // A project from before the choice has no key: the paper's drum, the default.
  const QString instrument = s.value("instrument").toString();
  instrument_->restoreName(instrument, QStringLiteral("drum.settings.instrument"));
  if (s.contains("rpm")) rpm_->setValue(s.value("rpm").toDouble());
  if (s.contains("radius_mm")) radiusMm_->setValue(s.value("radius_mm").toDouble());
  if (s.contains("polarity")) polarity_->setCurrentIndex(std::clamp(s.value("polarity").toInt(), 0, 2));
  if (s.contains("angle_window_percent")) angleWindow_->setValue(s.value("angle_window_percent").toDouble());
  // The results are re-computed from the files, so what is shown always comes from the data.
  QStringList files;
  for (const auto& f : state.value("files").toArray()) files << f.toString();
  openFiles(files);
}

void DrumView::clear() {
  player_.stop();
  recordings_.clear();
  {
    const QSignalBlocker block(recordingCombo_);
    recordingCombo_->clear();
  }
  selectRecording(-1);
}

QList<ChartPanel*> DrumView::charts() const { return {angleChart_, centroidChart_}; }

QList<NamedTable> DrumView::tables() const {
  return {{QStringLiteral("results"), results_->model()}, {QStringLiteral("per_frame"), perFrame_->model()}};
}

}  // namespace powdertwin::gui
