// powdertwin sim drum: runs the embedded DEM twin of the rotating drum and writes an HDF5
// trajectory (with an XDMF file beside it for ParaView) and, on request, a checkpoint from
// which a later run continues bit-identically.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "libanalysis/common/InputError.h"
#include "libanalysis/common/TextPosition.h"
#include "libdem/core/Errors.h"
#include "libdem/io/AtomicFile.h"
#include "libdem/io/Trajectory.h"
#include "libdem/scenes/DrumScene.h"
#include "powdertwin/Version.h"
#include "tools/powdertwin/Commands.h"
#include "tools/powdertwin/OpenMpWaitPolicy.h"

namespace powdertwin::cli {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

struct SimDrumOptions {
  dem::DrumParameters p;
  double rpm = 44.0;
  double seconds = 1.0;
  double frameInterval = 0.01;  // s between trajectory frames
  std::string out;
  std::string paramsFile;
  std::string checkpoint;
  std::string resume;
  bool json = false;
  bool quiet = false;
};

// Every key a parameter file may hold, bound to its field.
struct Binding {
  const char* key;
  double* value;
};

std::vector<Binding> bindings(SimDrumOptions& o) {
  auto& p = o.p;
  return {{"radius", &p.radius},
          {"length", &p.length},
          {"particle_diameter", &p.particleDiameter},
          {"diameter_spread", &p.diameterSpread},
          {"density", &p.density},
          {"youngs_modulus", &p.youngsModulus},
          {"poisson_ratio", &p.poissonRatio},
          {"restitution", &p.restitution},
          {"static_friction", &p.staticFriction},
          {"dynamic_friction", &p.dynamicFriction},
          {"cylinder_friction", &p.cylinderFriction},
          {"end_wall_friction", &p.endWallFriction},
          {"rolling_friction", &p.rollingFriction},
          {"cohesion_energy_density", &p.cohesionEnergyDensity},
          {"drag_alpha", &p.drag.alphaCG},
          {"air_density", &p.drag.airDensity},
          {"air_viscosity", &p.drag.airViscosity},
          {"fill", &p.fill},
          {"packing_fraction", &p.packingFraction},
          {"time_step", &p.timeStep},
          {"skin", &p.skin},
          {"settle_time", &p.settleTime},
          {"rpm", &o.rpm},
          {"seconds", &o.seconds},
          {"frame_interval", &o.frameInterval}};
}

void applyJson(SimDrumOptions& o, const json& j, const std::string& file) {
  if (!j.is_object()) throw InputError(file, 1, 1, "expected a JSON object of drum parameters");
  auto binds = bindings(o);
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& key = it.key();
    if (key == "seed") {
      if (!it->is_number_unsigned()) throw InputError(file, "'seed' must be a non-negative integer");
      o.p.seed = it->get<std::uint64_t>();
      continue;
    }
    if (key == "rolling_model") {
      const std::string m = it->is_string() ? it->get<std::string>() : "";
      if (m == "cdt") o.p.rollingModel = dem::RollingModel::CDT;
      else if (m == "epsd2") o.p.rollingModel = dem::RollingModel::EPSD2;
      else throw InputError(file, "'rolling_model' must be \"cdt\" or \"epsd2\"");
      continue;
    }
    if (key == "threads" || key == "powdertwin_version" || key == "program") continue;  // informational
    const auto b = std::find_if(binds.begin(), binds.end(), [&](const Binding& x) { return key == x.key; });
    if (b == binds.end()) throw InputError(file, "unknown parameter '" + key + "'");
    if (!it->is_number()) throw InputError(file, "'" + key + "' must be a number (SI units)");
    const double v = it->get<double>();
    if (!std::isfinite(v)) throw InputError(file, "'" + key + "' is not finite");
    *b->value = v;
  }
}

void readParamsFile(SimDrumOptions& o, const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "cannot open the parameter file");
  std::ostringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    const auto [line, col] = lineAndColumn(text, e.byte == 0 ? 0 : e.byte - 1);
    std::string what = e.what();
    const auto colon = what.find(": ", what.find("parse error"));
    throw InputError(file, line, col, "not valid JSON" + (colon == std::string::npos ? "" : what.substr(colon)));
  }
  applyJson(o, j, file);
}

json parametersJson(const SimDrumOptions& o) {
  json j;
  SimDrumOptions copy = o;
  for (const auto& b : bindings(copy)) j[b.key] = *b.value;
  j["seed"] = o.p.seed;
  j["rolling_model"] = o.p.rollingModel == dem::RollingModel::CDT ? "cdt" : "epsd2";
  j["threads"] = o.p.threads;
  j["program"] = kProgramName;
  j["powdertwin_version"] = kVersion;
  return j;
}

