// SPDX-License-Identifier: Apache-2.0
// powdertwin sim shear: runs the embedded DEM twin of the ring shear cell through the tester's
// protocol and writes the series as an RST-01 export (which `shear analyze` reads), optionally
// an HDF5 trajectory, and the evaluated points and locus (the same evaluation as a measurement).
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "libanalysis/common/InputError.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libanalysis/shear/ShearCurveComparison.h"
#include "libanalysis/shear/ShearEvaluation.h"
#include "libanalysis/twin/ShearTwin.h"
#include "libanalysis/twin/ShearTwinExport.h"
#include "libanalysis/twin/ShearTwinMatch.h"
#include "libdem/core/Errors.h"
#include "libdem/io/AtomicFile.h"
#include "libdem/io/Trajectory.h"
#include "powdertwin/Version.h"
#include "tools/powdertwin/BackendFlags.h"
#include "tools/powdertwin/Commands.h"
#include "tools/powdertwin/ParameterFlags.h"
#include "tools/powdertwin/ProgressBar.h"
#include "tools/powdertwin/SceneFlags.h"
#include "tools/powdertwin/TrajectoryOutput.h"

namespace powdertwin::cli {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

struct SimShearOptions {
  int threads = 1;
  std::string exportFile, out, match;
  double frameInterval = 0.05;
  bool json = false, quiet = false;
};

// A fraction as per cent with the digits that mean something ("1.7 %", "12 %").
std::string percent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, 100.0 * fraction < 10.0 ? "%.1f %%" : "%.0f %%", 100.0 * fraction);
  return buf;
}

std::atomic<bool> gShearInterrupted{false};
extern "C" void onShearInterrupt(int) { gShearInterrupted.store(true); }

}  // namespace

std::vector<shear::EvaluatedLocus> evaluateSimulatedSeries(const shear::ShearSeries& series, const std::string& name,
                                                           std::string& problem) {
  try {
    return shear::evaluateShearSeries(series, name);
  } catch (const std::exception& e) {
    problem = e.what();
    return {};
  }
}

void printLoci(const std::vector<shear::EvaluatedLocus>& loci, const std::string& problem) {
  for (const auto& l : loci) {
    const auto& r = l.result;
    for (const auto& p : r.points.points) std::printf("  shear point: sigma %.0f Pa, tau %.0f Pa\n", p.sigma, p.tauPeak);
    std::printf("  yield locus: slope %.3f (phi_lin %.1f deg), tau_c %.0f Pa, R^2 %.3f%s\n", r.locus.slope,
                r.phiLin * 180.0 / 3.14159265358979323846, r.tauC, r.locus.rSquared,
                r.valid() ? "" : ("  (" + r.problem + ")").c_str());
  }
  if (!problem.empty()) std::printf("  evaluation: %s\n", problem.c_str());
}

