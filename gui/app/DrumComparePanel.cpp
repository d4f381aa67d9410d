// SPDX-License-Identifier: Apache-2.0
#include "gui/app/DrumComparePanel.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonDocument>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <atomic>
#include <chrono>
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
#include "libanalysis/drum/DrumOverlay.h"
#include "libanalysis/drum/FrameSource.h"
#include "libanalysis/drum/RecordingName.h"
#include "libanalysis/drum/VideoFileWriter.h"
#include "libanalysis/twin/DrumTwin.h"
#include "libanalysis/twin/Instrument.h"

namespace powdertwin::gui {
namespace {

// What `powdertwin drum compare EXP SIM --instrument NAME` analyses each file with.
drum::DrumAnalysisOptions compareOptions(const QString& path, const twin::Instrument& instrument) {
  drum::DrumAnalysisOptions o;
  o.rpm = drum::rpmFromFileName(path.toStdString());
  o.radiusM = instrument.radius;
  return o;
}

const twin::Instrument& chosen(const InstrumentBox& box) {
  const twin::Instrument* i = box.instrument();
  return i ? *i : twin::defaultInstrument();
}

// Frames `sim drum --match` analyses of the lab video to place its camera.
constexpr long kMatchFrames = 10;

// Live pictures of the running twin reach the window at most this often (and never more often
// than twice the time the analysis of its frames so far takes, so the run is not slowed).
constexpr std::chrono::milliseconds kLiveInterval(250);

}  // namespace

DrumComparePanel::DrumComparePanel(BackgroundTask& task, QWidget* parent) : QWidget(parent), task_(task) {
  experimentLabel_ = new QLabel(tr("(none)"));
  experimentLabel_->setObjectName("compareDrumExperiment");
  simulationLabel_ = new QLabel(tr("(none)"));
  simulationLabel_->setObjectName("compareDrumSimulation");
  instrument_ = new InstrumentBox;
  instrument_->setObjectName("compareDrumInstrument");
  instrument_->setToolTip(tr("The drum of the lab recording, as drum compare --instrument takes it: its radius and "
                             "mask give the image difference"));
  connect(instrument_, &QComboBox::currentIndexChanged, this, [this] {
    refresh();
    emit contentChanged();
  });
  auto* openExperiment = new QPushButton(tr("Open lab video or photograph…"));
  openExperiment->setObjectName("compareDrumOpenExperiment");
  auto* openSimulation = new QPushButton(tr("Open simulation video or picture…"));
  openSimulation->setObjectName("compareDrumOpenSimulation");
  openSimulation->setToolTip(tr("A twin's video (`powdertwin sim drum --video X.mp4 --match LAB`) or any drum video"));
  runTwin_ = new QPushButton(tr("Run twin…"));
  runTwin_->setObjectName("compareDrumRunTwin");
  runTwin_->setToolTip(tr("Runs the drum twin with the Simulation tab's parameters at the lab video's rpm, seen by a "
                          "camera matched to the lab video, into a video file"));
  runTwin_->setEnabled(false);
  connect(openExperiment, &QPushButton::clicked, this, [this] { chooseFile(Side::Experiment); });
  connect(openSimulation, &QPushButton::clicked, this, [this] { chooseFile(Side::Simulation); });
  connect(runTwin_, &QPushButton::clicked, this, &DrumComparePanel::chooseTwinVideo);
  auto* files = new QGridLayout;
  files->addWidget(new QLabel(tr("<b>Experiment</b>")), 0, 0);
  files->addWidget(experimentLabel_, 0, 1);
  files->addWidget(openExperiment, 0, 2);
  files->addWidget(new QLabel(tr("<b>Simulation</b>")), 1, 0);
  files->addWidget(simulationLabel_, 1, 1);
  files->addWidget(openSimulation, 1, 2);
  files->addWidget(runTwin_, 1, 3);
  files->addWidget(new QLabel(tr("<b>Instrument</b>")), 2, 0);
  files->addWidget(instrument_, 2, 1);
  files->setColumnStretch(1, 1);

  summary_ = new QLabel;
  summary_->setObjectName("compareDrumSummary");
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  experimentView_ = new DrumFrameView;
  experimentView_->setObjectName("compareDrumExperimentFrame");
  simulationView_ = new DrumFrameView;
  simulationView_->setObjectName("compareDrumSimulationFrame");
  overlayView_ = new DrumFrameView;
  overlayView_->setObjectName("compareDrumOverlay");
  for (auto* v : {experimentView_, simulationView_, overlayView_}) v->setMinimumSize(200, 200);
  auto* frames = new QSplitter(Qt::Horizontal);
  frames->addWidget(experimentView_);
  frames->addWidget(simulationView_);
  frames->addWidget(overlayView_);

  slider_ = new QSlider(Qt::Horizontal);
  slider_->setObjectName("compareDrumFrameSlider");
  slider_->setEnabled(false);
  frameLabel_ = new QLabel(tr("no recording"));
  frameLabel_->setObjectName("compareDrumFrameLabel");
  frameLabel_->setMinimumWidth(220);
  display_ = new QComboBox;
  display_->setObjectName("compareDrumDisplay");
  display_->addItem(tr("Frame by frame"));
  display_->addItem(tr("Time average"));
  auto* player = new QHBoxLayout;
  player->addWidget(slider_, 1);
  player->addWidget(frameLabel_);
  player->addWidget(display_);
  auto* upper = new QWidget;
  auto* upperLayout = new QVBoxLayout(upper);
  upperLayout->setContentsMargins(0, 0, 0, 0);
  upperLayout->addWidget(frames, 1);
  upperLayout->addLayout(player);

  deviations_ = new QTableWidget(0, 4);
  deviations_->setObjectName("compareDrumDeviations");
  deviations_->setHorizontalHeaderLabels({tr("Time-averaged"), tr("Experiment"), tr("Simulation"), tr("Deviation")});
  deviations_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  deviations_->setAlternatingRowColors(true);
  deviations_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  deviations_->horizontalHeader()->setStretchLastSection(true);
  chart_ = new ChartPanel(QStringLiteral("drum_centroid_angle"));
  chart_->setEmptyText(tr("The centroid and the dynamic angle of both recordings over time show here."));
  addEmptyHint(deviations_, tr("<b>Lab video against simulation.</b> Open a lab video or photograph and a simulation "
                               "video or picture of the same speed (<i>Open lab video or photograph…</i>, <i>Open "
                               "simulation video or picture…</i> above, or File ▸ Open… while this page is shown: the "
                               "first file is the experiment), or open the lab video and <i>Run twin…</i>. Choose the "
                               "instrument they were made in. The deviations of the time-averaged beds and the image "
                               "difference show here."));
  auto* lower = new QSplitter(Qt::Horizontal);
  lower->addWidget(deviations_);
  lower->addWidget(chart_);
  lower->setStretchFactor(0, 2);
  lower->setStretchFactor(1, 3);
  lower->setSizes({560, 720});

  auto* split = new QSplitter(Qt::Vertical);
  split->addWidget(upper);
  split->addWidget(lower);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 1);
  split->setSizes({400, 340});

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(files);
  layout->addWidget(summary_);
  layout->addWidget(split, 1);

