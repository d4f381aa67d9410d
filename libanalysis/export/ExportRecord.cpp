// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/export/ExportRecord.h"

#include <fstream>
#include <sstream>

#include "libanalysis/common/InputError.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libdem/io/AtomicFile.h"

namespace powdertwin::exchange {
namespace fs = std::filesystem;
using nlohmann::json;

json toJson(const ExportedDeck& d) {
  return {{"engine", engineName(d.engine)}, {"folder", d.folder.string()}, {"deck", d.deck},
          {"dump", d.dump},                 {"files", d.files},            {"particles", d.particles},
          {"time_step", d.timeStep},        {"steps", d.steps},            {"dump_interval", d.dumpInterval},
          {"caveats", d.caveats}};
}

void writeExportRecord(ExportedDeck& d, const params::ParameterSet& set, const std::string& scene) {
  d.files.push_back(kExportRecordFile);
  json r = toJson(d);
  r.erase("folder");
  r["scene"] = scene;
  r["parameter_set"] = params::toJson(set);
  writeTextAtomically(d.folder / kExportRecordFile, r.dump(2) + "\n");
}

std::optional<ExportRecord> readExportRecord(const fs::path& folder) {
  const fs::path file = folder / kExportRecordFile;
  if (!fs::exists(file)) return std::nullopt;
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  try {
    const json j = json::parse(text.str());
    ExportRecord r;
    r.engine = j.at("engine").get<std::string>();
    r.scene = j.at("scene").get<std::string>();
    r.timeStep = j.at("time_step").get<double>();
    r.set = params::parameterSetFromJson(j.at("parameter_set"), file.string());
    return r;
  } catch (const json::exception& e) {
    throw InputError(file.string(), std::string("not an export record: ") + e.what());
  }
}

}  // namespace powdertwin::exchange
