// SPDX-License-Identifier: Apache-2.0
// powdertwin sim drum: runs the embedded DEM twin of the rotating drum from a parameter set and
// renders the recorded part through the virtual camera into a video that `drum analyze` reads;
// optionally an HDF5 trajectory (with an XDMF file beside it for ParaView) and a checkpoint
// from which a later run continues bit-identically. While it runs it keeps a checkpoint of its
// progress (every --checkpoint-every s, and on Ctrl-C or SIGTERM): the same command run again
// after a stop or a kill continues from it.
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
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <string>

#include "libanalysis/common/InputError.h"
#include "libanalysis/common/JsonFields.h"
#include "libanalysis/drum/DrumAnalysis.h"
#include "libanalysis/drum/VideoFileWriter.h"
#include "libanalysis/export/DrumDeck.h"
#include "libanalysis/export/EngineDump.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libanalysis/twin/DrumTwin.h"
#include "libdem/core/Errors.h"
#include "libdem/io/AtomicFile.h"
#include "libdem/io/Trajectory.h"
#include "powdertwin/Version.h"
#include "tools/powdertwin/BackendFlags.h"
#include "tools/powdertwin/Commands.h"
#include "tools/powdertwin/OpenMpWaitPolicy.h"
#include "tools/powdertwin/ParameterFlags.h"
#include "tools/powdertwin/ProgressBar.h"
#include "tools/powdertwin/SceneFlags.h"
#include "tools/powdertwin/TrajectoryOutput.h"

namespace powdertwin::cli {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

struct SimDrumOptions {
  int threads = 1;
  double frameInterval = 0.01;  // s between trajectory frames
  double checkpointEvery = 60.0;  // wall s between progress checkpoints
  std::string out, video, match, checkpoint, resume, dump, residence;
  bool json = false, quiet = false;
};

std::atomic<bool> gInterrupted{false};

void writeImageFile(const std::string& file, const cv::Mat& img) {
  std::vector<uchar> buf;
  if (img.empty() || !cv::imencode(fs::path(file).extension().string(), img, buf))
    throw InputError(file, "cannot write the picture (give a .png, .bmp or .tiff name)");
  writeTextAtomically(file, std::string_view(reinterpret_cast<const char*>(buf.data()), buf.size()));
}
extern "C" void onInterrupt(int) { gInterrupted.store(true); }

// Where the run keeps its progress: --checkpoint, else beside its first output (removed when
// the run ends well). Empty when the run writes no file (nothing a stop could lose).
fs::path progressCheckpoint(const SimDrumOptions& o) {
  if (!o.checkpoint.empty()) return o.checkpoint;
  for (const std::string& f : {o.out, o.video, o.dump})
    if (!f.empty()) return fs::path(f + ".checkpoint");
  return {};
}

// The point a progress checkpoint of this same run stands at; nothing when the file is missing,
// finished or of another run (which starts afresh and replaces it).
std::optional<twin::DrumRunPoint> unfinishedRun(const fs::path& file, const json& record) {
  std::error_code ec;
  if (file.empty() || !fs::exists(file, ec)) return std::nullopt;
  json meta;
  try {
    meta = json::parse(dem::Simulation::readCheckpointMetadata(file));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "note: %s is not a readable checkpoint (%s); starting afresh\n", file.c_str(), e.what());
    return std::nullopt;
  }
  if (!meta.is_object() || !meta.contains("progress")) return std::nullopt;
  json run = meta;
  run.erase("progress");
  if (run != record) {
    std::fprintf(stderr, "note: %s holds another run; starting afresh\n", file.c_str());
    return std::nullopt;
  }
  const json& p = meta["progress"];
  const std::string phase = p.value("phase", "");
  if (phase != "settling" && phase != "spin-up" && phase != "recording") return std::nullopt;
  return twin::DrumRunPoint{phase, p.value("steps", std::int64_t{0})};
}

// What a run records about itself (JSON summary, trajectory header, checkpoint metadata).
json runRecord(const params::ParameterSet& set, const twin::DrumConditions& c) {
  return {{"parameter_set", params::toJson(set)},
          {"conditions", twin::toJson(c)},
          {"rpm", c.rpm},
          {"seed", c.seed},
          {"threads", c.threads},
          {"program", kProgramName},
          {"powdertwin_version", kVersion}};
}