  connect(slider_, &QSlider::valueChanged, this, &DrumComparePanel::showFrame);
  connect(display_, &QComboBox::currentIndexChanged, this, [this](int i) { setShowAverage(i == 1); });
  refresh();
}

DrumComparePanel::~DrumComparePanel() = default;

const DrumRecording* DrumComparePanel::simulation() const { return live_ ? live_.get() : simulation_.get(); }

void DrumComparePanel::openFiles(const QStringList& paths) {
  bool experimentNext = !experiment_;
  for (const QString& path : paths) {
    open(path, experimentNext ? Side::Experiment : Side::Simulation);
    experimentNext = false;
  }
}

void DrumComparePanel::chooseFile(Side side) {
  const QString path = QFileDialog::getOpenFileName(
      this, side == Side::Experiment ? tr("Open the lab video or photograph") : tr("Open the simulation video or picture"),
      QString(),
      drumRecordingFilter());
  if (!path.isEmpty()) open(path, side);
}

void DrumComparePanel::open(const QString& path, Side side) {
  task_.start(tr("Analysing %1").arg(QFileInfo(path).fileName()), [this, path, side](TaskContext& context) {
    std::shared_ptr<const DrumRecording> recording =
        loadDrumRecording(path, compareOptions(path, chosen(*instrument_)), context);
    return std::function<void()>([this, recording, side] {
      set(recording, side);
      emit fileOpened(recording->path);
    });
  });
}

