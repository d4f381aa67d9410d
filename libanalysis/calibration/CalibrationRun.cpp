// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/CalibrationRun.h"

#include "libanalysis/calibration/CalibrationHistory.h"
#include "libanalysis/calibration/CalibrationReport.h"

#include <cmath>
#include <ctime>
#include <sstream>
#include <stdexcept>

#include "libanalysis/common/InputError.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libdem/io/AtomicFile.h"
#include "powdertwin/Version.h"

namespace powdertwin::calibration {

namespace fs = std::filesystem;

void stampProvenance(params::ParameterSet& set, const CalibrationConfig& config, const std::string& suffix,
                     const std::string& objective) {
  set.name = config.start.name.empty() ? suffix : config.start.name + ", " + suffix;
  auto& prov = set.provenance;
  prov.measurements.clear();
  for (const auto& v : config.videos) prov.measurements.push_back(v.file.string());
  for (const auto& e : config.exports) prov.measurements.push_back(e.string());
  prov.objective = objective;
  prov.program = std::string(kProgramName) + " " + kVersion;
  prov.seed = config.drum.seed;
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  prov.date = buf;
}

std::string trialsCsv(const CalibrationResult& r, const CalibrationProblem& p) {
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

CalibrationRun runCalibrationConfig(const fs::path& configFile, const CalibrationRunOptions& o) {
  CalibrationConfig config = readCalibrationConfig(configFile, true);
  if (o.parallel > 0) config.parallel = o.parallel;
  config.backend = o.backend;
  CalibrationRun run;
  run.out = o.out.empty() ? configFile.parent_path() / "calibration" : o.out;
  fs::create_directories(run.out);
  config.bedFolder = run.out / "beds";
  if (o.log) o.log("analysing " + std::to_string(config.videos.size() + config.exports.size()) + " measurement(s)...");
  try {
    run.problem = problemOf(config);
  } catch (const std::invalid_argument& e) {
    throw InputError(configFile.string(), e.what());
  }
  // The beds in the out folder are this calibration's (a resumed one takes them).
  for (const auto& c : run.problem.conditions)
    if (auto d = std::dynamic_pointer_cast<const DrumCondition>(c)) d->beds()->setOwner(historyHeader(run.problem).dump());
  if (o.onProblem) o.onProblem(run.problem);
  CalibrationOptions options;
  options.parallel = config.parallel;
  options.cancel = o.cancel;
  options.history = run.out / "history.jsonl";
  options.onTrial = o.onTrial;
  options.log = o.log;
  run.result = calibrate(run.problem, options);
  CalibrationResult& r = run.result;
  stampProvenance(r.parameters, config, "calibrated",
                  "calibrate " + configFile.filename().string() + ": noise-normalised drum centroid, angle and bed mismatch");
  run.json = toJson(r, run.problem);
  run.json["parameters"] = params::toJson(r.parameters);
  // Per condition, the image difference of the simulated candidate nearest the estimate.
  for (std::size_t c = 0; c < run.problem.conditions.size() && c < run.json["conditions"].size(); ++c) {
    const auto& obs = run.problem.conditions[c]->observations();
    for (std::size_t i = 0; i < obs.size(); ++i)
      if (obs[i].name == "image_difference_mm2" && r.bestTrial >= 0 && r.bestTrial < static_cast<int>(r.trials.size())) {
        const auto& v = r.trials[static_cast<std::size_t>(r.bestTrial)].values;
        if (c < v.size() && i < v[c].size() && std::isfinite(v[c][i])) run.json["conditions"][c]["image_difference_mm2"] = v[c][i];
      }
  }
  if (!config.heldOut.empty() && !r.cancelled) {
    // Every drum speed with the calibrated set: the fitted ones (their steady beds kept) and the
    // held-out ones.
    std::vector<std::shared_ptr<const DrumCondition>> drums;
    std::vector<bool> fitted;
    std::vector<double> fittedSpeeds;
    std::shared_ptr<DrumBeds> beds;
    for (const auto& c : run.problem.conditions)
      if (auto d = std::dynamic_pointer_cast<const DrumCondition>(c)) {
        drums.push_back(d), fitted.push_back(true), fittedSpeeds.push_back(d->speed());
        beds = d->beds();
      }
    // A held-out speed starts from the nearest fitted speed's steady bed.
    for (const auto& v : config.heldOut) {
      try {
        drums.push_back(std::make_shared<DrumCondition>(v.file, v.rpm, config.drum, config.backend,
                                                        config.reuseBedSeconds, beds, fittedSpeeds));
      } catch (const std::invalid_argument& e) {
        throw InputError(configFile.string(), e.what());
      }
      fitted.push_back(false);
    }
    if (o.log) o.log("simulating " + std::to_string(drums.size()) + " speeds with the calibrated set...");
    run.speeds = checkConditions(drums, fitted, r.parameters, config.parallel, o.cancel);
    nlohmann::json speeds = nlohmann::json::array();
    for (const auto& s : run.speeds) speeds.push_back(toJson(s));
    run.json["speeds"] = speeds;
    run.json["report"] = writeCalibrationReport(run.out, "Calibration: " + configFile.filename().string(), r, run.speeds).string();
  }
  run.json["config"] = configFile.string();
  run.json["out"] = run.out.string();
  params::writeParameterSet(run.out / "calibrated.json", r.parameters);
  writeTextAtomically(run.out / "calibration.json", run.json.dump(2) + "\n");
  writeTextAtomically(run.out / "trials.csv", trialsCsv(r, run.problem));
  return run;
}

}  // namespace powdertwin::calibration
