// SPDX-License-Identifier: Apache-2.0
#include "gui/app/SimulationView.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QSplitter>
#include <QThread>
#include <QVBoxLayout>

#include <chrono>
#include <limits>
#include <cmath>
#include <filesystem>

#include "gui/app/BackgroundTask.h"
#include "gui/app/EmptyHint.h"
#include "gui/app/ErrorDialog.h"
#include "gui/app/ParticleEndView.h"
#include "gui/app/Quantity.h"
#include "libdem/core/Errors.h"
#include "libdem/core/RayleighTimeStep.h"
#include "libdem/io/AtomicFile.h"
#include "libdem/io/Trajectory.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "powdertwin/Version.h"

namespace powdertwin::gui {

// A finished run: its trajectory in the scratch folder, waiting to be saved.
struct SimulationView::Result {
  QString trajectory;
  std::vector<double> frameTimes;
  std::size_t particles = 0;
  long long steps = 0;
  double time = 0.0;
  double particleStepsPerSecond = 0.0;
  double angleDeg = 0.0;
  nlohmann::json parameters;
};

// One numeric parameter: shown in a display unit, stored in SI.
struct SimulationView::Field {
  const char* key;  // the key of `powdertwin sim drum --params`
  QDoubleSpinBox* box;
  double toSI;
  std::function<double&(DrumRunSettings&)> ref;
};

namespace {

constexpr double kRayleighLimit = 0.2;  // LIGGGHTS practice, and libdem's default refusal

double rimSpeed(const DrumRunSettings& s) { return s.conditions.rpm * 2.0 * M_PI / 60.0 * s.conditions.radius; }

// The parameter set with the drum conditions in its "drum" section: what the CLI's --params reads.
nlohmann::json settingsJson(const DrumRunSettings& s) {
  return params::toJson(twin::withDrumConditions(s.set, s.conditions));
}

}  // namespace

SimulationView::SimulationView(BackgroundTask& task, QWidget* parent) : View(task, parent) {
  auto* geometry = new QFormLayout;
  auto* particles = new QFormLayout;
  auto* contact = new QFormLayout;
  auto* drag = new QFormLayout;
  auto* runForm = new QFormLayout;
  buildEditor(geometry, particles, contact, drag, runForm);

  auto* editor = new QWidget;
  auto* editorLayout = new QVBoxLayout(editor);
  const auto group = [&](const QString& title, QFormLayout* form) {
    auto* box = new QGroupBox(title);
    box->setLayout(form);
    editorLayout->addWidget(box);
  };
  group(tr("Drum"), geometry);
  group(tr("Particles (NMC-622, coarse-grained)"), particles);
  group(tr("Contact laws"), contact);
  group(tr("Air drag (eq. 21–22)"), drag);
  group(tr("Run"), runForm);
  editorLayout->addStretch();
  auto* scroll = new QScrollArea;
  scroll->setWidget(editor);
  scroll->setWidgetResizable(true);
  scroll->setMinimumWidth(450);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);

  derived_ = new QLabel;
  derived_->setObjectName("simDerived");
  derived_->setWordWrap(true);
  validationLabel_ = new QLabel;
  validationLabel_->setObjectName("simValidation");
  validationLabel_->setWordWrap(true);
  validationLabel_->setStyleSheet("color: #b03a10; font-weight: bold;");
  run_ = new QPushButton(tr("Run"));
  run_->setObjectName("simRun");
  run_->setDefault(true);
  save_ = new QPushButton(tr("Save run (HDF5 + XDMF)…"));
  save_->setObjectName("simSave");
  save_->setEnabled(false);
  saveParams_ = new QPushButton(tr("Save parameters…"));
  saveParams_->setToolTip(tr("Parameter set (JSON) for `powdertwin sim drum --params`"));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(save_);
  buttons->addWidget(saveParams_);
  auto* left = new QWidget;
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  leftLayout->addWidget(scroll, 1);
  leftLayout->addWidget(derived_);
  leftLayout->addWidget(validationLabel_);
  leftLayout->addLayout(buttons);