void DrumComparePanel::set(std::shared_ptr<const DrumRecording> recording, Side side) {
  (side == Side::Experiment ? experiment_ : simulation_) = std::move(recording);
  refresh();
  emit contentChanged();
}

DrumRunSettings DrumComparePanel::twinSettings() const {
  DrumRunSettings s = twinSettings_ ? twinSettings_() : DrumRunSettings{};
  if (experiment_) {
    if (const auto rpm = drum::rpmFromFileName(experiment_->path.toStdString())) s.conditions.rpm = *rpm;
  }
  return s;
}

void DrumComparePanel::chooseTwinVideo() {
  if (!experiment_) return;
  const QFileInfo lab(experiment_->path);
  const QString suggestion = QFileInfo(lab.absoluteDir(), QStringLiteral("twin_") + lab.completeBaseName() + ".mp4").filePath();
  const QString path = QFileDialog::getSaveFileName(this, tr("Video of the twin run"), suggestion,
                                                    tr("Videos (*.mp4 *.mkv *.avi)"));
  if (!path.isEmpty()) runTwin(path);
}

void DrumComparePanel::runTwin(const QString& videoPath) {
  if (!experiment_ || twinRunning_) return;
  const DrumRunSettings s = twinSettings();
  const QString lab = experiment_->path;
  const bool rpmFromName = drum::rpmFromFileName(lab.toStdString()).has_value();
  twinRunning_ = true;
  runTwin_->setEnabled(false);
  live_.reset();
  twinNote_ = tr("The twin runs at %1 rpm%2, seen as in %3")
                        .arg(formatNumber(s.conditions.rpm, 1),
                             rpmFromName ? tr(" (from the lab video's name)") : tr(" (the Simulation tab's speed: the lab video's name gives none)"),
                             QFileInfo(lab).fileName());
  summary_->setText(twinNote_ + QStringLiteral("…"));

  // The run ends with the job that ran it (not with one queued before it), or when the queue
  // holding it was dropped by a cancel.
  auto begun = std::make_shared<std::atomic<bool>>(false);
  auto ended = std::make_shared<QMetaObject::Connection>();
  *ended = connect(&task_, &BackgroundTask::finished, this, [this, begun, ended] {
    if (!begun->load() && task_.isRunning()) return;
    disconnect(*ended);
    if (!twinRunning_) return;
    twinRunning_ = false;
    live_.reset();
    refresh();
  });

  task_.start(tr("Running the twin against %1").arg(QFileInfo(lab).fileName()),
              [this, s, lab, videoPath, begun, &instrument = chosen(*instrument_)](
                  TaskContext& context) -> std::function<void()> {
    begun->store(true);
    using Clock = std::chrono::steady_clock;
    // The camera `sim drum --match LAB` places: image size, drum circle and polarity of the lab video.
    drum::DrumAnalysisOptions matchOptions;
    matchOptions.maxFrames = kMatchFrames;
    const drum::DrumCamera camera = twin::matchedCamera(drum::analyzeDrum(lab.toStdString(), matchOptions), s.conditions.radius);
    context.checkCancelled();
    drum::VideoFileWriter video(videoPath.toStdString(), s.conditions.fps, camera.image, camera.colour);

    drum::DrumAnalysisOptions liveOptions = compareOptions(videoPath, instrument);
    liveOptions.drum = camera.drum();
    std::vector<cv::Mat> frames;
    auto nextLive = Clock::now();
    const auto publish = [&](bool force) {
      const auto now = Clock::now();
      if (frames.empty() || (!force && now < nextLive)) return;
      // The frames so far through the analysis the twin makes of its own frames (its camera's circle).
      const drum::DrumAnalysis analysis = twin::analyzeTwinFrames(frames, s.conditions, camera, videoPath.toStdString());
      std::shared_ptr<const DrumRecording> live = drumRecordingOf(videoPath, analysis, frames, liveOptions);
      const auto cost = Clock::now() - now;
      nextLive = Clock::now() + std::max<Clock::duration>(kLiveInterval, 2 * cost);
      context.postToUi([this, live] { showLive(live); });
    };

    twin::DrumTwinHooks hooks;
    hooks.cancel = context.cancelFlag();
    hooks.progress = [&](const char* phase, double f) {
      const std::string p(phase);
      const double at = p == "settling" ? 0.0 : p == "spin-up" ? 0.1 : 0.2;
      const double span = p == "settling" ? 0.1 : p == "spin-up" ? 0.1 : 0.7;
      context.reportProgress(at + span * f, QObject::tr("Drum twin: %1").arg(QString::fromUtf8(phase)));
    };
    hooks.onFrame = [&](const cv::Mat& frame, long) {
      video.write(frame);
      frames.push_back(frame.channels() == 1 ? frame.clone() : drum::toGray8(frame));
      publish(false);
    };
    const twin::DrumTwinResult run = twin::runDrumTwin(s.set, s.conditions, camera, hooks);
    if (run.cancelled) throw TaskCancelled{};
    publish(true);
    video.finish();
    // The finished video is read back like any simulation video, so the table is what `drum
    // compare LAB VIDEO` prints.
    std::shared_ptr<const DrumRecording> done =
        loadDrumRecording(videoPath, compareOptions(videoPath, instrument), context, 0.9, 0.1);
    return [this, done] {
      twinRunning_ = false;
      live_.reset();
      set(done, Side::Simulation);
      emit fileOpened(done->path);
    };
  });
}

