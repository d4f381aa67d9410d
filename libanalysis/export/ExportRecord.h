// SPDX-License-Identifier: Apache-2.0
#pragma once
// export.json beside an exported deck: the engine, the scene, the deck's facts (ExportedDeck) and
// the parameter set with the scene's section, so that reading the run back (`sim import`) knows
// the drum's speed and size, the time step and the materials without being told again.
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "libanalysis/export/EngineDeck.h"

namespace powdertwin::exchange {

inline constexpr const char* kExportRecordFile = "export.json";

nlohmann::json toJson(const ExportedDeck& d);

// Writes folder/export.json (atomically) and adds it to d's files.
void writeExportRecord(ExportedDeck& d, const params::ParameterSet& setWithScene, const std::string& scene);

struct ExportRecord {
  std::string engine, scene;
  double timeStep = 0.0;
  params::ParameterSet set;  // with the scene's section
};

// The record in folder, or nothing when there is none; throws InputError when it is unreadable.
std::optional<ExportRecord> readExportRecord(const std::filesystem::path& folder);

}  // namespace powdertwin::exchange
