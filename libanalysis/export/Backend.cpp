// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/export/Backend.h"

#include "libanalysis/drum/ResidencePicture.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <ctime>
#include <fstream>
#include <stdexcept>

#include "libanalysis/export/DrumDeck.h"
#include "libanalysis/export/DrumDumpAnalysis.h"
#include "libanalysis/export/EngineRun.h"
#include "libanalysis/export/EngineShearRecord.h"
#include "libanalysis/export/ExportRecord.h"
#include "libanalysis/export/ShearCellDeck.h"
#include "libanalysis/export/SlurmJob.h"
#include "libanalysis/params/ParameterSetJson.h"

namespace powdertwin::exchange {
namespace fs = std::filesystem;

const char* backendName(BackendKind k) {
  return k == BackendKind::Embedded ? "embedded" : k == BackendKind::Liggghts ? "liggghts" : "lammps";
}

BackendKind parseBackendKind(const std::string& name) {
  if (name == "embedded") return BackendKind::Embedded;
  if (name == "liggghts") return BackendKind::Liggghts;
  if (name == "lammps") return BackendKind::Lammps;
  throw std::invalid_argument("unknown backend \"" + name + "\" (embedded, liggghts or lammps)");
}

const char* schedulerName(Scheduler s) { return s == Scheduler::Local ? "local" : "slurm"; }

Scheduler parseScheduler(const std::string& name) {
  if (name == "local") return Scheduler::Local;
  if (name == "slurm") return Scheduler::Slurm;
  throw std::invalid_argument("unknown scheduler \"" + name + "\" (local or slurm)");
}

void validate(const Backend& b) {
  if (b.ranks < 1) throw std::invalid_argument("--ranks must be at least 1");
  if (b.scheduler == Scheduler::Slurm && !slurmAvailable())
    throw std::invalid_argument("--scheduler slurm: sbatch is not installed (Debian package slurm-client)");
  if (b.kind != BackendKind::Embedded && b.scheduler == Scheduler::Local &&
      engineExecutable(b.kind == BackendKind::Liggghts ? Engine::Liggghts : Engine::Lammps).empty())
    throw std::invalid_argument(std::string("--backend ") + backendName(b.kind) + ": the engine is not installed (Debian package " +
                                backendName(b.kind) + ")");
}

bool isEmbeddedLocal(const Backend& b) { return b.kind == BackendKind::Embedded && b.scheduler == Scheduler::Local; }

namespace {

Engine engineOf(BackendKind k) { return k == BackendKind::Liggghts ? Engine::Liggghts : Engine::Lammps; }

// A fresh run folder: SCENE-BACKEND-YYYYmmdd-HHMMSS-PID-N under the root.
fs::path runFolder(const Backend& b, const char* scene) {
  static std::atomic<int> counter{0};
  const std::time_t t = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&t));
  const fs::path folder = b.runRoot / (std::string(scene) + "-" + backendName(b.kind) + "-" + stamp + "-" +
                                       std::to_string(getpid()) + "-" + std::to_string(++counter));
  fs::create_directories(folder);
  return folder;
}

fs::path thisProgram(const Backend& b) {
  if (!b.program.empty()) return fs::absolute(b.program);
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::invalid_argument("cannot find this program's path for the SLURM job; give it (Backend::program)");
  return self;
}

// Runs the command of a prepared run folder where the backend says; false when cancelled.
bool runCommand(const Backend& b, const fs::path& folder, const EngineLaunch* engine, const std::vector<std::string>& argv,
                const std::atomic<bool>* cancel, const char* name) {
  if (b.scheduler == Scheduler::Local) {
    if (engine) return !runEngine(*engine).cancelled;
    const ProcessResult p = runProcess(argv, folder, folder / "screen.txt", cancel);
    if (p.cancelled) return false;
    if (const std::string how = processFailure(p.status); !how.empty())
      throw EngineError(std::string(name) + " " + how + " in " + folder.string() + ":\n" + fileTail(folder / "screen.txt", 12));
    return true;
  }
  SlurmJob job;
  job.folder = folder;
  job.name = std::string("powdertwin-") + name;
  job.command = engine ? engineCommand(*engine) : argv;
  job.tasks = engine ? b.ranks : 1;
  job.cpusPerTask = engine ? 1 : b.ranks;
  job.partition = b.partition;
  job.cancel = cancel;
  const SlurmJobResult r = runSlurmJob(job);
  if (r.cancelled) return false;
  if (engine) {
    checkEngineRun(*engine, r.status);
  } else if (const std::string how = processFailure(r.status); !how.empty()) {
    throw EngineError(std::string("SLURM job ") + r.id + " " + how + " in " + folder.string() + ":\n" +
                      fileTail(folder / "screen.txt", 12));
  }
  return true;
}

}  // namespace