void DrumComparePanel::showLive(std::shared_ptr<const DrumRecording> live) {
  if (!twinRunning_) return;
  live_ = std::move(live);
  refresh();
  // Follow the twin: both sides at the time of its newest frame.
  const int newest = static_cast<int>(live_->frames.size()) - 1;
  int target = newest;
  if (experiment_ && experiment_->analysis.fps > 0 && live_->analysis.fps > 0)
    target = static_cast<int>(std::lround(newest / live_->analysis.fps * experiment_->analysis.fps));
  showFrame(std::min(target, slider_->maximum()));
}

int DrumComparePanel::frameCount() const {
  if (experiment_) return static_cast<int>(experiment_->frames.size());
  if (const DrumRecording* sim = simulation()) return static_cast<int>(sim->frames.size());
  return 0;
}

int DrumComparePanel::simulationFrameFor(int experimentFrame) const {
  const DrumRecording* sim = simulation();
  if (!sim || sim->frames.empty()) return -1;
  int j = experimentFrame;
  // Frames are paired by time when both rates are known, else by index.
  if (experiment_ && experiment_->analysis.fps > 0 && sim->analysis.fps > 0)
    j = static_cast<int>(std::lround(experimentFrame / experiment_->analysis.fps * sim->analysis.fps));
  return std::clamp(j, 0, static_cast<int>(sim->frames.size()) - 1);
}

