// SPDX-License-Identifier: Apache-2.0
#include "gui/app/CompareView.h"

#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <atomic>
#include <chrono>
#include <cmath>

#include "gui/app/BackgroundTask.h"
#include "gui/app/ChartPanel.h"
#include "gui/app/DrumRecording.h"
#include "gui/app/EmptyHint.h"
#include "gui/app/Quantity.h"
#include "gui/app/ResultTable.h"
#include "gui/app/ShearView.h"
#include "gui/charts/ShearCharts.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/shear/ShearExportReader.h"
#include "libanalysis/twin/ShearTwinExport.h"
#include "libanalysis/twin/ShearTwinMatch.h"

namespace powdertwin::gui {
namespace {

QString phaseText(shear::ShearPhase phase) {
  return phase == shear::ShearPhase::PreShear ? QObject::tr("pre-shear") : QObject::tr("shear to failure");
}

// The quick look: a cell half the size with a thousand particles and short phases (about ten
// seconds on two threads), the loads still the measurement's.
twin::ShearCellSetup smallShearCell(twin::ShearCellSetup s) {
  s.innerRadius = 0.010;
  s.outerRadius = 0.020;
  s.wallHeight = 0.024;
  s.floorBars = 8;
  s.lidBars = 8;
  s.barHeight = 0.002;
  s.particles = 1000;
  s.shearSpeed = 0.8;
  s.preshearMax = 0.6;
  s.shearMax = 0.5;
  return s;
}

// The simulated curve of a running twin reaches the window at most this often (and never more
// often than twice what comparing its samples so far costs, so the run is not slowed).
constexpr std::chrono::milliseconds kShearLiveInterval(250);

}  // namespace

CompareView::CompareView(BackgroundTask& task, QWidget* parent) : View(task, parent) {
  measuredLabel_ = new QLabel(tr("(none)"));
  measuredLabel_->setObjectName("compareMeasured");
  simulatedLabel_ = new QLabel(tr("(none)"));
  simulatedLabel_->setObjectName("compareSimulated");
  auto* openMeasured = new QPushButton(tr("Open measurement…"));
  openMeasured->setObjectName("compareOpenMeasured");
  auto* openSimulated = new QPushButton(tr("Open simulation…"));
  openSimulated->setObjectName("compareOpenSimulated");
  auto* swap = new QPushButton(tr("Swap"));
  runTwin_ = new QPushButton(tr("Run twin…"));
  runTwin_->setObjectName("compareRunTwin");
  runTwin_->setToolTip(tr("Runs the ring shear cell twin with the Simulation tab's parameters at the measurement's "
                          "loads (as powdertwin sim shear --match), into an export opened as the simulation"));
  runTwin_->setEnabled(false);
  twinCell_ = new QComboBox;
  twinCell_->setObjectName("compareTwinCell");
  twinCell_->addItem(tr("Default cell"));
  twinCell_->setItemData(0, tr("The parameter set's shear cell (its shear_cell section, else the RST-XS cell)"),
                         Qt::ToolTipRole);
  twinCell_->addItem(tr("Small fast cell"));
  twinCell_->setItemData(1, tr("1000 particles in a cell half the size, short phases: a quick look"), Qt::ToolTipRole);
  connect(runTwin_, &QPushButton::clicked, this, &CompareView::chooseTwinExport);
  connect(openMeasured, &QPushButton::clicked, this, [this] { chooseFile(Which::Measured); });
  connect(openSimulated, &QPushButton::clicked, this, [this] { chooseFile(Which::Simulated); });
  connect(swap, &QPushButton::clicked, this, [this] {
    std::swap(measured_, simulated_);
    refresh();
  });
  auto* files = new QGridLayout;
  files->addWidget(new QLabel(tr("<b>Measurement</b>")), 0, 0);
  files->addWidget(measuredLabel_, 0, 1);
  files->addWidget(openMeasured, 0, 2);
  files->addWidget(new QLabel(tr("<b>Simulation</b>")), 1, 0);
  files->addWidget(simulatedLabel_, 1, 1);
  files->addWidget(openSimulated, 1, 2);
  files->addWidget(swap, 0, 3, 2, 1);
  files->addWidget(twinCell_, 0, 4);
  files->addWidget(runTwin_, 1, 4);
  files->setColumnStretch(1, 1);

  summary_ = new QLabel;
  summary_->setObjectName("compareSummary");
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  curvesChart_ = new ChartPanel(QStringLiteral("shear_curves"));
  lociChart_ = new ChartPanel(QStringLiteral("yield_loci"));
  phases_ = new QTableWidget;
  phases_->setObjectName("comparePhases");
  phases_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  phases_->setAlternatingRowColors(true);
  phases_->setColumnCount(7);
  phases_->setHorizontalHeaderLabels({tr("Phase"), tr("σ measured [kPa]"), tr("σ simulated [kPa]"), tr("τ measured [kPa]"),
                                      tr("τ simulated [kPa]"), tr("rms [kPa]"), tr("Samples")});
  phases_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  phases_->horizontalHeader()->setStretchLastSection(true);
  curvesChart_->setEmptyText(tr("<b>Measurement against simulation.</b> Open a measured shear test and a simulated one "
                                "(<i>Open measurement…</i>, <i>Open simulation…</i> above, or File ▸ Open… while this "
                                "tab is shown: the first file is the measurement), or open the measurement and "
                                "<i>Run twin…</i> with the Simulation tab's parameters. Drum videos: the <i>Drum</i> page."));
  lociChart_->setEmptyText(tr("Both yield loci show here once both tests are open."));
  addEmptyHint(phases_, tr("The phases of both tests, paired, show here."));

  auto* lower = new QSplitter(Qt::Horizontal);
  lower->addWidget(lociChart_);
  lower->addWidget(phases_);
  lower->setStretchFactor(0, 1);
  lower->setStretchFactor(1, 1);
  auto* split = new QSplitter(Qt::Vertical);
  split->addWidget(curvesChart_);
  split->addWidget(lower);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);