  endView_ = new ParticleEndView;
  endView_->setObjectName("simEndView");
  stats_ = new QLabel(tr("Not run yet"));
  stats_->setObjectName("simStats");
  QFont mono = stats_->font();
  mono.setPointSizeF(mono.pointSizeF() * 1.1);
  stats_->setFont(mono);
  auto* right = new QWidget;
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->setContentsMargins(0, 0, 0, 0);
  rightLayout->addWidget(endView_, 1);
  rightLayout->addWidget(stats_);
  savedList_ = new QListWidget;
  savedList_->setObjectName("simSavedRuns");
  savedList_->setMaximumHeight(90);
  savedList_->setToolTip(tr("Runs saved as HDF5 + XDMF (the project keeps them)"));
  addEmptyHint(savedList_, tr("Set the drum and the parameters on the left and press <i>Run</i>; <i>Save run…</i> "
                              "keeps a run (HDF5 + XDMF) and lists it here."));
  rightLayout->addWidget(new QLabel(tr("Saved runs")));
  rightLayout->addWidget(savedList_);

  auto* splitter = new QSplitter(Qt::Horizontal);
  splitter->addWidget(left);
  splitter->addWidget(right);
  splitter->setStretchFactor(1, 1);
  splitter->setSizes({470, 800});
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->addWidget(splitter);

  connect(run_, &QPushButton::clicked, this, &SimulationView::run);
  connect(save_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save run"), "drum_run.h5", tr("HDF5 trajectory (*.h5)"));
    if (path.isEmpty()) return;
    try {
      saveRun(path);
    } catch (...) {
      showError(this, describeError(std::current_exception(), tr("Saving the run")));
    }
  });
  connect(saveParams_, &QPushButton::clicked, this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save parameters"), "drum_params.json", tr("JSON (*.json)"));
    if (path.isEmpty()) return;
    try {
      writeTextAtomically(path.toStdString(), settingsJson(settings()).dump(2) + "\n");
    } catch (...) {
      showError(this, describeError(std::current_exception(), tr("Saving the parameters")));
    }
  });
  validate();
}

SimulationView::~SimulationView() = default;