void DrumComparePanel::refresh() {
  const DrumRecording* sim = simulation();
  experimentLabel_->setText(experiment_ ? QFileInfo(experiment_->path).fileName() : tr("(none)"));
  simulationLabel_->setText(sim ? QFileInfo(sim->path).fileName() + (live_ ? tr(" (running)") : QString()) : tr("(none)"));
  runTwin_->setEnabled(experiment_ != nullptr && !twinRunning_);
  comparison_.reset();
  if (experiment_ && simulation_ && !live_) comparison_ = drum::compareDrums(experiment_->analysis, simulation_->analysis);
  // The publishers' image difference, with what `drum compare --instrument` takes: the
  // instrument's radius and mask, the simulation's picture carried onto the experiment's drum.
  imageDifference_.reset();
  imageProblem_.clear();
  if (comparison_) {
    const twin::Instrument& inst = chosen(*instrument_);
    try {
      imageDifference_ = drum::imageDifference(drum::powderBrightPicture(experiment_->analysis),
                                               drum::residenceOnExperiment(experiment_->analysis, simulation_->analysis),
                                               experiment_->analysis.drum, inst.radius, inst.comparison);
    } catch (const std::exception& e) {
      imageProblem_ = QString::fromUtf8(e.what());
    }
  }
  fillTable();
  updateChart();

  QStringList notes;
  if (!experiment_ && !sim) {
    notes << tr("Open a lab video and a simulation video of the same rpm (a twin's, <tt>powdertwin sim drum --video "
                "X.mp4 --match LAB</tt>), or open the lab video and run the twin from here.");
  } else if (live_) {
    notes << twinNote_ + tr(": %n frame(s) so far; the table fills when its video is whole.", nullptr,
                            static_cast<int>(live_->frames.size()));
  } else if (comparison_) {
    const auto& c = *comparison_;
    QString image;
    if (imageDifference_)
      image = tr(" · <b>image difference %1</b> inside r² &lt; %2 R² (of %3)")
                  .arg(formatQuantity(imageDifference_->areaMm2, "mm²", 1),
                       formatNumber(chosen(*instrument_).comparison.radiusSquaredFraction, 2),
                       formatQuantity(imageDifference_->maskAreaMm2, "mm²", 0));
    else if (!imageProblem_.isEmpty())
      image = tr(" · no image difference: %1").arg(imageProblem_.toHtmlEscaped());
    notes << tr("<b>Centroid deviation x %1, y %2</b> · dynamic angle %3 · mismatched bed %4 of the drum%5.")
                 .arg(formatQuantity(c.deviationPercent.x, "%", 2), formatQuantity(c.deviationPercent.y, "%", 2),
                      formatQuantity(c.angleDifferenceDeg, "°", 2), formatQuantity(c.mismatchFraction * 100, "%", 2),
                      image);
    const auto re = experiment_->analysis.rpm, rs = simulation_->analysis.rpm;
    if (re && rs && std::abs(*re - *rs) > 1e-9)
      notes << tr("Note: the files are of different speeds (%1 and %2 rpm by their names).")
                   .arg(formatNumber(*re, 1), formatNumber(*rs, 1));
  }
  if (experiment_ && sim && !experiment_->frames.empty() && !sim->frames.empty()) {
    const bool byTime = experiment_->analysis.fps > 0 && sim->analysis.fps > 0;
    const int lastPaired = simulationFrameFor(static_cast<int>(experiment_->frames.size()) - 1);
    const bool differ = lastPaired != static_cast<int>(sim->frames.size()) - 1 ||
                        (byTime && std::abs(experiment_->analysis.fps - sim->analysis.fps) > 1e-9) ||
                        (!byTime && sim->frames.size() != experiment_->frames.size());
    if (differ && !live_)
      notes << tr("The recordings differ in length or rate (experiment %1 frames, simulation %2): frames are paired %3; "
                  "past the end of the shorter its last frame is held.")
                   .arg(experiment_->frames.size())
                   .arg(sim->frames.size())
                   .arg(byTime ? tr("by time") : tr("by index"));
  }
  summary_->setText(notes.join(QStringLiteral("<br>")));

  const int count = frameCount();
  {
    const QSignalBlocker block(slider_);
    slider_->setRange(0, std::max(0, count - 1));
    slider_->setEnabled(count > 1);
  }
  showFrame(std::clamp(frame_, 0, std::max(0, count - 1)));
}