void runSimDrum(const SimDrumOptions& o, const ParameterFlags& flags, const SceneFlags& sceneFlags,
                const BackendFlags& backendFlags, const CLI::App& cmd) {
  if (o.threads > 1) preferPassiveOpenMpWait();
  if (o.out.empty() && o.video.empty() && o.dump.empty() && !o.json)
    throw std::invalid_argument("nothing to write: give --video OUT.mp4, --out RUN.h5, --dump RUN.dump and/or --json");
  const exchange::Backend backend = resolveBackend(backendFlags);
  if (!exchange::isEmbeddedLocal(backend) && (!o.checkpoint.empty() || !o.resume.empty()))
    throw std::invalid_argument("--checkpoint and --resume are for the embedded twin on this machine");
  if (!(o.frameInterval > 0.0) || !std::isfinite(o.frameInterval))
    throw std::invalid_argument("--frame-interval must be positive");

  params::ParameterSet set;
  twin::DrumConditions c;
  if (!o.resume.empty()) {
    // A resumed run takes its parameters and conditions from the checkpoint; --seconds says how
    // much longer it runs.
    json meta;
    try {
      meta = parseJsonText(dem::Simulation::readCheckpointMetadata(o.resume), o.resume);
      set = params::parameterSetFromJson(meta.at("parameter_set"), o.resume);
      c = twin::drumConditionsFromJson(JsonFields(meta.at("conditions"), o.resume, "conditions"));
    } catch (const dem::FileFormatError& e) {
      throw InputError(o.resume, e.what());
    } catch (const json::exception&) {
      throw InputError(o.resume, "the checkpoint's parameters are not readable");
    }
    if (cmd.count("--seconds")) c.record = sceneFlags.drum.record;
    if (cmd.count("--fps")) c.fps = sceneFlags.drum.fps;
    c.threads = o.threads;
    c.forceTimeStep = sceneFlags.forceTimeStep;
  } else {
    set = resolveParameters(flags);
    c = resolveDrumConditions(set, sceneFlags, twin::DrumConditions{.spinUp = 0.0, .record = 1.0});
    c.threads = o.threads;
  }

  drum::DrumCamera camera = twin::conditionsCamera(c);
  if (!o.match.empty()) {
    drum::DrumAnalysisOptions a;
    a.maxFrames = 10;
    camera = twin::matchedCamera(drum::analyzeDrum(o.match, a), c.radius);
  }

  ProgressBar bar(!o.quiet && !o.json);
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  const json record = runRecord(set, c);
  std::optional<drum::VideoFileWriter> video;
  if (!o.video.empty()) video.emplace(o.video, c.fps, camera.image, camera.colour);

  // The trajectory is written to a temporary file and renamed at the end (recordTrajectory).
  const fs::path out(o.out);
  std::vector<double> frameTimes;
  twin::DrumTwinHooks hooks;
  hooks.cancel = &gInterrupted;
  const char* lastPhase = "";
  hooks.progress = [&](const char* phase, double f) {
    if (std::string(phase) != lastPhase) bar.done();
    lastPhase = phase;
    bar.show(phase, f);
  };
  if (video) hooks.onFrame = [&](const cv::Mat& frame, long) { video->write(frame); };
  if (!o.resume.empty()) {
    hooks.restore = [&](dem::DrumScene& scene) {
      try {
        scene.sim.loadCheckpoint(o.resume);
      } catch (const dem::FileFormatError& e) {
        throw InputError(o.resume, e.what());
      }
      if (scene.params.airTurnsWithDrum) dem::turnAirWithDrum(scene, c.rpm);
    };
  }
  const auto withProgress = [&record](const std::string& phase, std::int64_t steps) {
    json meta = record;
    meta["progress"] = {{"phase", phase}, {"steps", steps}};
    return meta.dump();
  };
  // Progress checkpoints (not for a run continued with --resume: it starts recording at once).
  const fs::path progress = o.resume.empty() && exchange::isEmbeddedLocal(backend) ? progressCheckpoint(o) : fs::path();
  std::string stopped;  // where a stopped run's progress was kept
  if (!progress.empty()) {
    if (const auto at = unfinishedRun(progress, record)) {
      std::fprintf(stderr, "continuing from %s (%s, step %lld of the phase)\n", progress.c_str(), at->phase.c_str(),
                   static_cast<long long>(at->steps));
      hooks.resume = [progress, at](dem::DrumScene& scene) {
        try {
          scene.sim.loadCheckpoint(progress);
        } catch (const dem::FileFormatError& e) {
          throw InputError(progress.string(), e.what());
        }
        return *at;
      };
    }
    auto last = std::chrono::steady_clock::now();
    hooks.checkpoint = [&, last](const dem::Simulation& sim, const twin::DrumRunPoint& at, bool mustWrite) mutable {
      const auto now = std::chrono::steady_clock::now();
      if (!mustWrite && std::chrono::duration<double>(now - last).count() < o.checkpointEvery) return;
      sim.saveCheckpoint(progress, withProgress(at.phase, at.steps));
      last = now;
      if (gInterrupted.load()) stopped = at.phase;
    };
  }
  if (!o.checkpoint.empty())
    hooks.finished = [&](const dem::DrumScene& scene) { scene.sim.saveCheckpoint(o.checkpoint, withProgress("finished", 0)); };

  // --dump: the states in the engines' dump format, written beside and renamed at the end.
  std::ofstream dumpFile;
  const fs::path dumpTemp = o.dump + ".part";
  std::function<void(const dem::Snapshot&)> dumpSink;
  if (!o.dump.empty()) {
    dumpFile.open(dumpTemp);
    if (!dumpFile) throw InputError(o.dump, "cannot write the dump");
    const exchange::DrumBox box = exchange::drumBox(c);
    dumpSink = [&dumpFile, box](const dem::Snapshot& st) { exchange::writeEngineDumpSnapshot(dumpFile, st, box.lo, box.hi); };
    hooks.onState = dumpSink;
    hooks.stateInterval = o.frameInterval;
  }

  twin::DrumTwinResult result;
  const auto simulate = [&] {
    result = exchange::runDrumOn(backend, set, c, camera, hooks);
    if (result.cancelled) {
      if (!o.dump.empty()) fs::remove(dumpTemp);
      if (progress.empty()) throw Interrupted("interrupted: nothing written");
      throw Interrupted("interrupted: the run's state " +
                        (stopped.empty() ? std::string("at the start of the recording")
                                         : "during " + stopped) +
                        " is kept in " + progress.string() + "; run the same command again to continue");
    }
  };
  if (!o.out.empty()) {
    hooks.stateInterval = o.frameInterval;
    dem::TrajectoryInfo info;
    info.parameters = record.dump();
    info.seed = c.seed;
    info.timeStep = c.timeStep;
    info.wallNames = {"cylinder", "front", "back"};
    frameTimes = recordTrajectory(
        out, info,
        [&](const std::function<void(const dem::Snapshot&)>& sink) {
          hooks.onState = dumpSink ? std::function<void(const dem::Snapshot&)>([&](const dem::Snapshot& st) {
            sink(st);
            dumpSink(st);
          })
                                   : sink;
          simulate();
        },
        [&] { return result.particles; });
  } else {
    simulate();
  }
  bar.done();
  if (video) video->finish();
  if (!o.residence.empty()) writeImageFile(o.residence, result.residence);
  // Is the recorded bed steady? A spin-up too short for the speed shows as drift.
  std::vector<std::string> warnings = result.drift.warnings;
  if (o.resume.empty())
    if (const std::string w = twin::spinUpWarning(c); !w.empty()) warnings.insert(warnings.begin(), w);
  // A progress checkpoint the user did not ask for has served once the outputs are whole.
  if (!progress.empty() && o.checkpoint.empty()) fs::remove(progress);
  if (!o.dump.empty()) {
    dumpFile.close();
    if (!dumpFile) throw InputError(o.dump, "writing the dump failed (disk full?)");
    fs::rename(dumpTemp, o.dump);
  }

  if (o.json) {
    json r;
    if (!o.out.empty()) {
      r["out"] = out.string();
      r["xdmf"] = xdmfPath(out).string();
      r["trajectory_frames"] = frameTimes.size();
    }
    r["video"] = o.video.empty() ? json(nullptr) : json(o.video);
    r["video_frames"] = video ? result.frames : 0;
    // The frames written: the video's, or the trajectory's when no video was asked for.
    r["frames"] = video || o.out.empty() ? result.frames : static_cast<long>(frameTimes.size());
    r["time"] = result.endTime;
    r["particles"] = result.particles;
    r["steps"] = result.steps;
    r["simulated_seconds"] = result.simulatedSeconds;
    r["wall_seconds"] = result.wallSeconds;
    r["camera"] = {{"width", camera.image.width},
                   {"height", camera.image.height},
                   {"cx", camera.centrePx.x},
                   {"cy", camera.centrePx.y},
                   {"r", camera.drumRadiusPx}};
    r["parameters"] = record;
    r["backend"] = {{"kind", exchange::backendName(backend.kind)},
                    {"ranks", backend.ranks},
                    {"scheduler", exchange::schedulerName(backend.scheduler)},
                    {"run_folder", exchange::isEmbeddedLocal(backend) ? json(nullptr) : json(result.runFolder)}};
    if (!o.dump.empty()) r["dump"] = o.dump;
    r["analysis"] = drum::toJson(result.analysis);
    r["instrument"] = c.instrument;
    r["drift"] = drum::toJson(result.drift);
    r["warnings"] = warnings;
    if (!o.residence.empty()) r["residence"] = o.residence;
    if (!o.checkpoint.empty()) r["checkpoint"] = o.checkpoint;
    std::cout << r.dump(2) << "\n";
  } else {
    std::printf("drum twin: %zu particles, %.4g s at %g rpm (%.4g s spin-up), %ld frames in %.1f s\n",
                result.particles, c.spinUp + c.record, c.rpm, c.spinUp, result.frames, result.wallSeconds);
    const auto& a = result.analysis;
    std::printf("  centroid %.2f, %.2f px (%.4f, %.4f R), dynamic angle %.2f deg, fill %.3f\n", a.centroidPx.x,
                a.centroidPx.y, a.centroidR.x, a.centroidR.y, a.angleDeg, a.fillFraction);
    const auto& d = result.drift;
    std::printf("  drift over the %.3g s recorded: centroid (%+.4f, %+.4f) R, angle %+.2f deg (%s)\n", d.seconds,
                d.centroidXR, d.centroidYR, d.angleDeg, d.steady ? "steady" : "not steady");
    if (!o.residence.empty()) std::printf("  residence picture %s\n", o.residence.c_str());
    for (const auto& w : warnings) std::fprintf(stderr, "powdertwin: warning: %s\n", w.c_str());
    if (!o.video.empty()) std::printf("  video %s\n", o.video.c_str());
    if (!o.out.empty()) std::printf("  trajectory %s (%zu frames)\n", o.out.c_str(), frameTimes.size());
    if (!o.checkpoint.empty()) std::printf("  checkpoint %s\n", o.checkpoint.c_str());
  }
}

}  // namespace

