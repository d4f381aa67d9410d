// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/CalibrationConfig.h"

#include "libanalysis/common/InputError.h"
#include "libanalysis/common/JsonFields.h"
#include "libanalysis/params/ParameterNames.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libanalysis/twin/Instrument.h"

namespace powdertwin::calibration {

namespace fs = std::filesystem;
using nlohmann::json;

std::string freeParameterProblem(const FreeParameter& fp) {
  const params::ParameterInfo* info = params::findParameter(fp.name);
  if (!info) return "unknown parameter (known: " + params::parameterNameList() + ")";
  if (!(fp.lower < fp.upper)) return "the lower bound must be below the upper one";
  if (fp.lower < info->lower || fp.upper > info->upper)
    return "bounds must lie within " + std::to_string(info->lower) + " .. " + std::to_string(info->upper) + " (" +
           info->meaning + ")";
  return {};
}

params::ParameterSet withTies(params::ParameterSet set, const std::vector<ParameterTie>& ties) {
  std::vector<std::pair<std::string, double>> values;
  for (const auto& t : ties) values.emplace_back(t.target, params::getParameter(set, t.source));
  return values.empty() ? set : params::withParameters(std::move(set), values);
}

CalibrationConfig readCalibrationConfig(const fs::path& file, bool requireFree) {
  return calibrationConfigFromJson(readJsonFile(file), file, requireFree);
}

CalibrationConfig calibrationConfigFromJson(const json& j, const fs::path& file, bool requireFree) {
  JsonFields top(j, file.string());
  CalibrationConfig c;
  c.file = file;
  const fs::path base = file.parent_path();
  const auto resolve = [&](const std::string& p) { return fs::path(p).is_absolute() ? fs::path(p) : base / p; };
  // A name the system cannot look up (too long, a loop of links) is as missing as an absent file.
  const auto exists = [](const fs::path& p) {
    std::error_code ec;
    return fs::exists(p, ec);
  };
  const std::string start = top.string("start", "");
  if (!start.empty()) {
    c.startFile = resolve(start);
    if (!exists(*c.startFile)) top.fail("start", "no such file: " + c.startFile->string());
    c.start = params::readParameterSet(*c.startFile);
  } else {
    c.start = params::plainModel();
  }
  c.drum = twin::drumConditions(c.start);
  if (top.has("instrument")) {
    const std::string name = top.string("instrument", "");
    const twin::Instrument* instrument = twin::findInstrument(name);
    if (!instrument) top.fail("instrument", "unknown instrument '" + name + "' (known: " + twin::instrumentNames() + ")");
    c.drum = twin::withInstrument(c.drum, *instrument);
  }
  if (auto d = top.object("drum")) {
    if (auto scene = d->object("scene")) c.drum = twin::drumConditionsFromJson(std::move(*scene), c.drum);
    c.drum.spinUp = d->number("spin_up_s", c.drum.spinUp);
    c.drum.record = d->number("record_s", c.drum.record);
    if (!(c.drum.spinUp >= 0.0)) d->fail("spin_up_s", "expected seconds >= 0");
    if (!(c.drum.record > 0.0)) d->fail("record_s", "expected seconds > 0");
    c.reuseBedSeconds = d->number("reuse_bed_s", 0.0);
    if (!(c.reuseBedSeconds >= 0.0)) d->fail("reuse_bed_s", "expected seconds >= 0 (0: every candidate from a settled bed)");
    // Videos and photographs are listed alike; held-out ones the same way.
    const auto list = [&](const char* key, std::vector<DrumVideo>& into) {
      const json* videos = d->raw(key);
      if (!videos) return;
      if (!videos->is_array()) d->fail(key, "expected a list of {\"file\": \"exp_44rpm.mp4\", \"rpm\": 44}");
      for (std::size_t k = 0; k < videos->size(); ++k) {
        JsonFields v((*videos)[k], file.string(), d->keyPath(key) + "[" + std::to_string(k) + "]");
        DrumVideo dv;
        const std::string f = v.string("file", "");
        if (f.empty()) v.fail("file", "every measurement needs its file");
        dv.file = resolve(f);
        if (!exists(dv.file)) v.fail("file", "no such file: " + dv.file.string());
        dv.rpm = v.number("rpm", NAN);
        if (!(std::isfinite(dv.rpm) && dv.rpm > 0.0)) v.fail("rpm", "every measurement needs the drum speed in rpm (> 0)");
        v.finish();
        into.push_back(dv);
      }
    };
    list("videos", c.videos);
    list("photographs", c.videos);
    list("held_out", c.heldOut);
    if (c.videos.empty())
      d->fail("videos", "expected a list of {\"file\": \"exp_44rpm.mp4\", \"rpm\": 44} (or \"photographs\")");
    d->finish();
  }
  c.shearCell = twin::shearCellSetup(c.start);
  if (auto s = top.object("shear")) {
    if (auto cell = s->object("cell")) c.shearCell = twin::shearCellSetupFromJson(std::move(*cell), c.shearCell);
    for (const auto& e : s->strings("exports")) {
      c.exports.push_back(resolve(e));
      if (!exists(c.exports.back())) s->fail("exports", "no such file: " + c.exports.back().string());
    }
    if (c.exports.empty()) s->fail("exports", "expected a list of shear exports");
    s->finish();
  }
  if (c.videos.empty() && c.exports.empty())
    throw InputError(file.string(), "give measurements: a \"drum\" section with videos and/or a \"shear\" section with exports");
  if (const json* free = top.raw("free")) {
    if (!free->is_object()) top.fail("free", "expected {\"name\": [low, high], ...}");
    for (auto it = free->begin(); it != free->end(); ++it) {
      const std::string key = "free." + it.key();
      if (!params::findParameter(it.key())) throw InputError(file.string(), "'" + key + "': " + freeParameterProblem({it.key()}));
      if (!it->is_array() || it->size() != 2 || !(*it)[0].is_number() || !(*it)[1].is_number())
        throw InputError(file.string(), "'" + key + "': expected bounds [low, high]");
      FreeParameter fp{it.key(), (*it)[0].get<double>(), (*it)[1].get<double>()};
      if (const std::string problem = freeParameterProblem(fp); !problem.empty())
        throw InputError(file.string(), "'" + key + "': " + problem);
      c.free.push_back(fp);
    }
  }
  if (requireFree && c.free.empty()) top.fail("free", "name at least one parameter to calibrate, with bounds");
  if (const json* fixed = top.raw("fixed")) {
    if (!fixed->is_object()) top.fail("fixed", "expected {\"name\": value, ...}");
    for (auto it = fixed->begin(); it != fixed->end(); ++it) {
      const params::ParameterInfo* info = params::findParameter(it.key());
      if (!info)
        throw InputError(file.string(), "'fixed." + it.key() + "': unknown parameter (known: " + params::parameterNameList() + ")");
      if (!it->is_number()) throw InputError(file.string(), "'fixed." + it.key() + "': expected a number");
      const double v = it->get<double>();
      if (v < info->lower || v > info->upper)
        throw InputError(file.string(), "'fixed." + it.key() + "': " + std::to_string(v) + " lies outside " +
                                            std::to_string(info->lower) + " .. " + std::to_string(info->upper) + " (" +
                                            info->meaning + ")");
      c.fixed.emplace_back(it.key(), v);
    }
  }
  if (const json* tie = top.raw("tie")) {
    if (!tie->is_object()) top.fail("tie", "expected {\"wall_friction\": \"static_friction\", ...}");
    for (auto it = tie->begin(); it != tie->end(); ++it) {
      const std::string key = "tie." + it.key();
      const auto problem = [&](const std::string& what) { throw InputError(file.string(), "'" + key + "': " + what); };
      if (!params::findParameter(it.key())) problem("unknown parameter (known: " + params::parameterNameList() + ")");
      if (!it->is_string() || !params::findParameter(it->get<std::string>()))
        problem("expected the name of the parameter it takes its value from (known: " + params::parameterNameList() + ")");
      const std::string source = it->get<std::string>();
      if (source == it.key()) problem("a parameter cannot be tied to itself");
      if (tie->contains(source)) problem("'" + source + "' is itself tied: tie to the parameter it follows");
      for (const auto& f : c.free)
        if (f.name == it.key()) problem("a free parameter cannot be tied (leave it out of \"free\")");
      for (const auto& f : c.fixed)
        if (f.first == it.key()) problem("a fixed parameter cannot be tied (leave it out of \"fixed\")");
      c.ties.push_back({it.key(), source});
    }
  }
  if (auto w = top.object("weights")) {
    for (auto& [name, value] : c.weights) {
      value = w->number(name.c_str(), value);
      if (value < 0.0) w->fail(name.c_str(), "weights must be >= 0");
    }
    w->finish();
  }
  const std::uint64_t budget = top.unsignedInteger("budget", static_cast<std::uint64_t>(c.budget));
  if (budget < 1 || budget > 10000) top.fail("budget", "expected 1 to 10000 simulations");
  c.budget = static_cast<int>(budget);
  c.seed = top.unsignedInteger("seed", c.seed);
  c.drum.seed = top.has("seed") ? c.seed : c.drum.seed;
  const std::uint64_t parallel = top.unsignedInteger("parallel", 0);
  if (parallel > 1024) top.fail("parallel", "expected 0 (one per core) to 1024 simulations at once");
  c.parallel = static_cast<int>(parallel);
  top.finish();
  return c;
}

}  // namespace powdertwin::calibration