class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : on_(enabled && ::isatty(STDERR_FILENO)) {}
  void show(const char* phase, double fraction) {
    if (!on_) return;
    const int width = 30;
    const int fill = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * width);
    std::fprintf(stderr, "\r%-9s [%s%s] %5.1f %%", phase, std::string(static_cast<std::size_t>(fill), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - fill), ' ').c_str(), 100.0 * fraction);
    std::fflush(stderr);
  }
  void done() {
    if (on_) std::fprintf(stderr, "\n");
  }

 private:
  bool on_;
};

std::atomic<bool> gInterrupted{false};
extern "C" void onInterrupt(int) { gInterrupted.store(true); }

void runSimDrum(SimDrumOptions o, const CLI::App& cmd) {
  if (o.p.threads > 1) preferPassiveOpenMpWait();
  // Parameters: file first, then the flags given on the command line override it; a resumed
  // run takes everything from its checkpoint.
  if (!o.resume.empty()) {
    std::string meta;
    try {
      meta = dem::Simulation::readCheckpointMetadata(o.resume);
    } catch (const dem::FileFormatError& e) {
      throw InputError(o.resume, e.what());
    }
    SimDrumOptions saved = o;
    try {
      applyJson(saved, json::parse(meta), o.resume);
    } catch (const json::exception&) {
      throw InputError(o.resume, "checkpoint parameters are not readable");
    }
    const double seconds = o.seconds;
    const double interval = o.frameInterval;
    const int threads = o.p.threads;
    o = saved;
    if (cmd.count("--seconds")) o.seconds = seconds;
    if (cmd.count("--frame-interval")) o.frameInterval = interval;
    o.p.threads = threads;
  }
  if (!(o.seconds > 0.0) || !std::isfinite(o.seconds)) throw std::invalid_argument("--seconds must be positive");
  if (!(o.frameInterval > 0.0) || !std::isfinite(o.frameInterval))
    throw std::invalid_argument("--frame-interval must be positive");
  if (o.out.empty()) throw std::invalid_argument("--out RUN.h5 is required");

  dem::DrumScene scene = dem::buildDrum(o.p);
  ProgressBar bar(!o.quiet && !o.json);
  std::signal(SIGINT, onInterrupt);
  dem::RunControl control;
  control.cancel = &gInterrupted;
  if (o.resume.empty()) {
    dem::RunControl settle = control;
    settle.progress = [&](std::int64_t done, std::int64_t total) {
      bar.show("settling", static_cast<double>(done) / static_cast<double>(total));
    };
    dem::settleDrum(scene, settle);
    dem::startRotation(scene, o.rpm);
    bar.done();
  } else {
    try {
      scene.sim.loadCheckpoint(o.resume);
    } catch (const dem::FileFormatError& e) {
      throw InputError(o.resume, e.what());
    }
  }
  scene.sim.prepare();
  if (gInterrupted.load()) throw std::runtime_error("interrupted");

  const double dt = o.p.timeStep;
  const auto totalSteps = static_cast<std::int64_t>(std::llround(o.seconds / dt));
  const auto frameSteps = std::max<std::int64_t>(1, std::llround(o.frameInterval / dt));
  const json params = parametersJson(o);
  const dem::TrajectoryInfo info = dem::trajectoryInfo(scene.sim, params.dump(), o.p.seed);

  const fs::path out(o.out);
  std::vector<double> frameTimes;
  std::int64_t stepsRun = 0;
  const auto t0 = std::chrono::steady_clock::now();
  writeAtomically(out, [&](const fs::path& tmp) {
    dem::TrajectoryWriter writer(tmp, info, scene.sim.snapshot());
    dem::RunControl c = control;
    c.progress = [&](std::int64_t done, std::int64_t total) {
      bar.show("running", static_cast<double>(done) / static_cast<double>(total));
    };
    c.progressInterval = 200;
    const dem::RunResult r = dem::recordTrajectory(scene.sim, writer, totalSteps, frameSteps, c);
    stepsRun = r.steps;
    if (r.cancelled) throw std::runtime_error("interrupted: nothing written");
    writer.close();
    frameTimes = writer.frameTimes();
  });
  bar.done();
  fs::path xdmf = out;
  xdmf.replace_extension(".xdmf");
  writeTextAtomically(xdmf, dem::trajectoryXdmf(out.filename().string(), scene.sim.particleCount(), frameTimes));
  if (!o.checkpoint.empty()) scene.sim.saveCheckpoint(o.checkpoint, params.dump());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  if (o.json) {
    json r;
    r["out"] = out.string();
    r["xdmf"] = xdmf.string();
    r["particles"] = scene.sim.particleCount();
    r["steps"] = stepsRun;
    r["frames"] = frameTimes.size();
    r["time"] = scene.sim.time();
    r["kinetic_energy"] = scene.sim.kineticEnergy();
    r["wall_seconds"] = wall;
    r["parameters"] = params;
    if (!o.checkpoint.empty()) r["checkpoint"] = o.checkpoint;
    std::cout << r.dump(2) << "\n";
  } else {
    std::printf("wrote %s (%zu frames, %zu particles, %lld steps to t = %.4g s) and %s\n", out.string().c_str(),
                frameTimes.size(), scene.sim.particleCount(), static_cast<long long>(stepsRun), scene.sim.time(),
                xdmf.string().c_str());
    if (!o.checkpoint.empty()) std::printf("checkpoint %s\n", o.checkpoint.c_str());
  }
}

}  // namespace