namespace {

void runSimShear(const SimShearOptions& o, const ParameterFlags& flags, const SceneFlags& scene,
                 const BackendFlags& backendFlags) {
  if (o.exportFile.empty() && o.out.empty() && !o.json && o.match.empty())
    throw std::invalid_argument("nothing to write: give --export OUT.txt, --out RUN.h5, --match EXP.txt and/or --json");
  const params::ParameterSet set = resolveParameters(flags);
  twin::ShearCellSetup s = resolveShearSetup(set, scene);
  // --match: the measured test's loads, and afterwards its whole curve against the twin's.
  shear::ShearSeries measured;
  if (!o.match.empty()) measured = twin::matchMeasuredExport(o.match, s);
  const exchange::Backend backend = resolveBackend(backendFlags);
  if (!exchange::isEmbeddedLocal(backend) && !o.out.empty())
    throw std::invalid_argument("--out (a trajectory) is for the embedded twin; the engine's run folder keeps its output");
  s.threads = o.threads;
  const json record = {{"parameter_set", params::toJson(twin::withShearCellSetup(set, s))},
                       {"setup", twin::toJson(s)},
                       {"seed", s.seed},
                       {"threads", s.threads},
                       {"program", kProgramName},
                       {"powdertwin_version", kVersion}};

  ProgressBar bar(!o.quiet && !o.json);
  std::signal(SIGINT, onShearInterrupt);
  twin::ShearTwinHooks hooks;
  hooks.cancel = &gShearInterrupted;
  std::string lastPhase;
  hooks.progress = [&](const std::string& phase, double f) {
    if (phase != lastPhase) bar.done();
    lastPhase = phase;
    bar.show(phase.c_str(), f);
  };

  const fs::path out(o.out);
  std::vector<double> frameTimes;
  twin::ShearTwinResult result;
  const auto simulate = [&] {
    result = exchange::runShearOn(backend, set, s, hooks);
    if (result.cancelled) throw Interrupted("interrupted: nothing written");
  };
  if (!o.out.empty()) {
    hooks.stateInterval = o.frameInterval;
    dem::TrajectoryInfo info;
    info.parameters = record.dump();
    info.seed = s.seed;
    info.timeStep = s.timeStep;
    info.wallNames = {"trough floor", "trough inner wall", "trough outer wall", "trough bars", "lid"};
    frameTimes = recordTrajectory(
        out, info,
        [&](const std::function<void(const dem::Snapshot&)>& sink) {
          hooks.onState = sink;
          simulate();
        },
        [&] { return result.particles; });
  } else {
    simulate();
  }
  bar.done();
  if (!o.exportFile.empty()) twin::writeShearTwinExport(o.exportFile, result.series);

  // The same evaluation as a measured export.
  std::string problem;
  const std::vector<shear::EvaluatedLocus> loci =
      evaluateSimulatedSeries(result.series, o.exportFile.empty() ? "shear cell twin" : o.exportFile, problem);

  json comparison = nullptr;
  shear::ShearCurveComparison curve;
  if (!o.match.empty()) {
    try {
      curve = shear::compareShearCurves(measured, result.series);
      comparison = shear::toJson(curve);
      for (const auto& w : curve.warnings) std::cerr << "powdertwin: warning: " << o.match << ": " << w << "\n";
    } catch (const std::invalid_argument& e) {
      comparison = {{"problem", e.what()}};
    }
    comparison["measured"] = o.match;
  }

  // Hertz contacts hold for small overlaps: a soft set at a high stress is pressed past them.
  const twin::OverlapStatistics& ov = result.overlaps;
  const bool tooDeep = ov.contacts > 0 && ov.largest > twin::kHertzOverlapLimit;
  if (tooDeep)
    std::cerr << "powdertwin: warning: the spheres overlap by up to " << percent(ov.largest) << " of their diameter (mean "
              << percent(ov.mean) << ") at the pre-shears' ends: past " << percent(twin::kHertzOverlapLimit)
              << " Hertz contacts no longer describe them; a stiffer set (Young's modulus) keeps them valid\n";

  if (o.json) {
    json pre = json::array();
    for (const auto& p : result.preshears)
      pre.push_back({{"start", p.start}, {"end", p.end}, {"tau", p.tau}, {"drift", p.drift}, {"steady", p.steady}});
    json lj = json::array();
    for (const auto& l : loci) lj.push_back(locusJson(l));
    json r{{"export", o.exportFile.empty() ? json(nullptr) : json(o.exportFile)},
           {"out", o.out.empty() ? json(nullptr) : json(o.out)},
           {"trajectory_frames", frameTimes.size()},
           {"samples", result.series.size()},
           {"particles", result.particles},
           {"steps", result.steps},
           {"simulated_seconds", result.simulatedSeconds},
           {"wall_seconds", result.wallSeconds},
           {"shear_area", result.series.metadata.shearArea.value_or(0.0)},
           {"preshears", pre},
           {"overlaps", ov.contacts == 0 ? json(nullptr)
                                         : json{{"contacts", ov.contacts},
                                                {"mean_fraction_of_d", ov.mean},
                                                {"largest_fraction_of_d", ov.largest},
                                                {"hertz_limit_fraction_of_d", twin::kHertzOverlapLimit},
                                                {"beyond_hertz", tooDeep}}},
           {"loci", lj},
           {"evaluation_problem", problem.empty() ? json(nullptr) : json(problem)},
           {"comparison", comparison},
           {"parameters", record},
           {"backend", exchange::backendName(backend.kind)}};
    std::cout << r.dump(2) << "\n";
  } else {
    std::printf("shear cell twin: %zu particles, %.3g s simulated in %.1f s (%lld steps)\n", result.particles,
                result.simulatedSeconds, result.wallSeconds, static_cast<long long>(result.steps));
    for (std::size_t k = 0; k < result.preshears.size(); ++k) {
      const auto& p = result.preshears[k];
      std::printf("  pre-shear %zu: tau %.0f Pa after %.2f s, %s (drift %.1f %%)\n", k + 1, p.tau, p.end - p.start,
                  p.steady ? "steady" : "NOT steady", 100.0 * p.drift);
    }
    if (ov.contacts > 0)
      std::printf("  overlaps at the pre-shears' ends: mean %s of d, largest %s (%zu contacts)%s\n", percent(ov.mean).c_str(),
                  percent(ov.largest).c_str(), ov.contacts, tooDeep ? ", past the validity of Hertz contacts" : "");
    printLoci(loci, problem);
    if (!o.match.empty()) {
      if (comparison.contains("problem"))
        std::printf("  against %s: %s\n", o.match.c_str(), comparison["problem"].get<std::string>().c_str());
      else
        std::printf("  against %s: R^2 %.3f over %zu samples of %zu paired phases, rms %.0f Pa\n", o.match.c_str(),
                    curve.r2, curve.samples, curve.phases.size(), curve.rmsDifference);
    }
    if (!o.exportFile.empty()) std::printf("  export %s\n", o.exportFile.c_str());
    if (!o.out.empty()) std::printf("  trajectory %s (%zu frames)\n", o.out.c_str(), frameTimes.size());
  }
}

}  // namespace

