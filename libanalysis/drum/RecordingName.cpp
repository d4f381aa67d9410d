// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/drum/RecordingName.h"

#include <filesystem>
#include <regex>

namespace powdertwin::drum {

std::optional<double> rpmFromFileName(const std::string& path) {
  static const std::regex token("([0-9]+(\\.[0-9]+)?)[ _-]?rpm", std::regex::icase);
  const std::string name = std::filesystem::path(path).filename().string();
  std::smatch m;
  if (std::regex_search(name, m, token)) return std::stod(m[1].str());
  return std::nullopt;
}

}  // namespace powdertwin::drum