void SimulationView::buildEditor(QFormLayout* geometry, QFormLayout* particles, QFormLayout* contact,
                                 QFormLayout* drag, QFormLayout* runForm) {
  const DrumRunSettings defaults;
  base_ = defaults;
  const auto add = [&](QFormLayout* form, const char* key, const QString& label, const QString& unit, double toSI,
                       double lo, double hi, int decimals, std::function<double&(DrumRunSettings&)> ref,
                       const QString& tip = {}) {
    auto* box = new QDoubleSpinBox;
    box->setObjectName(QStringLiteral("sim_") + key);
    box->setRange(lo, hi);
    box->setDecimals(decimals);
    if (!unit.isEmpty()) box->setSuffix(QStringLiteral(" ") + unit);
    box->setToolTip(tip);
    box->setKeyboardTracking(false);
    DrumRunSettings copy = defaults;
    box->setValue(ref(copy) / toSI);
    form->addRow(label, box);
    fields_.push_back(std::make_unique<Field>(Field{key, box, toSI, std::move(ref)}));
    connect(box, &QDoubleSpinBox::valueChanged, this, &SimulationView::validate);
    return box;
  };
  using S = DrumRunSettings;
  add(geometry, "radius", tr("Inner radius"), "mm", 1e-3, 1, 1000, 2, [](S& s) -> double& { return s.conditions.radius; });
  add(geometry, "length", tr("Axial length"), "mm", 1e-3, 1, 2000, 2, [](S& s) -> double& { return s.conditions.length; },
      tr("12 mm gives about 2,000 particles; 120 mm the anchor's 19,683"));
  add(geometry, "fill", tr("Fill (bulk)"), "%", 1e-2, 1, 90, 1, [](S& s) -> double& { return s.conditions.fill; });
  add(geometry, "rpm", tr("Speed"), "rpm", 1, 0, 500, 1, [](S& s) -> double& { return s.conditions.rpm; });

  add(particles, "particle_diameter", tr("Diameter"), "mm", 1e-3, 0.01, 100, 3,
      [](S& s) -> double& { return s.set.particles.sizes.front().diameter; },
      tr("One size; a parameter set with a size distribution keeps its classes until this is edited"));
  add(particles, "density", tr("Density"), "kg/m³", 1, 1, 30000, 0, [](S& s) -> double& { return s.set.particles.density; });
  add(particles, "packing_fraction", tr("Assumed packing"), "", 1, 0.05, 0.74, 3,
      [](S& s) -> double& { return s.conditions.packingFraction; }, tr("Sets the particle count from the fill"));

  add(contact, "youngs_modulus", tr("Young's modulus"), "MPa", 1e6, 0.001, 1e6, 3,
      [](S& s) -> double& { return s.set.particles.youngsModulus; });
  add(contact, "poisson_ratio", tr("Poisson ratio"), "", 1, -0.99, 0.49, 3,
      [](S& s) -> double& { return s.set.particles.poissonRatio; });
  add(contact, "restitution", tr("Restitution"), "", 1, 0.01, 1, 3,
      [](S& s) -> double& { return s.set.particleParticle.restitution; });
  add(contact, "static_friction", tr("Sliding friction μs (stick)"), "", 1, 0, 5, 3,
      [](S& s) -> double& { return s.set.particleParticle.staticFriction; });
  add(contact, "dynamic_friction", tr("Sliding friction μd (slide)"), "", 1, 0, 5, 3,
      [](S& s) -> double& { return s.set.particleParticle.dynamicFriction; },
      tr("Equal to μs: one coefficient, as LIGGGHTS"));
  add(contact, "cylinder_friction", tr("Friction at the cylinder"), "", 1, 0, 5, 3,
      [](S& s) -> double& { return s.set.wall.staticFriction; });
  add(contact, "end_wall_friction", tr("Friction at the end walls"), "", 1, 0, 5, 3,
      [](S& s) -> double& { return s.set.endWalls.staticFriction; });
  add(contact, "rolling_friction", tr("Rolling friction"), "", 1, 0, 5, 3,
      [](S& s) -> double& { return s.set.particleParticle.rollingFriction; },
      tr("Particle-particle; 0 switches rolling resistance off"));
  rollingModel_ = new QComboBox;
  rollingModel_->setObjectName("sim_rolling_model");
  rollingModel_->addItem(tr("EPSD2 (elastic–plastic spring–dashpot)"), int(dem::RollingModel::EPSD2));
  rollingModel_->addItem(tr("CDT (constant directional torque)"), int(dem::RollingModel::CDT));
  contact->addRow(tr("Rolling model"), rollingModel_);
  connect(rollingModel_, &QComboBox::currentIndexChanged, this, &SimulationView::validate);
  add(contact, "cohesion_energy_density", tr("Cohesion energy density (SJKR)"), "kJ/m³", 1e3, 0, 1e6, 2,
      [](S& s) -> double& { return s.set.particleParticle.cohesionEnergyDensity; }, tr("Particle-particle"));

  add(drag, "drag_alpha", tr("Coarse-graining factor α_CG"), "", 1, 0, 1000, 1,
      [](S& s) -> double& { return s.set.drag.alphaCG; }, tr("0 switches air drag off; the paper uses 75–100"));
  add(drag, "air_density", tr("Air density"), "kg/m³", 1, 0.01, 100, 3,
      [](S& s) -> double& { return s.set.drag.airDensity; });
  add(drag, "air_viscosity", tr("Air viscosity"), "µPa·s", 1e-6, 0.1, 1000, 2,
      [](S& s) -> double& { return s.set.drag.airViscosity; });
  airFrame_ = new QComboBox;
  airFrame_->setObjectName("sim_air_frame");
  airFrame_->addItem(tr("at rest in the lab"), int(params::AirFrame::Lab));
  airFrame_->addItem(tr("turning with the drum"), int(params::AirFrame::Drum));
  drag->addRow(tr("Air"), airFrame_);
  connect(airFrame_, &QComboBox::currentIndexChanged, this, &SimulationView::validate);

  add(runForm, "spin_up", tr("Spin-up before recording"), "s", 1, 0, 1000, 3,
      [](S& s) -> double& { return s.conditions.spinUp; });
  add(runForm, "seconds", tr("Recorded rotation"), "s", 1, 0.001, 1000, 3, [](S& s) -> double& { return s.conditions.record; });
  add(runForm, "time_step", tr("Time step"), "µs", 1e-6, 0.01, 10000, 2, [](S& s) -> double& { return s.conditions.timeStep; });
  add(runForm, "frame_interval", tr("Trajectory frame every"), "ms", 1e-3, 0.01, 10000, 2,
      [](S& s) -> double& { return s.frameInterval; });
  add(runForm, "settle_time", tr("Settling at most"), "s", 1, 0, 100, 3,
      [](S& s) -> double& { return s.conditions.settleTime; });
  add(runForm, "skin", tr("Neighbour skin"), "mm", 1e-3, 0.001, 100, 3, [](S& s) -> double& { return s.conditions.skin; });
  seed_ = new QSpinBox;
  seed_->setObjectName("sim_seed");
  seed_->setRange(0, std::numeric_limits<int>::max());
  seed_->setValue(static_cast<int>(defaults.conditions.seed % std::numeric_limits<int>::max()));
  runForm->addRow(tr("Seed (particle placement)"), seed_);
  threads_ = new QSpinBox;
  threads_->setObjectName("sim_threads");
  threads_->setRange(1, std::max(1, QThread::idealThreadCount()));
  threads_->setValue(std::min(2, std::max(1, QThread::idealThreadCount())));
  runForm->addRow(tr("Threads"), threads_);
  forceDt_ = new QCheckBox(tr("accept a time step above 20 % of the Rayleigh time"));
  forceDt_->setObjectName("sim_force_dt");
  runForm->addRow(forceDt_);
  connect(seed_, &QSpinBox::valueChanged, this, &SimulationView::validate);
  connect(threads_, &QSpinBox::valueChanged, this, &SimulationView::validate);
  connect(forceDt_, &QCheckBox::toggled, this, &SimulationView::validate);
}