twin::DrumTwinResult runDrumOn(const Backend& b, const params::ParameterSet& set, const twin::DrumConditions& c,
                               const drum::DrumCamera& camera, const twin::DrumTwinHooks& hooks) {
  if (isEmbeddedLocal(b)) return twin::runDrumTwin(set, c, camera, hooks);
  validate(b);
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path folder = runFolder(b, "drum");
  twin::DrumTwinResult result;
  std::string dump;
  double dt = c.timeStep;
  bool finished;
  if (hooks.progress) hooks.progress(b.kind == BackendKind::Embedded ? "SLURM job" : backendName(b.kind), 0.0);
  if (b.kind == BackendKind::Embedded) {
    // The embedded twin as a job: the program's own `sim drum`, writing its frames as a dump.
    const params::ParameterSet withScene = twin::withDrumConditions(set, c);
    params::writeParameterSet(folder / "params.json", withScene);
    dump = "drum.dump";
    const std::vector<std::string> argv{thisProgram(b).string(), "sim", "drum", "--params", "params.json",
                                        "--dump", dump, "--frame-interval", num(1.0 / c.fps), "--threads",
                                        std::to_string(b.ranks), "--quiet"};
    finished = runCommand(b, folder, nullptr, argv, hooks.cancel, "sim-drum");
  } else {
    const ExportedDeck d = exportDrumDeck(engineOf(b.kind), set, c, folder);
    dump = d.dump;
    dt = d.timeStep;
    result.steps = d.steps;
    const EngineLaunch launch{engineOf(b.kind), fs::absolute(folder), d.deck, b.ranks, {}, hooks.cancel};
    finished = runCommand(b, folder, &launch, {}, hooks.cancel, backendName(b.kind));
  }
  if (!finished) return result.cancelled = true, result;
  DumpRunHooks dh;
  dh.onFrame = hooks.onFrame;
  drum::ResidencePicture residence(camera);
  dh.onState = [&](const dem::Snapshot& s) {
    residence.add(twin::cameraParticles(s));
    if (hooks.onState) hooks.onState(s);
  };
  const ImportedDrumRun run = analyzeDrumDumps({folder / dump}, c, camera, dt, dh);
  result.analysis = run.analysis;
  result.residence = residence.picture();
  result.drift = drum::bedDrift(result.analysis);
  result.runFolder = folder.string();
  result.particles = run.particles;
  result.frames = run.frames;
  result.simulatedSeconds = c.spinUp + c.record;
  result.endTime = run.lastTime;
  result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (hooks.progress) hooks.progress(b.kind == BackendKind::Embedded ? "SLURM job" : backendName(b.kind), 1.0);
  return result;
}

twin::ShearTwinResult runShearOn(const Backend& b, const params::ParameterSet& set, const twin::ShearCellSetup& s,
                                 const twin::ShearTwinHooks& hooks) {
  if (isEmbeddedLocal(b)) return twin::runShearTwin(set, s, hooks);
  validate(b);
  if (b.kind == BackendKind::Embedded)
    throw std::invalid_argument("the shear cell twin as a SLURM job needs --backend liggghts or lammps (the embedded "
                                "shear twin runs on this machine)");
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path folder = runFolder(b, "shear");
  const Engine engine = engineOf(b.kind);
  const ExportedDeck d = exportShearCellDeck(engine, set, s, folder);
  if (hooks.progress) hooks.progress(engineName(engine), 0.0);
  const EngineLaunch launch{engine, fs::absolute(folder), d.deck, b.ranks, {}, hooks.cancel};
  twin::ShearTwinResult result;
  if (!runCommand(b, folder, &launch, {}, hooks.cancel, engineName(engine))) return result.cancelled = true, result;
  const dem::ShearCellParameters p = twin::shearCellParameters(set, s);
  result.series = readEngineShearRecord(folder / d.dump, dem::shearCellArea(p), dem::shearCellTorqueArm(p));
  result.series.metadata.sample = set.name.empty() ? std::string("shear cell (") + engineName(engine) + ")" : set.name;
  result.series.metadata.cell = std::string("RST-XS annular cell, ") + engineName(engine) + " run " + folder.string();
  result.series.metadata.preshearNormalStress = s.sigmaPre;
  if (hooks.onSample)
    for (std::size_t i = 0; i < result.series.size(); ++i)
      hooks.onSample({result.series.time[i], result.series.normalStress[i], result.series.shearStress[i],
                      result.series.lidHeight[i], result.series.phase[i]});
  result.particles = static_cast<std::size_t>(d.particles);
  result.simulatedSeconds = result.series.time.back();
  result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace powdertwin::exchange
