// powdertwin calibrate CONFIG.json: measurements in, a calibrated parameter set with intervals
// out; the trials are written as they finish (DIR/history.jsonl), so a killed calibration
// resumes where it stopped when run again with the same --out.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include <QChart>
#include <QString>

#include "gui/charts/CalibrationCharts.h"
#include "gui/charts/ChartExport.h"
#include "gui/charts/OffscreenApplication.h"
#include "libanalysis/calibration/Calibration.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libdem/io/AtomicFile.h"
#include "powdertwin/Version.h"
#include "tools/powdertwin/BackendFlags.h"
#include "tools/powdertwin/Commands.h"

namespace powdertwin::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::atomic<bool> gStop{false};
extern "C" void onStop(int) { gStop.store(true); }

struct CalibrateFlags {
  std::string config, out;
  bool json = false, quiet = false;
  int parallel = 0;
};

std::string isoNow() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string trialsCsv(const calibration::CalibrationResult& r, const calibration::CalibrationProblem& p) {
  std::ostringstream o;
  o.precision(10);
  o << "trial";
  for (const auto& f : p.free) o << "," << f.name;
  o << ",objective";
  for (const auto& [group, w] : p.weights) o << "," << group;
  o << ",wall_seconds,failed,error\n";
  for (const auto& t : r.trials) {
    o << t.index + 1;
    for (double x : t.x) o << "," << x;
    o << "," << (t.failed ? std::string() : std::to_string(t.objective));
    for (const auto& [group, w] : p.weights) {
      const auto it = t.parts.find(group);
      o << "," << (it == t.parts.end() ? std::string() : std::to_string(it->second));
    }
    o << "," << t.wallSeconds << "," << (t.failed ? "true" : "false") << ",\"" << t.error << "\"\n";
  }
  return o.str();
}

void runCalibrate(const CalibrateFlags& f, const BackendFlags& backend) {
  calibration::CalibrationConfig config = calibration::readCalibrationConfig(f.config, true);
  if (f.parallel > 0) config.parallel = f.parallel;
  config.backend = resolveBackend(backend);
  const fs::path out = f.out.empty() ? fs::path(f.config).parent_path() / "calibration" : fs::path(f.out);
  fs::create_directories(out);
  if (!f.quiet && !f.json) std::fprintf(stderr, "analysing %zu measurement(s)...\n", config.videos.size() + config.exports.size());
  calibration::CalibrationProblem problem;
  try {
    problem = calibration::problemOf(config);
  } catch (const std::invalid_argument& e) {
    throw InputError(f.config, e.what());
  }
  std::signal(SIGINT, onStop);
  std::signal(SIGTERM, onStop);
  calibration::CalibrationOptions options;
  options.parallel = config.parallel;
  options.cancel = &gStop;
  options.history = out / "history.jsonl";
  if (!f.quiet) {
    options.onTrial = [&](const calibration::Trial& t) {
      std::fprintf(stderr, "trial %3d", t.index + 1);
      for (std::size_t k = 0; k < t.x.size(); ++k) std::fprintf(stderr, "  %s %.5g", problem.free[k].name.c_str(), t.x[k]);
      if (t.failed) std::fprintf(stderr, "  failed: %s\n", t.error.c_str());
      else std::fprintf(stderr, "  objective %.4g  (%.1f s%s)\n", t.objective, t.wallSeconds, t.source == "history" ? ", from the history" : "");
    };
    options.log = [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); };
  }
  calibration::CalibrationResult r = calibration::calibrate(problem, options);
  r.parameters.name = (config.start.name.empty() ? std::string("calibrated") : config.start.name + ", calibrated");
  auto& prov = r.parameters.provenance;
  prov.measurements.clear();
  for (const auto& v : config.videos) prov.measurements.push_back(v.file.string());
  for (const auto& e : config.exports) prov.measurements.push_back(e.string());
  prov.objective = "calibrate " + fs::path(f.config).filename().string() + ": noise-normalised drum centroid, angle and bed mismatch";
  prov.program = std::string(kProgramName) + " " + kVersion;
  prov.seed = config.drum.seed;
  prov.date = isoNow();
  json result = calibration::toJson(r, problem);
  result["parameters"] = params::toJson(r.parameters);
  result["config"] = f.config;
  result["out"] = out.string();
  params::writeParameterSet(out / "calibrated.json", r.parameters);
  writeTextAtomically(out / "calibration.json", result.dump(2) + "\n");
  writeTextAtomically(out / "trials.csv", trialsCsv(r, problem));
  {
    const auto app = charts::ensureChartApplication();
    std::vector<double> objectives;
    for (const auto& t : r.trials) objectives.push_back(t.failed ? NAN : t.objective);
    std::unique_ptr<QChart> chart(charts::convergenceChart(objectives));
    charts::exportChart(*chart, QString::fromStdString((out / "convergence.png").string()), QSize(900, 560));
  }
  if (r.cancelled) {
    std::fprintf(stderr, "interrupted: %zu trials kept in %s; run the same command again to resume\n", r.trials.size(),
                 (out / "history.jsonl").c_str());
  }
  if (f.json) {
    std::cout << result.dump(2) << "\n";
  } else {
    std::printf("calibration of %s: %d simulations (%d candidates, %d from the history, and %d single simulations) in %.1f s\n",
                f.config.c_str(), r.simulations, static_cast<int>(r.trials.size()), r.resumed, r.resumedSimulations,
                r.wallSeconds);
    std::printf("  objective %.3g at the start, %.3g calibrated (%d observations; ~1 per observation is within the noise)\n",
                r.startObjective, r.objective, r.observations);
    std::printf("  %-28s %12s %12s %12s %12s\n", "parameter", "start", "calibrated", "95% low", "95% high");
    for (const auto& e : r.estimates)
      std::printf("  %-28s %12.5g %12.5g %12.5g %12.5g%s\n", e.name.c_str(), e.start, e.value, e.low, e.high,
                  e.atBound ? "  (at a bound)" : "");
    for (const auto& w : r.warnings) std::printf("  warning: %s\n", w.c_str());
    std::printf("wrote %s, %s, %s, %s\n", (out / "calibrated.json").c_str(), (out / "calibration.json").c_str(),
                (out / "trials.csv").c_str(), (out / "convergence.png").c_str());
  }
  if (r.cancelled) throw Interrupted("interrupted: the trials so far are kept in the history");
}

}  // namespace

void addCalibrateCommands(CLI::App& app) {
  auto f = std::make_shared<CalibrateFlags>();
  auto* cmd = app.add_subcommand("calibrate", "Calibrate free parameters against drum videos (and shear tests)");
  cmd->add_option("config", f->config, "calibration config CONFIG.json (docs/calibration.md)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", f->out, "folder for the results and the resumable history (default: calibration/ beside the config)");
  cmd->add_option("--parallel", f->parallel, "simulations at once (default: the config's, else one per core)");
  cmd->add_flag("--json", f->json, "print the result as JSON");
  cmd->add_flag("--quiet", f->quiet, "no progress lines");
  auto backend = addBackendFlags(*cmd);
  cmd->callback([f, backend] { runCalibrate(*f, *backend); });
}

}  // namespace powdertwin::cli