DrumRunSettings SimulationView::settings() const {
  DrumRunSettings s = base_;
  const double firstDiameter = s.set.particles.sizes.front().diameter;
  for (const auto& f : fields_) {
    // Dividing by an exact power of ten (20 µs -> 20 / 1e6) gives the double nearest to the SI
    // value; multiplying by 1e-6 would not, and the step count of a run would shift by one.
    const double inverse = std::round(1.0 / f->toSI);
    f->ref(s) = inverse > 1.0 ? f->box->value() / inverse : f->box->value() * f->toSI;
  }
  // An edited diameter makes the distribution one size; else the set's classes stay.
  auto& sizes = s.set.particles.sizes;
  if (sizes.size() > 1 && sizes.front().diameter != firstDiameter) sizes = {{sizes.front().diameter, 1.0}};
  // The walls have one coefficient each (static = dynamic, as LIGGGHTS).
  s.set.wall.dynamicFriction = s.set.wall.staticFriction;
  s.set.endWalls.dynamicFriction = s.set.endWalls.staticFriction;
  const auto model = static_cast<dem::RollingModel>(rollingModel_->currentData().toInt());
  for (auto* c : {&s.set.particleParticle, &s.set.wall, &s.set.endWalls}) c->rolling = model;
  s.set.drag.frame = static_cast<params::AirFrame>(airFrame_->currentData().toInt());
  s.conditions.seed = static_cast<std::uint64_t>(seed_->value());
  s.conditions.threads = threads_->value();
  s.conditions.forceTimeStep = forceDt_->isChecked();
  return s;
}

void SimulationView::setSettings(const DrumRunSettings& s) {
  base_ = s;
  DrumRunSettings copy = s;
  for (const auto& f : fields_) {
    const QSignalBlocker block(f->box);
    f->box->setValue(f->ref(copy) / f->toSI);
  }
  {
    const QSignalBlocker b1(rollingModel_), b2(seed_), b3(threads_), b4(forceDt_), b5(airFrame_);
    rollingModel_->setCurrentIndex(s.set.particleParticle.rolling == dem::RollingModel::CDT ? 1 : 0);
    airFrame_->setCurrentIndex(s.set.drag.frame == params::AirFrame::Drum ? 1 : 0);
    seed_->setValue(static_cast<int>(s.conditions.seed % std::numeric_limits<int>::max()));
    threads_->setValue(std::clamp(s.conditions.threads, threads_->minimum(), threads_->maximum()));
    forceDt_->setChecked(s.conditions.forceTimeStep);
  }
  validate();
}

