// SPDX-License-Identifier: Apache-2.0
#pragma once
// A diagnosis as `powdertwin diagnose CONFIG --out DIR` runs it, for every front end (the command
// line, the desktop application): the config read, its measurements analysed, the diagnosis run
// with its histories in DIR/history (so a run stopped and started again continues), and the
// result written atomically as DIR/diagnosed.json (the final parameter set, with its provenance)
// and DIR/diagnosis.json (the result's JSON, the same as `--json` prints).
#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "libanalysis/diagnosis/Diagnosis.h"
#include "libanalysis/export/Backend.h"

namespace powdertwin::diagnosis {

struct DiagnosisRunOptions {
  std::filesystem::path out;          // empty: the config's folder / "diagnosis"
  std::vector<std::string> effects;   // empty: the whole library; an unknown name is an InputError
  int parallel = 0;                   // 0: the config's
  exchange::Backend backend;          // where the simulations run (the embedded core by default)
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(const std::string&)> log;
};

struct DiagnosisRun {
  DiagnosisResult result;
  nlohmann::json json;               // what diagnosis.json holds (empty when cancelled)
  std::filesystem::path out;
};

// Throws InputError naming the config (or the effect) when it cannot run. Stopped through
// `cancel`, it returns with result.cancelled set: the histories keep what was simulated and no
// result file is written.
DiagnosisRun runDiagnosisConfig(const std::filesystem::path& config, const DiagnosisRunOptions& options);

}  // namespace powdertwin::diagnosis
