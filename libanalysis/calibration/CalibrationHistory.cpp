// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/CalibrationHistory.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "libanalysis/params/ParameterSetJson.h"
#include "libdem/io/AtomicFile.h"

namespace powdertwin::calibration {

using nlohmann::json;

namespace {

// A number the history wrote: NaN and infinities are not JSON and were written as null.
double storedNumber(const json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }
std::vector<double> storedNumbers(const json& j) {
  std::vector<double> v;
  for (const json& x : j) v.push_back(storedNumber(x));
  return v;
}

// NaN is not JSON: a value the twin could not measure is written as null and read back as NaN.
void appendLine(const std::filesystem::path& file, const json& j) {
  std::ofstream out(file, std::ios::app);
  out << j.dump(-1, ' ', false, json::error_handler_t::replace) << "\n";
  out.flush();
}

}  // namespace

json historyHeader(const CalibrationProblem& p) {
  json conditions = json::array();
  for (const auto& c : p.conditions) {
    json condition = {{"label", c->label()}, {"setup", c->simulationSetup()}};
    if (!c->variantKey().empty()) condition["variant"] = c->variantKey();
    conditions.push_back(condition);
  }
  json free = json::array();
  for (const auto& f : p.free) free.push_back({f.name, f.lower, f.upper});
  json header = {{"history", "powdertwin-calibration"}, {"version", 2}, {"start", params::toJson(p.start)},
                 {"fixed", p.fixed}, {"free", free}, {"conditions", conditions}, {"weights", p.weights},
                 {"budget", p.budget}};
  // The noise model weighs the trials' objectives: a history under another is not this one's.
  if (!p.noise.empty()) {
    json noise = json::array();
    for (const auto& n : p.noise) noise.push_back(n.toJson());
    header["noise"] = noise;
  }
  for (const auto& t : p.ties) header["ties"][t.target] = t.source;
  return header;
}

CalibrationHistory::CalibrationHistory(const std::filesystem::path& file, const json& header) : file_(file) {
  if (file.empty()) return;
  std::ifstream in(file);
  std::string line;
  bool first = true, cut = false;
  while (std::getline(in, line)) {
    json j;
    try {
      j = json::parse(line);
    } catch (const json::exception&) {
      cut = true;  // a line cut by a kill: the trials before it stand
      break;
    }
    if (first) {
      first = false;
      if (j != header) break;
      matches_ = true;
      continue;
    }
    (j.contains("simulation") ? simulations_ : loaded_).push_back(j);
  }
  in.close();
  if (!matches_) loaded_.clear(), simulations_.clear();
  // A new or different calibration starts the file afresh; a cut line is dropped, so that
  // the trials appended next start on a line of their own. Atomic: a kill now loses nothing.
  if (!matches_ || cut) {
    std::string text = header.dump() + "\n";
    for (const auto* lines : {&simulations_, &loaded_})
      for (const json& j : *lines) text += j.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
    writeTextAtomically(file, text);
  }
}

bool CalibrationHistory::take(int index, const std::vector<double>& x, Trial& t) const {
  try {
    return takeStored(index, x, t);
  } catch (const json::exception&) {
    return false;
  }
}

bool CalibrationHistory::takeStored(int index, const std::vector<double>& x, Trial& t) const {
  // By the trial's own index (a calibration that starts from earlier trials stores only its new ones).
  const json* found = nullptr;
  if (static_cast<std::size_t>(index) < loaded_.size() && loaded_[static_cast<std::size_t>(index)].value("index", -1) == index)
    found = &loaded_[static_cast<std::size_t>(index)];
  for (std::size_t k = 0; !found && k < loaded_.size(); ++k)
    if (loaded_[k].value("index", -1) == index) found = &loaded_[k];
  if (!found) return false;
  const json& j = *found;
  const auto storedX = j.at("x").get<std::vector<double>>();
  if (storedX.size() != x.size()) return false;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (std::fabs(storedX[k] - x[k]) > 1e-12 * std::max(1.0, std::fabs(x[k]))) return false;
  Trial read = t;  // filled completely before t is touched
  read.x = x;
  read.failed = j.at("failed").get<bool>();
  read.error = j.value("error", "");
  read.values.clear(), read.noise.clear(), read.parts.clear();
  for (const json& v : j.at("values")) read.values.push_back(storedNumbers(v));
  for (const json& v : j.at("noise")) read.noise.push_back(storedNumbers(v));
  read.objective = storedNumber(j.at("objective"));
  for (const auto& [k, v] : j.at("parts").items()) read.parts[k] = storedNumber(v);
  read.wallSeconds = storedNumber(j.at("wall_seconds"));
  read.source = "history";
  t = std::move(read);
  return true;
}

void CalibrationHistory::restore(SimulationJournal& journal) const {
  for (const json& j : simulations_) {
    try {
      Simulated s;
      s.values = storedNumbers(j.at("values"));
      s.noise = storedNumbers(j.at("noise"));
      s.wallSeconds = storedNumber(j.at("wall_seconds"));
      journal.kept.store(j.at("simulation").get<std::string>(), s);
    } catch (const json::exception&) {
    }
  }
}

void CalibrationHistory::appendSimulation(const std::string& key, const Simulated& s) {
  if (file_.empty()) return;
  appendLine(file_, {{"simulation", key}, {"values", s.values}, {"noise", s.noise}, {"wall_seconds", s.wallSeconds}});
}

void CalibrationHistory::append(const Trial& t) {
  if (file_.empty()) return;
  appendLine(file_, {{"index", t.index}, {"x", t.x}, {"values", t.values}, {"noise", t.noise},
                     {"objective", t.objective}, {"parts", t.parts}, {"wall_seconds", t.wallSeconds},
                     {"failed", t.failed}, {"error", t.error}});
}

}  // namespace powdertwin::calibration