void SimulationView::validate() {
  const DrumRunSettings s = settings();
  QString problem;
  dem::DrumParameters engine;
  try {
    params::validate(s.set);
    engine = twin::drumParameters(s.set, s.conditions);
    dem::validate(engine);
  } catch (const std::exception& e) {
    problem = QString::fromStdString(e.what());
  }
  // The time step against the Rayleigh time of the smallest particle (eq. 17).
  double dMin = 1e300;
  for (const auto& c : s.set.particles.sizes) dMin = std::min(dMin, c.diameter);
  const double tR = dem::rayleighTimeStep(0.5 * dMin, s.set.particles.density, s.set.particles.youngsModulus,
                                          s.set.particles.poissonRatio);
  const double dt = s.conditions.timeStep;
  const double fraction = dt / tR;
  if (problem.isEmpty() && !(fraction <= kRayleighLimit) && !s.conditions.forceTimeStep) {
    problem = tr("time step %1 is %2 % of the Rayleigh time %3; at most 20 % is stable — lower it or tick "
                 "“accept a time step above 20 %”")
                  .arg(formatQuantity(dt * 1e6, "µs", 2), formatNumber(fraction * 100, 0),
                       formatQuantity(tR * 1e6, "µs", 1));
  }
  if (problem.isEmpty() && s.frameInterval < dt)
    problem = tr("the trajectory frame interval is shorter than the time step");
  validation_ = problem;
  validationLabel_->setText(problem.isEmpty() ? QString() : tr("Cannot run: %1").arg(problem));
  validationLabel_->setVisible(!problem.isEmpty());

  QString derived;
  if (problem.isEmpty() || std::isfinite(tR)) {
    const long long n = problem.isEmpty() ? static_cast<long long>(dem::drumParticleCount(engine)) : -1;
    const double omega = s.conditions.rpm * 2.0 * M_PI / 60.0;
    const double froude = omega * omega * s.conditions.radius / 9.81;
    derived = tr("Particles: %1 · Froude number ω²R/g: %2 · rim speed %3\nRayleigh time %4 · time step = %5 % of it · "
                 "%6 steps per simulated second")
                  .arg(n >= 0 ? QString::number(n) : QStringLiteral("–"), formatNumber(froude, 3),
                       formatQuantity(rimSpeed(s), "m/s", 3), formatQuantity(tR * 1e6, "µs", 1),
                       formatNumber(fraction * 100, 1), formatNumber(1.0 / dt, 0));
  }
  derived_->setText(derived);
  run_->setEnabled(problem.isEmpty() && !running_);
  endView_->setDrum(s.conditions.radius, std::max(2.0 * rimSpeed(s), 0.05));
}

void SimulationView::showLive(const std::vector<EndViewParticle>& particles, double time, long long steps,
                              double pps, const QString& phase) {
  liveTime_ = time;
  liveSteps_ = steps;
  const QString line = tr("%1 · simulated time %2 · %3 steps · %4 particle-steps/s")
                           .arg(phase, formatQuantity(time, "s", 4), QString::number(steps),
                                pps > 0 ? QLocale().toString(pps, 'g', 3) : QStringLiteral("–"));
  stats_->setText(line);
  endView_->setParticles(particles, tr("%1\nt = %2").arg(phase, formatQuantity(time, "s", 3)));
}

namespace {

std::vector<EndViewParticle> endViewOf(const dem::Snapshot& s) {
  std::vector<EndViewParticle> out(s.position.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = {static_cast<float>(s.position[i].x()), static_cast<float>(s.position[i].z()),
              static_cast<float>(s.position[i].y()), static_cast<float>(s.radius[i]),
              static_cast<float>(s.velocity[i].norm())};
  }
  return out;
}

}  // namespace