void addSimCommands(CLI::App& app) {
  auto* group = app.add_subcommand("sim", "Run the embedded DEM twins");
  group->require_subcommand(1);
  auto o = std::make_shared<SimDrumOptions>();
  auto* drum = group->add_subcommand("drum", "Rotating drum: fill, settle, rotate; HDF5 + XDMF trajectory");
  drum->add_option("--rpm", o->rpm, "drum speed in rev/min")->capture_default_str();
  drum->add_option("--seconds", o->seconds, "simulated rotation time in s")->capture_default_str();
  drum->add_option("--out", o->out, "trajectory file RUN.h5 (RUN.xdmf is written beside it)")->required();
  drum->add_option("--params", o->paramsFile, "JSON file of drum parameters (SI units; flags override it)");
  drum->add_option("--length", o->p.length, "axial drum length in m")->capture_default_str();
  drum->add_option("--radius", o->p.radius, "inner drum radius in m")->capture_default_str();
  drum->add_option("--diameter", o->p.particleDiameter, "particle diameter in m")->capture_default_str();
  drum->add_option("--fill", o->p.fill, "bulk fill fraction")->capture_default_str();
  drum->add_option("--seed", o->p.seed, "seed of the particle placement")->capture_default_str();
  drum->add_option("--threads", o->p.threads, "OpenMP threads")->capture_default_str();
  drum->add_option("--dt", o->p.timeStep, "time step in s")->capture_default_str();
  drum->add_flag("--force-dt", o->p.forceTimeStep, "accept a time step above 20 % of the Rayleigh time");
  drum->add_option("--rolling-friction", o->p.rollingFriction, "rolling friction coefficient (0 = off)");
  drum->add_option("--cohesion", o->p.cohesionEnergyDensity, "SJKR cohesion energy density in J/m^3");
  drum->add_option("--drag-alpha", o->p.drag.alphaCG, "air drag coarse-graining factor alpha_CG (0 = off)");
  drum->add_option("--frame-interval", o->frameInterval, "seconds between trajectory frames")->capture_default_str();
  drum->add_option("--settle-seconds", o->p.settleTime, "longest settling time in s")->capture_default_str();
  drum->add_option("--checkpoint", o->checkpoint, "write a checkpoint here at the end of the run");
  drum->add_option("--resume", o->resume, "continue from a checkpoint (its parameters are used)");
  drum->add_flag("--json", o->json, "print a JSON summary");
  drum->add_flag("--quiet", o->quiet, "no progress bar");
  drum->callback([o, drum] {
    SimDrumOptions run = *o;
    if (!run.paramsFile.empty()) {
      SimDrumOptions fromFile;
      readParamsFile(fromFile, run.paramsFile);
      // Flags given explicitly win over the file.
      SimDrumOptions merged = fromFile;
      merged.out = run.out;
      merged.paramsFile = run.paramsFile;
      merged.checkpoint = run.checkpoint;
      merged.resume = run.resume;
      merged.json = run.json;
      merged.quiet = run.quiet;
      merged.p.threads = run.p.threads;
      merged.p.forceTimeStep = run.p.forceTimeStep;
      const auto given = [&](const char* flag) { return drum->count(flag) > 0; };
      if (given("--rpm")) merged.rpm = run.rpm;
      if (given("--seconds")) merged.seconds = run.seconds;
      if (given("--length")) merged.p.length = run.p.length;
      if (given("--radius")) merged.p.radius = run.p.radius;
      if (given("--diameter")) merged.p.particleDiameter = run.p.particleDiameter;
      if (given("--fill")) merged.p.fill = run.p.fill;
      if (given("--seed")) merged.p.seed = run.p.seed;
      if (given("--dt")) merged.p.timeStep = run.p.timeStep;
      if (given("--rolling-friction")) merged.p.rollingFriction = run.p.rollingFriction;
      if (given("--cohesion")) merged.p.cohesionEnergyDensity = run.p.cohesionEnergyDensity;
      if (given("--drag-alpha")) merged.p.drag.alphaCG = run.p.drag.alphaCG;
      if (given("--frame-interval")) merged.frameInterval = run.frameInterval;
      if (given("--settle-seconds")) merged.p.settleTime = run.p.settleTime;
      run = merged;
    }
    try {
      runSimDrum(run, *drum);
    } catch (const dem::DivergenceError& e) {
      // A blow-up comes from the parameters (time step, stiffness): report it as bad input.
      throw InputError("parameters", e.what());
    }
  });
}

}  // namespace powdertwin::cli