void DrumComparePanel::fillTable() {
  deviations_->setRowCount(0);
  if (!comparison_) return;
  const drum::DrumComparison& c = *comparison_;
  const drum::DrumAnalysis& e = experiment_->analysis;
  const drum::DrumAnalysis& s = simulation_->analysis;
  const double nan = std::nan("");
  // Each row carries the key of `drum compare --json` it shows (in the first cell's kKeyRole).
  const auto row = [&](const QString& key, const QString& label, double exp, double sim, const QString& unit,
                       double deviation, const QString& deviationUnit, int decimals) {
    const int r = deviations_->rowCount();
    deviations_->insertRow(r);
    auto* name = textItem(label);
    name->setData(kKeyRole, key);
    deviations_->setItem(r, 0, name);
    deviations_->setItem(r, 1, quantityItem(exp, unit, decimals));
    deviations_->setItem(r, 2, quantityItem(sim, unit, decimals));
    deviations_->setItem(r, 3, quantityItem(deviation, deviationUnit, decimals));
  };
  row("centroid_x", tr("Bed centroid x"), c.experimentPx.x, c.simulationPx.x, "px", c.deviationPercent.x, "%", 2);
  row("centroid_y", tr("Bed centroid y"), c.experimentPx.y, c.simulationPx.y, "px", c.deviationPercent.y, "%", 2);
  row("centroid_shift_x", tr("Centroid x from the centre (shift)"), e.centroidR.x, s.centroidR.x, "R", c.shiftR.x, "R", 4);
  row("centroid_shift_y", tr("Centroid y from the centre (shift)"), e.centroidR.y, s.centroidR.y, "R", c.shiftR.y, "R", 4);
  row("angle", tr("Dynamic angle of repose"), e.angleDeg, s.angleDeg, "°", c.angleDifferenceDeg, "°", 2);
  row("flowing_angle", tr("Flowing angle (chord D/5)"), e.flowingAngleDeg, s.flowingAngleDeg, "°",
      c.flowingAngleDifferenceDeg, "°", 2);
  row("fill", tr("Fill fraction (expansion)"), e.fillFraction * 100, s.fillFraction * 100, "%",
      c.expansionDifference * 100, "%", 2);
  row("mismatch_area", tr("Mismatched bed area"), nan, nan, "", c.mismatchAreaPx, "px", 0);
  row("mismatch_fraction", tr("… as a share of the drum"), nan, nan, "", c.mismatchFraction * 100, "%", 2);
  if (imageDifference_)
    row("image_difference_mm2",
        tr("Image difference (r² < %1 R²)")
            .arg(formatNumber(chosen(*instrument_).comparison.radiusSquaredFraction, 2)),
        nan, nan, "", imageDifference_->areaMm2, "mm²", 1);
}

void DrumComparePanel::updateChart() {
  std::shared_ptr<const DrumRecording> e = experiment_, s = live_ ? live_ : simulation_;
  if (!e && !s) {
    chart_->setFactory({});
    return;
  }
  chart_->setFactory([e, s] { return charts::drumComparisonChart(e ? &e->analysis : nullptr, s ? &s->analysis : nullptr); });
}

void DrumComparePanel::setShowAverage(bool average) {
  average_ = average;
  if (display_->currentIndex() != (average ? 1 : 0)) display_->setCurrentIndex(average ? 1 : 0);
  showFrame(frame_);
}