void SimulationView::run() {
  validate();
  if (!validation_.isEmpty() || running_) return;
  const DrumRunSettings s = settings();
  const QString trajectory = QDir(scratch_.path()).filePath(QStringLiteral("run_%1.h5").arg(++runCounter_));
  running_ = true;
  run_->setEnabled(false);
  liveTime_ = 0;
  liveSteps_ = 0;
  stats_->setText(tr("Building the drum…"));
  emit contentChanged();

  connect(&task(), &BackgroundTask::finished, this, [this] {
    if (!running_) return;
    running_ = false;
    validate();
    emit runFinished(result_ != nullptr && result_->steps == liveSteps_);
  }, Qt::SingleShotConnection);

  task().start(tr("Simulating the drum"), [this, s, trajectory](TaskContext& context) -> std::function<void()> {
    using Clock = std::chrono::steady_clock;
    auto lastShown = Clock::now() - std::chrono::seconds(1);
    auto phaseStart = Clock::now();
    std::int64_t phaseSteps = 0;
    std::string phaseName;
    dem::Snapshot live;
    // At most ~20 pictures a second reach the window, whatever the step rate.
    const auto publish = [&](const dem::Simulation& sim, const QString& phase, bool force) {
      const auto now = Clock::now();
      if (!force && now - lastShown < std::chrono::milliseconds(50)) return;
      lastShown = now;
      sim.snapshotInto(live);
      const double seconds = std::chrono::duration<double>(now - phaseStart).count();
      const double pps = seconds > 0 ? double(sim.particleCount()) * double(live.step - phaseSteps) / seconds : 0.0;
      auto particles = endViewOf(live);
      const double t = live.time;
      const long long steps = live.step;
      context.postToUi([this, particles = std::move(particles), t, steps, pps, phase] {
        showLive(particles, t, steps, pps, phase);
      });
    };
    const nlohmann::json parameters = settingsJson(s);
    auto result = std::make_shared<Result>();
    result->trajectory = trajectory;
    result->parameters = parameters;
    std::unique_ptr<dem::TrajectoryWriter> writer;

    twin::DrumTwinHooks hooks;
    hooks.cancel = context.cancelFlag();
    hooks.progress = [&](const char* phase, double f) {
      const double at = std::string(phase) == "settling" ? 0.0 : std::string(phase) == "spin-up" ? 0.15 : 0.3;
      const double span = std::string(phase) == "settling" ? 0.15 : std::string(phase) == "spin-up" ? 0.15 : 0.7;
      context.reportProgress(at + span * f, QObject::tr("Drum twin: %1").arg(QString::fromUtf8(phase)));
    };
    hooks.watch = [&](const dem::Simulation& sim, const char* phase) {
      if (phaseName != phase) {
        phaseName = phase;
        phaseStart = Clock::now();
        phaseSteps = sim.stepCount();
      }
      const QString label = phaseName == "settling" ? QObject::tr("Settling")
                                                    : QObject::tr("Rotating at %1 rpm").arg(formatNumber(s.conditions.rpm, 1));
      publish(sim, label, false);
    };
    hooks.stateInterval = s.frameInterval;
    hooks.onState = [&](const dem::Snapshot& state) {
      if (!writer) {
        dem::TrajectoryInfo info;
        info.parameters = parameters.dump();
        info.seed = s.conditions.seed;
        info.timeStep = s.conditions.timeStep;
        info.wallNames = {"cylinder", "front", "back"};
        writer = std::make_unique<dem::TrajectoryWriter>(trajectory.toStdString(), info, state);
      }
      writer->writeFrame(state);
    };
    const auto start = Clock::now();
    const twin::DrumTwinResult run = twin::runDrumTwin(s.set, s.conditions, twin::defaultTwinCamera(s.conditions.radius), hooks);
    if (run.cancelled) throw TaskCancelled{};
    writer->close();
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    result->frameTimes = writer->frameTimes();
    result->particles = run.particles;
    result->steps = run.steps;
    result->time = run.endTime;
    result->particleStepsPerSecond = seconds > 0 ? double(run.particles) * double(run.steps) / seconds : 0.0;
    result->angleDeg = run.analysis.angleDeg;
    std::shared_ptr<const Result> done = result;
    return [this, done] {
      result_ = done;
      liveSteps_ = done->steps;
      liveTime_ = done->time;
      save_->setEnabled(true);
      stats_->setText(tr("Finished · %1 particles · simulated time %2 · %3 steps · %4 particle-steps/s · %5 frames · "
                         "dynamic angle %6°")
                          .arg(done->particles)
                          .arg(formatQuantity(done->time, "s", 4))
                          .arg(done->steps)
                          .arg(QLocale().toString(done->particleStepsPerSecond, 'g', 3))
                          .arg(done->frameTimes.size())
                          .arg(formatNumber(done->angleDeg, 1)));
    };
  });
}