void addSimCommands(CLI::App& app) {
  auto* group = app.add_subcommand("sim", "Run the embedded DEM twins");
  group->require_subcommand(1);
  auto o = std::make_shared<SimDrumOptions>();
  auto* drum = group->add_subcommand(
      "drum", "Rotating drum twin: fill, settle, spin up, record through the virtual camera (video, HDF5, JSON)");
  auto flags = addParameterFlags(*drum, true);
  auto scene = addSceneFlags(*drum, SceneFlagSet::Drum);
  drum->add_option("--video", o->video, "render the recorded part through the virtual camera to OUT.mp4 (or .avi)");
  drum->add_option("--match", o->match,
                   "take image size, drum centre and radius (and bed polarity) from this analysed lab video");
  drum->add_option("--out", o->out, "trajectory RUN.h5 of the recorded part (RUN.xdmf is written beside it)");
  drum->add_option("--threads", o->threads, "OpenMP threads")->capture_default_str();
  drum->add_option("--frame-interval", o->frameInterval, "seconds between trajectory frames")->capture_default_str();
  drum->add_option("--checkpoint", o->checkpoint,
                   "write a checkpoint here at the end of the run; while running, the progress is kept in it "
                   "(default: OUTPUT.checkpoint beside the first output, removed at the end) and the same "
                   "command run again after a stop or a kill continues from it");
  drum->add_option("--checkpoint-every", o->checkpointEvery, "wall seconds between progress checkpoints")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  drum->add_option("--resume", o->resume, "continue from a checkpoint (its parameters are used)");
  drum->add_option("--residence", o->residence,
                   "write the recorded frames' residence picture (particles' discs counted per pixel, 0-255) as PNG");
  drum->add_option("--dump", o->dump, "the recorded states as a LIGGGHTS/LAMMPS text dump (every --frame-interval)");
  auto backend = addBackendFlags(*drum);
  drum->add_flag("--json", o->json, "print a JSON summary");
  drum->add_flag("--quiet", o->quiet, "no progress bar");
  drum->callback([o, flags, scene, backend, drum] {
    try {
      runSimDrum(*o, *flags, *scene, *backend, *drum);
    } catch (const dem::DivergenceError& e) {
      // A blow-up comes from the parameters (time step, stiffness): report it as bad input.
      throw InputError("parameters", e.what());
    }
  });
  addSimShearCommand(*group);
  addSimImportCommand(*group);
}

}  // namespace powdertwin::cli