void addSimShearCommand(CLI::App& group) {
  auto o = std::make_shared<SimShearOptions>();
  auto* cmd = group.add_subcommand(
      "shear", "Ring shear cell twin: fill, consolidate, run the tester's protocol (RST-01 export, HDF5, JSON)");
  auto flags = addParameterFlags(*cmd, false);
  auto scene = addSceneFlags(*cmd, SceneFlagSet::Shear);
  cmd->add_option("--threads", o->threads, "OpenMP threads")->capture_default_str();
  auto backend = addBackendFlags(*cmd);
  cmd->add_option("--export", o->exportFile, "write the series as an RST-01 export OUT.txt (read by shear analyze)");
  cmd->add_option("--out", o->out, "trajectory RUN.h5 (RUN.xdmf is written beside it)");
  cmd->add_option("--match", o->match,
                  "measured export EXP.txt: run at its loads (its set pre-shear stress and its shears' "
                  "fractions, replacing --sigma-pre and --fractions) and compare the whole curves (R^2)");
  cmd->add_option("--frame-interval", o->frameInterval, "seconds between trajectory frames")->capture_default_str();
  cmd->add_flag("--json", o->json, "print the run, the evaluated points and the locus as JSON");
  cmd->add_flag("--quiet", o->quiet, "no progress bar");
  cmd->callback([o, flags, scene, backend] {
    try {
      runSimShear(*o, *flags, *scene, *backend);
    } catch (const dem::DivergenceError& e) {
      throw InputError("parameters", e.what());
    } catch (const dem::ParameterError& e) {
      throw InputError("parameters", e.what());
    }
  });
}

}  // namespace powdertwin::cli
