// SPDX-License-Identifier: Apache-2.0
// powdertwin diagnose CONFIG.json: the closed loop. The measured conditions are simulated with
// the starting model, the residual is traced to the effect the model lacks (or to none), that
// effect is calibrated in, and the error before and after is reported per condition.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "libanalysis/common/Figures.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/diagnosis/Diagnosis.h"
#include "libanalysis/diagnosis/DiagnosisRun.h"
#include "tools/powdertwin/BackendFlags.h"
#include "tools/powdertwin/Commands.h"

namespace powdertwin::cli {
namespace {

using nlohmann::json;

std::atomic<bool> gDiagnoseStop{false};
extern "C" void onDiagnoseStop(int) { gDiagnoseStop.store(true); }

struct DiagnoseFlags {
  std::string config, out;
  std::vector<std::string> effects;
  bool json = false, quiet = false;
  int parallel = 0;
};

void printReport(const diagnosis::DiagnosisResult& r) {
  std::printf("residual of the starting model (simulated - measured, in units of the noise model's sd):\n");
  for (const auto& f : r.residual) {
    // To the digits of the noise.
    const Precision p = Precision::uncertainty(f.noise);
    std::printf("  %-18s %-18s measured %9s  simulated %9s  noise %7s  z %+6.1f\n", f.condition.c_str(), f.name.c_str(),
                formatFigure(f.measured, p).c_str(), formatFigure(f.simulated, p).c_str(), formatFigure(f.noise, p).c_str(),
                f.z());
  }
  std::printf("noise model: %d pouring seed(s) of the starting model (replicates against the start: J/N %.2f over %d "
              "observations); discrepancy: %s\n",
              r.noise.replicates, r.noise.replicateRatio, r.noise.replicateObservations, r.noise.discrepancySource.c_str());
  std::printf("objective: %.3g at the start, %d observations; within the noise below %.3g (the final model's band)\n",
              r.startObjective, r.observations, r.noiseBand);
  std::printf("models (objective after fitting each; share of the starting objective removed):\n");
  const auto row = [](const diagnosis::CandidateScore& c) {
    std::printf("  %-34s objective %9.3g  removed %5.1f %%", c.effect.c_str(), c.objective, 100.0 * c.removed);
    for (const auto& e : c.estimates)
      std::printf("  %s %s", e.name.c_str(), formatWithInterval(e.value, e.low, e.high).c_str());
    std::printf("\n");
  };
  row(r.existing);
  for (const auto& c : r.candidates) row(c);
  for (const auto& s : r.selection)
    std::printf("selection from %s (J %.1f): best %s lowers J by %.1f, needed %.1f: %s\n", s.from.c_str(), s.objective,
                s.best.c_str(), s.drop, s.threshold, s.added ? "added" : "not added");
  std::printf("effect: %s\n  %s\n", r.effect.c_str(), r.verdict.c_str());
  std::printf("centroid shift per condition (%% of the drum radius; x, y), before -> after (held out):\n");
  for (const auto& e : r.perCondition)
    std::printf("  %-18s %6.1f rpm   x %6.2f -> %6.2f (%6.2f)   y %6.2f -> %6.2f (%6.2f)   angle %+5.1f -> %+5.1f deg\n",
                e.label.c_str(), e.speed, e.dxBefore, e.dxAfter, e.dxHeldOut, e.dyBefore, e.dyAfter, e.dyHeldOut,
                e.angleBefore, e.angleAfter);
  std::printf("error (RMS centroid shift, %% of R): %.2f before, %.2f after, %.2f held out\n", r.errorBefore,
              r.errorAfter, r.errorHeldOut);
  std::printf("%d simulations in %.1f s", r.simulations, r.wallSeconds);
  if (r.resumed + r.resumedSimulations > 0)
    std::printf(" (%d trials and %d single simulations taken from the histories of an earlier run)", r.resumed,
                r.resumedSimulations);
  std::printf("\n");
}

void runDiagnose(const DiagnoseFlags& f, const BackendFlags& backend) {
  diagnosis::DiagnosisRunOptions o;
  o.out = f.out;
  o.effects = f.effects;
  o.parallel = f.parallel;
  o.backend = resolveBackend(backend);
  o.cancel = &gDiagnoseStop;
  if (!f.quiet) o.log = [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); };
  std::signal(SIGINT, onDiagnoseStop);
  std::signal(SIGTERM, onDiagnoseStop);
  const diagnosis::DiagnosisRun run = diagnosis::runDiagnosisConfig(f.config, o);
  if (run.result.cancelled)
    throw Interrupted("interrupted: the trials so far are kept in " + (run.out / "history").string() +
                      "; run the same command again to continue");
  if (f.json) {
    std::cout << run.json.dump(2) << "\n";
  } else {
    printReport(run.result);
    std::printf("wrote %s, %s\n", (run.out / "diagnosed.json").c_str(), (run.out / "diagnosis.json").c_str());
  }
}

}  // namespace

void addDiagnoseCommands(CLI::App& app) {
  auto f = std::make_shared<DiagnoseFlags>();
  auto* cmd = app.add_subcommand("diagnose",
                                 "Trace the residual between measurements and the model to a missing effect, add it, "
                                 "report the error before and after");
  cmd->add_option("config", f->config, "config CONFIG.json, the format of calibrate (docs/diagnosis.md)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", f->out, "folder for the results (default: diagnosis/ beside the config)");
  cmd->add_option("--effects", f->effects, "only these effects of the library (default: all)")->delimiter(',');
  cmd->add_option("--parallel", f->parallel, "simulations at once (default: the config's, else one per core)");
  cmd->add_flag("--json", f->json, "print the result as JSON");
  cmd->add_flag("--quiet", f->quiet, "no progress lines");
  auto backend = addBackendFlags(*cmd);
  cmd->callback([f, backend] { runDiagnose(*f, *backend); });
}

}  // namespace powdertwin::cli
