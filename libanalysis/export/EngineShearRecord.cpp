// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/export/EngineShearRecord.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "libanalysis/common/InputError.h"

namespace powdertwin::exchange {

namespace {
shear::ShearSeries parseRecord(std::istream& in, const std::string& source, double area, double arm) {
  std::map<std::string, std::size_t> col;
  shear::ShearSeries s;
  s.metadata.shearArea = area;
  std::string line;
  std::size_t number = 0;
  std::vector<double> v, steps;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::istringstream ls(line);
    if (line[line.find_first_not_of(" \t")] == '#') {
      std::string hash, name;
      ls >> hash;
      col.clear();
      for (std::size_t i = 0; ls >> name; ++i)
        if (!col.emplace(name, i).second)
          throw InputError(source, number, 0, "the header names the column \"" + name + "\" twice");
      for (const char* need : {"time", "Fz", "Tz", "zlid", "phase"})
        if (!col.count(need))
          throw InputError(source, number, 0, std::string("the header names no column \"") + need + "\"");
      continue;
    }
    if (col.empty()) throw InputError(source, number, 0, "a data row before the header \"# step time Fx ... phase cycle\"");
    v.clear();
    for (std::string token; ls >> token;) {
      double x = 0;
      const auto [p, ec] = std::from_chars(token.data(), token.data() + token.size(), x);
      if (ec != std::errc() || p != token.data() + token.size() || !std::isfinite(x))
        throw InputError(source, number, v.size() + 1, "not a number: \"" + token + "\"");
      v.push_back(x);
    }
    if (v.size() != col.size())
      throw InputError(source, number, 0, "the row has " + std::to_string(v.size()) + " values, the header names " +
                                              std::to_string(col.size()) + " (truncated?)");
    // LAMMPS prints a sample again when the next run starts on its step: the first stands.
    if (col.count("step") && !steps.empty() && v[col["step"]] == steps.back()) continue;
    if (col.count("step")) steps.push_back(v[col["step"]]);
    const double t = v[col["time"]];
    if (!s.time.empty() && t < s.time.back()) throw InputError(source, number, 0, "time runs backwards");
    s.time.push_back(t);
    s.normalStress.push_back(v[col["Fz"]] / area);
    s.shearStress.push_back(v[col["Tz"]] / arm);
    s.lidHeight.push_back(v[col["zlid"]]);
    const int code = static_cast<int>(std::lround(v[col["phase"]]));
    s.phase.push_back(code == 1 ? shear::ShearPhase::PreShear
                                : code == 2 ? shear::ShearPhase::ShearToFailure : shear::ShearPhase::Unknown);
  }
  if (s.time.empty()) throw InputError(source, "no data rows in the shear record");
  return s;
}
}  // namespace

shear::ShearSeries readEngineShearRecord(const std::filesystem::path& file, double area, double arm) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "cannot open the shear record");
  return parseRecord(in, file.string(), area, arm);
}

shear::ShearSeries parseEngineShearRecord(const std::string& text, const std::string& source, double area, double arm) {
  std::istringstream in(text);
  return parseRecord(in, source, area, arm);
}

}  // namespace powdertwin::exchange