QString SimulationView::saveRun(const QString& path) {
  if (!result_) throw std::invalid_argument("there is no completed run to save");
  std::filesystem::path target = path.toStdString();
  if (target.extension() != ".h5") target += ".h5";
  writeAtomically(target, [&](const std::filesystem::path& tmp) {
    std::filesystem::copy_file(result_->trajectory.toStdString(), tmp, std::filesystem::copy_options::overwrite_existing);
  });
  std::filesystem::path xdmf = target;
  xdmf.replace_extension(".xdmf");
  writeTextAtomically(xdmf, dem::trajectoryXdmf(target.filename().string(), result_->particles, result_->frameTimes));
  const QString file = QFileInfo(QString::fromStdString(target.string())).absoluteFilePath();
  savedRuns_.removeIf([&](const SavedRun& r) { return r.file == file; });  // saved over: listed once, as now
  savedRuns_.append({file, static_cast<qint64>(result_->particles), result_->steps,
                     static_cast<qint64>(result_->frameTimes.size()), result_->time, result_->angleDeg});
  listSavedRuns();
  emit contentChanged();
  return QString::fromStdString(xdmf.string());
}

void SimulationView::listSavedRuns() {
  savedList_->clear();
  for (const SavedRun& r : savedRuns_) {
    auto* item = new QListWidgetItem(tr("%1 · %2 particles · %3 simulated · %4 steps · %5 frames · dynamic angle %6°")
                                         .arg(QFileInfo(r.file).fileName())
                                         .arg(r.particles)
                                         .arg(formatQuantity(r.time, "s", 4))
                                         .arg(r.steps)
                                         .arg(r.frames)
                                         .arg(formatNumber(r.angleDeg, 1)));
    item->setToolTip(QDir::toNativeSeparators(r.file));
    savedList_->addItem(item);
  }
}

QJsonObject SimulationView::saveState() const {
  QJsonObject state;
  state["parameters"] = QJsonDocument::fromJson(QByteArray::fromStdString(settingsJson(settings()).dump())).object();
  state["frame_interval"] = settings().frameInterval;
  state["threads"] = threads_->value();
  state["force_time_step"] = forceDt_->isChecked();
  if (result_) {
    state["last_run"] = QJsonObject{{"particles", static_cast<qint64>(result_->particles)},
                                    {"steps", static_cast<qint64>(result_->steps)},
                                    {"time", result_->time},
                                    {"frames", static_cast<qint64>(result_->frameTimes.size())},
                                    {"particle_steps_per_s", result_->particleStepsPerSecond}};
  }
  QJsonArray runs;
  for (const SavedRun& r : savedRuns_)
    runs.append(QJsonObject{{"files", QJsonArray{r.file}}, {"particles", r.particles}, {"steps", r.steps},
                            {"frames", r.frames}, {"time", r.time}, {"angle_deg", r.angleDeg}});
  state["saved_runs"] = runs;
  return state;
}

void SimulationView::restoreState(const QJsonObject& state) {
  DrumRunSettings s = settings();
  const QJsonObject p = state.value("parameters").toObject();
  if (!p.isEmpty()) {
    // The project keeps the parameter set in its JSON form; one reader checks it.
    try {
      const std::string text = QJsonDocument(p).toJson(QJsonDocument::Compact).toStdString();
      s.set = params::parameterSetFromJson(nlohmann::json::parse(text), "project: simulation parameters");
      s.conditions = twin::drumConditions(s.set, s.conditions);
    } catch (const std::exception& e) {
      showError(this, describeError(std::current_exception(), tr("Reading the simulation parameters of the project")));
    }
  }
  s.frameInterval = state.value("frame_interval").toDouble(s.frameInterval);
  s.conditions.threads = state.value("threads").toInt(s.conditions.threads);
  s.conditions.forceTimeStep = state.value("force_time_step").toBool();
  setSettings(s);
  // The runs saved before; one whose file is gone was dropped (and named) by the window.
  savedRuns_.clear();
  for (const auto& v : state.value("saved_runs").toArray()) {
    const QJsonObject r = v.toObject();
    const QJsonArray files = r.value("files").toArray();
    if (files.isEmpty()) continue;
    savedRuns_.append({files.first().toString(), r.value("particles").toInteger(), r.value("steps").toInteger(),
                       r.value("frames").toInteger(), r.value("time").toDouble(), r.value("angle_deg").toDouble()});
  }
  listSavedRuns();
}

}  // namespace powdertwin::gui
