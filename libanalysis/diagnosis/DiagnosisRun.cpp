// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/diagnosis/DiagnosisRun.h"

#include <stdexcept>

#include "libanalysis/calibration/CalibrationConfig.h"
#include "libanalysis/calibration/CalibrationHistory.h"
#include "libanalysis/calibration/CalibrationRun.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libdem/io/AtomicFile.h"

namespace powdertwin::diagnosis {

namespace fs = std::filesystem;

DiagnosisRun runDiagnosisConfig(const fs::path& configFile, const DiagnosisRunOptions& o) {
  calibration::CalibrationConfig config = calibration::readCalibrationConfig(configFile, false);
  if (o.parallel > 0) config.parallel = o.parallel;
  config.backend = o.backend;
  DiagnosisRun run;
  run.out = o.out.empty() ? configFile.parent_path() / "diagnosis" : o.out;
  config.bedFolder = run.out / "beds";
  if (o.log) o.log("analysing " + std::to_string(config.videos.size() + config.exports.size()) + " measurement(s)...");
  calibration::CalibrationProblem problem;
  try {
    problem = calibration::problemOf(config);
  } catch (const std::invalid_argument& e) {
    throw InputError(configFile.string(), e.what());
  }
  for (const auto& c : problem.conditions)
    if (auto d = std::dynamic_pointer_cast<const calibration::DrumCondition>(c))
      d->beds()->setOwner(calibration::historyHeader(problem).dump());
  DiagnosisOptions options;
  options.parallel = config.parallel;
  options.cancel = o.cancel;
  for (const auto& name : o.effects) {
    if (!findEffect(name)) {
      std::string names;
      for (const auto& e : effectLibrary()) names += (names.empty() ? "" : ", ") + e.name;
      throw InputError("--effects", "unknown effect '" + name + "' (the library has: " + names + ")");
    }
  }
  options.effects = o.effects;
  // A config's `free` names the existing parameters to recalibrate (default: the friction).
  if (!problem.free.empty()) options.existing = problem.free;
  options.historyDir = run.out / "history";
  options.log = o.log;
  fs::create_directories(run.out);
  run.result = diagnose(problem, options);
  DiagnosisResult& r = run.result;
  if (r.cancelled) return run;

  calibration::stampProvenance(r.parameters, config, "diagnosed",
                               "diagnose " + configFile.filename().string() + ": effect " + r.effect);
  run.json = toJson(r);
  run.json["config"] = configFile.string();
  run.json["out"] = run.out.string();
  params::writeParameterSet(run.out / "diagnosed.json", r.parameters);
  writeTextAtomically(run.out / "diagnosis.json", run.json.dump(2) + "\n");
  return run;
}

}  // namespace powdertwin::diagnosis