  auto* shearPage = new QWidget;
  auto* shearLayout = new QVBoxLayout(shearPage);
  shearLayout->addLayout(files);
  shearLayout->addWidget(summary_);
  shearLayout->addWidget(split, 1);

  drum_ = new DrumComparePanel(task);
  drum_->setObjectName("compareDrum");
  connect(drum_, &DrumComparePanel::fileOpened, this, &View::fileOpened);
  connect(drum_, &DrumComparePanel::contentChanged, this, &View::contentChanged);
  pages_ = new QTabWidget;
  pages_->setObjectName("comparePages");
  pages_->addTab(shearPage, tr("Shear test"));
  pages_->addTab(drum_, tr("Drum"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(pages_);
  refresh();
}

// The window's Open dialog lists the drum filter already (the Drum view's); the two pages'
// buttons ask with their own.
QString CompareView::fileFilter() const { return shearExportFilter(); }

bool CompareView::accepts(const QFileInfo& file) const { return isShearExportFile(file) || isDrumRecordingFile(file); }

void CompareView::setTwinSettingsSource(DrumComparePanel::TwinSettingsSource source) {
  twinSettings_ = source;
  drum_->setTwinSettingsSource(std::move(source));
}

void CompareView::setTwinCell(TwinCell cell) { twinCell_->setCurrentIndex(cell == TwinCell::Small ? 1 : 0); }

CompareView::TwinCell CompareView::twinCell() const {
  return twinCell_->currentIndex() == 1 ? TwinCell::Small : TwinCell::Default;
}

params::ParameterSet CompareView::twinParameterSet() const {
  return twinSettings_ ? twinSettings_().set : DrumRunSettings{}.set;
}

twin::ShearCellSetup CompareView::twinSetup() const {
  const DrumRunSettings s = twinSettings_ ? twinSettings_() : DrumRunSettings{};
  // What `sim shear` takes with no scene flags: the set's shear_cell section.
  twin::ShearCellSetup setup = twin::shearCellSetup(s.set);
  if (twinCell() == TwinCell::Small) setup = smallShearCell(setup);
  setup.threads = s.conditions.threads;  // the Simulation tab's threads
  return setup;
}

void CompareView::chooseTwinExport() {
  if (!measured_) return;
  const QFileInfo measured(measured_->path);
  const QString suggestion =
      QFileInfo(measured.absoluteDir(), QStringLiteral("twin_") + measured.completeBaseName() + ".txt").filePath();
  const QString path = QFileDialog::getSaveFileName(this, tr("Export of the twin run"), suggestion, shearExportFilter());
  if (!path.isEmpty()) runTwin(path);
}

void CompareView::runTwin(const QString& exportPath) {
  if (!measured_ || twinRunning_) return;
  const params::ParameterSet parameters = twinParameterSet();
  const twin::ShearCellSetup cell = twinSetup();
  const QString measuredPath = measured_->path;
  twinRunning_ = true;
  live_.reset();
  liveSamples_ = 0;
  livePhase_.clear();
  twinNote_ = tr("The twin (%1, %2 particles) runs at the loads of %3")
                  .arg(twinCell() == TwinCell::Small ? tr("small fast cell") : tr("default cell"))
                  .arg(cell.particles)
                  .arg(QFileInfo(measuredPath).fileName());
  refresh();

  // The run ends with the job that ran it (not with one queued before it), or when the queue
  // holding it was dropped by a cancel.
  auto begun = std::make_shared<std::atomic<bool>>(false);
  auto ended = std::make_shared<QMetaObject::Connection>();
  *ended = connect(&task(), &BackgroundTask::finished, this, [this, begun, ended] {
    if (!begun->load() && task().isRunning()) return;
    disconnect(*ended);
    if (!twinRunning_) return;
    twinRunning_ = false;
    live_.reset();
    refresh();
  });

  task().start(tr("Running the shear twin against %1").arg(QFileInfo(measuredPath).fileName()),
               [this, parameters, cell, measuredPath, exportPath, begun](TaskContext& context) -> std::function<void()> {
    begun->store(true);
    using Clock = std::chrono::steady_clock;
    twin::ShearCellSetup setup = cell;
    const shear::ShearSeries measured = twin::matchMeasuredExport(measuredPath.toStdString(), setup);
    context.checkCancelled();

    shear::ShearSeries sofar;
    std::string phase = "settling";
    auto nextLive = Clock::now();
    twin::ShearTwinHooks hooks;
    hooks.cancel = context.cancelFlag();
    hooks.progress = [&](const std::string& p, double f) {
      phase = p;
      context.reportProgress(0.97 * f, QObject::tr("Shear twin: %1").arg(QString::fromStdString(p)));
    };
    hooks.onSample = [&](const twin::ShearSample& sample) {
      sofar.time.push_back(sample.time);
      sofar.normalStress.push_back(sample.normalStress);
      sofar.shearStress.push_back(sample.shearStress);
      sofar.lidHeight.push_back(sample.lidHeight);
      sofar.phase.push_back(sample.phase);
      const auto now = Clock::now();
      if (now < nextLive) return;
      // The samples so far against the measurement, as the finished run will be; too few to
      // hold a phase show as a count only.
      std::optional<shear::ShearCurveComparison> live;
      try {
        live = shear::compareShearCurves(measured, sofar);
      } catch (const std::invalid_argument&) {
      }
      nextLive = Clock::now() + std::max<Clock::duration>(kShearLiveInterval, 2 * (Clock::now() - now));
      const std::size_t n = sofar.size();
      const QString p = QString::fromStdString(phase);
      context.postToUi([this, live, n, p] { showLive(live, n, p); });
    };
    const twin::ShearTwinResult run = twin::runShearTwin(parameters, setup, hooks);
    if (run.cancelled) throw TaskCancelled{};
    context.reportProgress(0.98, QObject::tr("Writing %1").arg(QFileInfo(exportPath).fileName()));
    twin::writeShearTwinExport(exportPath.toStdString(), run.series);
    // Read back like an opened export, so the comparison is `shear compare MEASURED EXPORT`'s.
    std::shared_ptr<const Side> done = readSide(exportPath);
    return [this, done] {
      twinRunning_ = false;
      live_.reset();
      set(done, Which::Simulated);
      emit fileOpened(done->path);
    };
  });
}

void CompareView::showLive(std::optional<shear::ShearCurveComparison> live, std::size_t samples, const QString& phase) {
  if (!twinRunning_) return;
  if (live) live_ = std::move(live);
  liveSamples_ = samples;
  livePhase_ = phase;
  refresh();
}

void CompareView::openFiles(const QStringList& paths) {
  // Shear exports go to the shear page, videos and images to the drum page; on each the first
  // file is the measurement unless one is open, then each is the simulation.
  QStringList drumFiles;
  bool measuredNext = !measured_;
  for (const QString& path : paths) {
    if (isDrumRecordingFile(QFileInfo(path))) {
      drumFiles << path;
      continue;
    }
    open(path, measuredNext ? Which::Measured : Which::Simulated);
    measuredNext = false;
    pages_->setCurrentIndex(0);
  }
  if (!drumFiles.isEmpty()) {
    drum_->openFiles(drumFiles);
    pages_->setCurrentWidget(drum_);
  }
}

void CompareView::chooseFile(Which which) {
  const QString path = QFileDialog::getOpenFileName(
      this, which == Which::Measured ? tr("Open the measured test") : tr("Open the simulated test"), QString(),
      shearExportFilter());
  if (!path.isEmpty()) open(path, which);
}

std::shared_ptr<const CompareView::Side> CompareView::readSide(const QString& path) {
  auto side = std::make_shared<Side>();
  side->path = path;
  side->exported = shear::readShearExport(path.toStdString());
  if (side->exported.kind != shear::ShearExport::Kind::TimeSeries)
    throw InputError(path.toStdString(), "holds evaluated points, not a time series: a comparison needs the series");
  side->loci = shear::evaluateShearExport(side->exported);
  return side;
}

void CompareView::open(const QString& path, Which which) {
  task().start(tr("Reading %1").arg(QFileInfo(path).fileName()), [this, path, which](TaskContext&) {
    std::shared_ptr<const Side> done = readSide(path);
    return std::function<void()>([this, done, which] {
      set(done, which);
      emit fileOpened(done->path);
    });
  });
}

void CompareView::set(std::shared_ptr<const Side> side, Which which) {
  (which == Which::Measured ? measured_ : simulated_) = std::move(side);
  refresh();
  emit contentChanged();
}

void CompareView::refresh() {
  measuredLabel_->setText(measured_ ? QFileInfo(measured_->path).fileName() : tr("(none)"));
  simulatedLabel_->setText(twinRunning_ ? tr("twin running (%n sample(s) so far)", nullptr, static_cast<int>(liveSamples_))
                           : simulated_  ? QFileInfo(simulated_->path).fileName()
                                         : tr("(none)"));
  runTwin_->setEnabled(measured_ != nullptr && !twinRunning_);
  twinCell_->setEnabled(!twinRunning_);
  comparison_.reset();
  phases_->setRowCount(0);
  if (twinRunning_) {
    // The twin's curve so far on the measured time axis; the R² and the table wait for its end.
    summary_->setText(twinNote_ +
                      (liveSamples_ > 0 ? tr(": %n sample(s) so far, %1; the R² and the table fill when it ends.", nullptr,
                                             static_cast<int>(liveSamples_))
                                              .arg(livePhase_)
                                        : tr("…")));
    if (live_) {
      const shear::ShearCurveComparison copy = *live_;
      const QString title = tr("Twin running: its curve so far");
      curvesChart_->setFactory([copy, title] { return charts::shearComparisonChart(copy, title); });
    } else {
      curvesChart_->setFactory({});
    }
    lociChart_->setFactory({});
    return;
  }
  if (!measured_ || !simulated_) {
    summary_->setText(tr("Open a measured shear test and a simulated one (a twin's export, "
                         "<tt>powdertwin sim shear --export</tt>) to compare them."));
    curvesChart_->setFactory({});
    lociChart_->setFactory({});
    return;
  }
  try {
    comparison_ = shear::compareShearCurves(shear::firstLocusSeries(measured_->exported.series), simulated_->exported.series);
  } catch (const std::invalid_argument& e) {
    summary_->setText(tr("The curves cannot be compared: %1").arg(QString::fromStdString(e.what())));
    return;
  }
  const auto& c = *comparison_;
  QString text = std::isfinite(c.r2)
                     ? tr("<b>R² = %1</b> over %2 measured samples of %3 paired phases; rms difference %4.")
                           .arg(formatNumber(c.r2, 3))
                           .arg(c.samples)
                           .arg(c.phases.size())
                           .arg(formatQuantity(c.rmsDifference / 1e3, "kPa", 3))
                     : tr("No phase of the two tests pairs with the other's.");
  for (const auto& w : c.warnings) text += QStringLiteral("<br>") + tr("Note: %1").arg(QString::fromStdString(w));
  summary_->setText(text);
  for (const auto& p : c.phases) {
    const int row = phases_->rowCount();
    phases_->insertRow(row);
    phases_->setItem(row, 0, textItem(phaseText(p.phase)));
    phases_->setItem(row, 1, textItem(formatNumber(p.sigmaMeasured / 1e3, 3)));
    phases_->setItem(row, 2, textItem(formatNumber(p.sigmaSimulated / 1e3, 3)));
    phases_->setItem(row, 3, textItem(formatNumber(p.tauMeasured / 1e3, 3)));
    phases_->setItem(row, 4, textItem(formatNumber(p.tauSimulated / 1e3, 3)));
    phases_->setItem(row, 5, textItem(formatNumber(p.rmsDifference / 1e3, 3)));
    phases_->setItem(row, 6, textItem(QString::number(p.samples)));
  }
  const QString title = tr("%1 against %2").arg(QFileInfo(simulated_->path).fileName(), QFileInfo(measured_->path).fileName());
  const shear::ShearCurveComparison copy = c;
  curvesChart_->setFactory([copy, title] { return charts::shearComparisonChart(copy, title); });
  if (!measured_->loci.empty() && !simulated_->loci.empty()) {
    const shear::LocusEvaluation m = measured_->loci.front().result, s = simulated_->loci.front().result;
    lociChart_->setFactory([m, s] { return charts::yieldLociChart(m, s, QObject::tr("Yield loci: experiment and simulation")); });
  } else {
    lociChart_->setFactory({});
  }
}

QStringList CompareView::openFilesList() const {
  QStringList paths;
  if (measured_) paths << measured_->path;
  if (simulated_) paths << simulated_->path;
  return paths + drum_->openFilesList();
}

QJsonObject CompareView::saveState() const {
  QJsonObject state;
  state["measured"] = measured_ ? measured_->path : QString();
  state["simulated"] = simulated_ ? simulated_->path : QString();
  if (comparison_ && std::isfinite(comparison_->r2)) state["r2"] = comparison_->r2;
  state["drum"] = drum_->saveState();
  state["page"] = pages_->currentWidget() == drum_ ? QStringLiteral("drum") : QStringLiteral("shear");
  state["twin_cell"] = twinCell() == TwinCell::Small ? QStringLiteral("small") : QStringLiteral("default");
  return state;
}

void CompareView::restoreState(const QJsonObject& state) {
  const QString measured = state.value("measured").toString(), simulated = state.value("simulated").toString();
  if (!measured.isEmpty()) open(measured, Which::Measured);
  if (!simulated.isEmpty()) open(simulated, Which::Simulated);
  setTwinCell(state.value("twin_cell").toString() == QStringLiteral("small") ? TwinCell::Small : TwinCell::Default);
  drum_->restoreState(state.value("drum").toObject());
  pages_->setCurrentIndex(state.value("page").toString() == QStringLiteral("drum") ? 1 : 0);
}

void CompareView::clear() {
  measured_.reset();
  simulated_.reset();
  refresh();
  drum_->clear();
}

// What the page on show holds: exporting the view writes what the user sees.
QList<ChartPanel*> CompareView::charts() const {
  if (pages_->currentWidget() == drum_) return {drum_->chart()};
  return {curvesChart_, lociChart_};
}

QList<NamedTable> CompareView::tables() const {
  if (pages_->currentWidget() == drum_) return {{QStringLiteral("drum_deviations"), drum_->deviationTable()->model()}};
  return {{QStringLiteral("phases"), phases_->model()}};
}

}  // namespace powdertwin::gui
