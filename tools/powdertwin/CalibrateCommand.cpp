// SPDX-License-Identifier: Apache-2.0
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
#include <vector>

#include <QChart>
#include <QString>

#include "gui/charts/CalibrationCharts.h"
#include "gui/charts/ChartExport.h"
#include "gui/charts/OffscreenApplication.h"
#include "libanalysis/calibration/Calibration.h"
#include "libanalysis/calibration/CalibrationRun.h"
#include "libanalysis/common/Figures.h"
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

void runCalibrate(const CalibrateFlags& f, const BackendFlags& backend) {
  calibration::CalibrationRunOptions o;
  o.out = f.out;
  o.parallel = f.parallel;
  o.backend = resolveBackend(backend);
  o.cancel = &gStop;
  if (!f.quiet) {
    o.log = [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); };
    // The progress lines name each free parameter, as before the run moved into the library.
    auto names = std::make_shared<std::vector<std::string>>();
    o.onProblem = [names](const calibration::CalibrationProblem& p) {
      for (const auto& f : p.free) names->push_back(f.name);
    };
    o.onTrial = [names](const calibration::Trial& t) {
      std::fprintf(stderr, "trial %3d", t.index + 1);
      for (std::size_t k = 0; k < t.x.size(); ++k)
        std::fprintf(stderr, "  %s %.5g", k < names->size() ? (*names)[k].c_str() : "?", t.x[k]);
      if (t.failed) std::fprintf(stderr, "  failed: %s\n", t.error.c_str());
      else std::fprintf(stderr, "  objective %.4g  (%.1f s%s)\n", t.objective, t.wallSeconds, t.source == "history" ? ", from the history" : "");
    };
  }
  std::signal(SIGINT, onStop);
  std::signal(SIGTERM, onStop);
  const calibration::CalibrationRun run = calibration::runCalibrationConfig(f.config, o);
  const calibration::CalibrationResult& r = run.result;
  const fs::path& out = run.out;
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
    std::cout << run.json.dump(2) << "\n";
  } else {
    std::printf("calibration of %s: %d simulations (%d candidates, %d from the history, and %d single simulations) in %.1f s\n",
                f.config.c_str(), r.simulations, static_cast<int>(r.trials.size()), r.resumed, r.resumedSimulations,
                r.wallSeconds);
    std::printf("  objective %.3g at the start, %.3g calibrated (%d observations; ~1 per observation is within the noise)\n",
                r.startObjective, r.objective, r.observations);
    std::printf("  %-28s %12s %12s %12s %12s\n", "parameter", "start", "calibrated", "95% low", "95% high");
    for (const auto& e : r.estimates) {
      // All four to the digits of the interval's half-width.
      const Precision p = Precision::uncertainty(0.5 * (e.high - e.low));
      std::printf("  %-28s %12s %12s %12s %12s%s\n", e.name.c_str(), formatFigure(e.start, p).c_str(),
                  formatFigure(e.value, p).c_str(), formatFigure(e.low, p).c_str(), formatFigure(e.high, p).c_str(),
                  e.atBound ? "  (at a bound)" : "");
    }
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