void DrumComparePanel::showFrame(int index) {
  const DrumRecording* sim = simulation();
  const int count = frameCount();
  frame_ = std::clamp(index, 0, std::max(0, count - 1));
  if (slider_->value() != frame_) {
    const QSignalBlocker block(slider_);
    slider_->setValue(frame_);
  }
  const int simFrame = simulationFrameFor(frame_);
  // Each side with its own detection (experiment orange, simulation blue, as the overlay's outlines).
  const auto side = [&](DrumFrameView* view, const DrumRecording* rec, int frame, QColor tint, const QString& who) {
    if (!rec || rec->frames.empty()) {
      view->clearFrame();
      return;
    }
    DrumPicture p = average_ ? averagePicture(*rec) : detectionPicture(*rec, frame, tint);
    p.overlay.caption = who + QStringLiteral(" · ") + p.overlay.caption;
    view->setFrame(p.image, p.overlay);
  };
  const DrumRecording* exp = experiment_.get();
  // The experiment frame when there is one; a simulation alone is scrubbed by its own frames.
  side(experimentView_, exp, frame_, QColor(255, 140, 0, 95), tr("Experiment"));
  side(simulationView_, sim, exp ? simFrame : frame_, QColor(0, 90, 255, 95), tr("Simulation"));

  overlayImage_ = QImage();
  if (exp && exp->analysis.frames <= 1 && imageDifference_) {
    // A photograph: the two pictures the image difference compared, inside its mask (the circle).
    const drum::ImageDifference& d = *imageDifference_;
    overlayImage_ = matToImage(drum::overlayBeds(d.experiment, d.simulation, exp->analysis.drum));
    DrumOverlay mask;
    mask.hasDrum = true;
    mask.drumCentre = QPointF(exp->analysis.drum.cx, exp->analysis.drum.cy);
    mask.drumRadius = std::sqrt(chosen(*instrument_).comparison.radiusSquaredFraction) * exp->analysis.drum.r;
    mask.caption = tr("Image difference %1 inside the circle").arg(formatQuantity(d.areaMm2, "mm²", 1));
    overlayView_->setToolTip(tr("The photograph's powder light gray, the simulation's residence picture black, "
                                "each as the image difference binarised it; they differ inside the circle"));
    overlayView_->setFrame(overlayImage_, mask);
  } else if (exp && sim && !exp->frames.empty() && !sim->frames.empty()) {
    overlayView_->setToolTip({});
    cv::Mat em, sm;
    if (average_) {
      em = exp->analysis.meanMask();
      sm = drum::simulationMaskOnExperiment(exp->analysis, sim->analysis);
    } else {
      em = exp->bedMask(frame_);
      sm = drum::simulationMaskOnExperiment(exp->analysis, sim->analysis.drum, sim->bedMask(simFrame));
    }
    overlayImage_ = matToImage(drum::overlayBeds(em, sm, exp->analysis.drum));
    DrumOverlay caption;
    caption.caption = average_ ? tr("Overlay of the time averages: experiment light gray, simulation black")
                               : tr("Overlay: experiment light gray, simulation black");
    overlayView_->setFrame(overlayImage_, caption);
  } else {
    overlayView_->clearFrame();
  }

  if (count == 0) {
    frameLabel_->setText(tr("no recording"));
  } else if (average_) {
    frameLabel_->setText(tr("time average"));
  } else if (exp && sim) {
    frameLabel_->setText(tr("frame %1 / %2 · simulation %3 / %4")
                             .arg(frame_ + 1)
                             .arg(count)
                             .arg(simFrame + 1)
                             .arg(sim->frames.size()));
  } else {
    frameLabel_->setText(tr("frame %1 / %2").arg(frame_ + 1).arg(count));
  }
}

QStringList DrumComparePanel::openFilesList() const {
  QStringList paths;
  if (experiment_) paths << experiment_->path;
  if (simulation_) paths << simulation_->path;
  return paths;
}

QJsonObject DrumComparePanel::saveState() const {
  QJsonObject state;
  state["experiment"] = experiment_ ? experiment_->path : QString();
  state["simulation"] = simulation_ ? simulation_->path : QString();
  state["instrument"] = instrument_->name();
  state["display"] = average_ ? QStringLiteral("average") : QStringLiteral("frames");
  state["frame"] = frame_;
  // Informative: a project reopens by analysing the files again.
  if (comparison_) state["comparison"] = toQJson(drum::toJson(*comparison_));
  return state;
}

void DrumComparePanel::restoreState(const QJsonObject& state) {
  setShowAverage(state.value("display").toString() == QStringLiteral("average"));
  // A project from before the choice: the paper's drum.
  instrument_->restoreName(state.value("instrument").toString(), QStringLiteral("compare.drum.instrument"));
  const QString experiment = state.value("experiment").toString(), simulation = state.value("simulation").toString();
  if (!experiment.isEmpty()) open(experiment, Side::Experiment);
  if (!simulation.isEmpty()) open(simulation, Side::Simulation);
  const int frame = state.value("frame").toInt();
  if (frame > 0) {
    // The frame once both are read (the jobs run in order, this one after them).
    task_.start(tr("Showing frame %1").arg(frame + 1), [this, frame](TaskContext&) {
      return std::function<void()>([this, frame] { showFrame(frame); });
    });
  }
}

void DrumComparePanel::clear() {
  experiment_.reset();
  simulation_.reset();
  live_.reset();
  frame_ = 0;
  refresh();
}

}  // namespace powdertwin::gui
