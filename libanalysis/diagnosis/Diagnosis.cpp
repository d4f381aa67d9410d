// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/diagnosis/Diagnosis.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "libanalysis/drum/DrumComparison.h"
#include "libanalysis/params/ParameterNames.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libdem/core/Errors.h"

namespace powdertwin::diagnosis {

using calibration::CalibrationProblem;
using nlohmann::json;

namespace {

std::vector<ResidualFeature> residualOf(const calibration::DrumCondition& c, const drum::DrumAnalysis& sim) {
  const calibration::DrumFeatures& m = c.features();
  const calibration::DrumFeatures s = calibration::drumFeatures(sim);
  const auto feature = [&](const char* name, const calibration::Measured& a, const calibration::Measured& b) {
    return ResidualFeature{c.label(), c.speed(), name, a.value, b.value, std::sqrt(a.noise * a.noise + b.noise * b.noise)};
  };
  std::vector<ResidualFeature> out{feature("centroid_x_r", m.centroidX, s.centroidX),
                                   feature("centroid_y_r", m.centroidY, s.centroidY),
                                   feature("fill", m.fill, s.fill),
                                   feature("angle_deg", m.angleDeg, s.angleDeg),
                                   feature("flowing_angle_deg", m.flowingAngleDeg, s.flowingAngleDeg),
                                   feature("s_shape", m.sShape, s.sShape)};
  // Avalanches: a rate, its noise from counting (sqrt(n) events over the recorded time).
  const double seconds = c.measurement().fps > 0 ? static_cast<double>(c.measurement().frames) / c.measurement().fps : 1.0;
  const double noise = std::sqrt(std::max(1.0, m.avalancheRateHz * seconds + s.avalancheRateHz * seconds)) / seconds;
  out.push_back({c.label(), c.speed(), "avalanche_rate_hz", m.avalancheRateHz, s.avalancheRateHz, noise});
  return out;
}

// A shear test's residual: τpre and the incipient-flow points (the condition's observations, with
// their noise), the pre-shear overshoot and the peak/steady ratio of the curves. The shape
// features' noise: the relative scatter of the pre-shears, on a ratio of two such values.
std::vector<ResidualFeature> residualOf(const calibration::ShearCondition& c, const calibration::Simulated& sim) {
  std::vector<ResidualFeature> out;
  const auto& obs = c.observations();
  for (std::size_t k = 0; k < obs.size() && k < sim.values.size(); ++k) {
    if (obs[k].distance) continue;  // the curve's misfit is no feature of its own
    const double simNoise = k < sim.noise.size() ? sim.noise[k] : 0.0;
    out.push_back({c.label(), 0.0, obs[k].name, obs[k].measured, sim.values[k],
                   std::sqrt(obs[k].noise * obs[k].noise + simNoise * simNoise)});
  }
  // Both are ratios of two τ's (the overshoot less one): a relative scatter s on each gives the
  // ratio about sqrt(2) s of itself.
  const auto shape = [&](const char* name, double offset) {
    if (!sim.detail.contains("features") || !sim.detail["features"].contains(name)) return;
    const nlohmann::json& f = sim.detail["features"][name];
    const auto number = [&](const char* key) {
      return f.contains(key) && f[key].is_number() ? f[key].get<double>() : std::nan("");
    };
    const double m = number("measured"), s = number("simulated");
    if (!std::isfinite(m) || !std::isfinite(s)) return;
    out.push_back({c.label(), 0.0, name, m, s, std::sqrt(2.0) * c.relativeScatter() * std::fabs(m + offset)});
  };
  shape("preshear_overshoot", 1.0);
  shape("peak_steady_ratio", 0.0);
  return out;
}

// The simulated analyses of a set under every condition (from the cache, simulating what is missing).
std::vector<std::optional<drum::DrumAnalysis>> analysesOf(const CalibrationProblem& p, const params::ParameterSet& set,
                                                          calibration::SimulationCache& cache, int parallel,
                                                          const std::atomic<bool>* cancel, int& simulations) {
  CalibrationProblem fixedSet = p;
  fixedSet.start = set;
  fixedSet.free.clear();
  fixedSet.fixed.clear();
  int count = 0;
  calibration::simulateCandidates(fixedSet, {{}}, parallel, cancel, &cache, &count);
  simulations += count;
  std::vector<std::optional<drum::DrumAnalysis>> out;
  for (const auto& c : p.conditions) {
    calibration::Simulated s;
    if (cache.find(calibration::simulationKey(set, *c), s)) out.push_back(s.drum);
    else out.emplace_back();
  }
  return out;
}

double rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
}

}  // namespace

DiagnosisResult diagnose(const CalibrationProblem& base, const DiagnosisOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (base.conditions.empty()) throw dem::ParameterError("diagnosis: no measured condition");
  DiagnosisResult r;
  calibration::SimulationCache cache;
  const auto log = [&](const std::string& s) {
    if (options.log) options.log(s);
  };
  const auto cancelled = [&] { return options.cancel && options.cancel->load(); };
  const int parallel = options.parallel;
  // The start set with the fixed values; the problem's free parameters are not the diagnosis'.
  CalibrationProblem startProblem = base;
  startProblem.free.clear();
  const params::ParameterSet start = calibration::candidateSet(startProblem, {});

  // 1. The starting model and its residual.
  log("simulating the starting model under " + std::to_string(base.conditions.size()) + " condition(s)");
  r.before = analysesOf(base, start, cache, parallel, options.cancel, r.simulations);
  if (cancelled()) return r.cancelled = true, r;
  {
    // The starting model's simulation per condition, looked up once (empty where it is missing).
    std::vector<calibration::Simulated> simulated(base.conditions.size());
    std::vector<std::vector<double>> values, noise;
    for (std::size_t c = 0; c < base.conditions.size(); ++c) {
      cache.find(calibration::simulationKey(start, *base.conditions[c]), simulated[c]);
      values.push_back(simulated[c].values);
      noise.push_back(simulated[c].noise);
    }
    for (std::size_t c = 0; c < base.conditions.size(); ++c) {
      const auto* dc = dynamic_cast<const calibration::DrumCondition*>(base.conditions[c].get());
      if (dc && r.before[c]) {
        const auto f = residualOf(*dc, *r.before[c]);
        r.residual.insert(r.residual.end(), f.begin(), f.end());
      }
      if (const auto* sc = dynamic_cast<const calibration::ShearCondition*>(base.conditions[c].get())) {
        const auto f = residualOf(*sc, simulated[c]);
        r.residual.insert(r.residual.end(), f.begin(), f.end());
      }
    }
    bool complete = true;
    for (const auto& v : values) complete = complete && !v.empty();
    if (!complete) throw dem::ParameterError("diagnosis: the starting model could not be simulated under every condition");
    r.startObjective = calibration::objectiveOf(base, values, noise, nullptr);
  }
  for (const auto& c : base.conditions) r.observations += static_cast<int>(c->observations().size());
  const double n = r.observations;
  r.noiseBand = n + 2.0 * std::sqrt(2.0 * n);
  r.noiseMargin = 2.0 * std::sqrt(2.0 * n);
  log("starting model: objective " + std::to_string(r.startObjective) + " (" + std::to_string(r.observations) +
      " observations; within the noise below " + std::to_string(r.noiseBand) + ")");

  const auto calibrateWith = [&](const std::string& name, std::vector<calibration::FreeParameter> free) {
    CalibrationProblem p = base;
    p.free = std::move(free);
    p.budget = options.candidatesPerEffect * static_cast<int>(base.conditions.size());
    calibration::CalibrationOptions o;
    o.parallel = parallel;
    o.cancel = options.cancel;
    o.cache = &cache;
    if (!options.historyDir.empty()) {
      std::filesystem::create_directories(options.historyDir);
      o.history = options.historyDir / (name + ".jsonl");
    }
    const calibration::CalibrationResult c = calibration::calibrate(p, o);
    CandidateScore s;
    s.effect = name;
    s.estimates = c.estimates;
    s.objective = c.objective;
    s.removed = r.startObjective > 0 ? 1.0 - c.objective / r.startObjective : 0.0;
    s.simulations = c.simulations;
    s.warnings = c.warnings;
    r.simulations += c.simulations;
    r.resumed += c.resumed;
    r.resumedSimulations += c.resumedSimulations;
    log(name + ": objective " + std::to_string(c.objective) + " (" + std::to_string(c.simulations) + " simulations)");
    return std::make_pair(s, c.parameters);
  };

  // 2. The existing parameters recalibrated.
  auto [existing, existingSet] = calibrateWith("existing", options.existing);
  r.existing = existing;
  if (cancelled()) return r.cancelled = true, r;
  params::ParameterSet final = existingSet;
  if (r.existing.objective <= r.noiseBand) {
    r.effect = "none";
    r.verdict = "no missing effect: recalibrating the existing parameters explains the measurements within their noise";
  } else {
    // 3. Every effect of the library, calibrated against all conditions at once.
    std::vector<std::pair<CandidateScore, params::ParameterSet>> tried;
    for (const auto& e : effectLibrary()) {
      if (!options.effects.empty() && std::find(options.effects.begin(), options.effects.end(), e.name) == options.effects.end())
        continue;
      if (cancelled()) break;
      tried.push_back(calibrateWith(e.name, {{e.parameter, e.lower, e.upper}}));
    }
    if (cancelled()) return r.cancelled = true, r;
    std::sort(tried.begin(), tried.end(), [](const auto& a, const auto& b) { return a.first.objective < b.first.objective; });
    for (const auto& t : tried) r.candidates.push_back(t.first);
    if (!tried.empty() && tried.front().first.objective < r.existing.objective - r.noiseMargin) {
      r.effect = tried.front().first.effect;
      final = tried.front().second;
      const Effect* e = findEffect(r.effect);
      r.verdict = "missing effect: " + r.effect + " (" + (e ? e->signature : "") + ")";
    } else {
      r.effect = "none";
      r.verdict = "no effect of the library explains the residual better than recalibrating the existing "
                  "parameters (by more than the noise); the residual remains";
    }
  }
  r.parameters = final;

  // 4. The final model simulated; errors before and after.
  r.after = analysesOf(base, final, cache, parallel, options.cancel, r.simulations);
  std::vector<double> before, after;
  for (std::size_t c = 0; c < base.conditions.size(); ++c) {
    const auto* dc = dynamic_cast<const calibration::DrumCondition*>(base.conditions[c].get());
    if (!dc || !r.before[c] || !r.after[c]) continue;
    const drum::DrumComparison b = drum::compareDrums(dc->measurement(), *r.before[c]);
    const drum::DrumComparison a = drum::compareDrums(dc->measurement(), *r.after[c]);
    ConditionError e;
    e.label = dc->label();
    e.speed = dc->speed();
    e.dxBefore = 100 * b.shiftR.x, e.dyBefore = 100 * b.shiftR.y;
    e.dxAfter = 100 * a.shiftR.x, e.dyAfter = 100 * a.shiftR.y;
    e.deviationXBefore = b.deviationPercent.x, e.deviationYBefore = b.deviationPercent.y;
    e.deviationXAfter = a.deviationPercent.x, e.deviationYAfter = a.deviationPercent.y;
    e.angleBefore = b.angleDifferenceDeg, e.angleAfter = a.angleDifferenceDeg;
    e.mismatchBefore = b.mismatchFraction, e.mismatchAfter = a.mismatchFraction;
    // The image difference each simulation's detail carries.
    const auto image = [&](const params::ParameterSet& set) {
      calibration::Simulated sim;
      return cache.find(calibration::simulationKey(set, *dc), sim) && sim.detail.contains("image_difference_mm2")
                 ? sim.detail["image_difference_mm2"].get<double>()
                 : NAN;
    };
    e.imageBefore = image(start), e.imageAfter = image(final);
    r.perCondition.push_back(e);
    before.push_back(e.dxBefore), before.push_back(e.dyBefore);
    after.push_back(e.dxAfter), after.push_back(e.dyAfter);
  }
  r.errorBefore = rms(before) * std::sqrt(2.0);  // per condition: the length of the shift
  r.errorAfter = rms(after) * std::sqrt(2.0);
  r.cancelled = cancelled();
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

json toJson(const DiagnosisResult& r) {
  const auto score = [](const CandidateScore& s) {
    json est = json::object();
    for (const auto& e : s.estimates) est[e.name] = {{"value", e.value}, {"low", e.low}, {"high", e.high}};
    return json{{"effect", s.effect}, {"parameters", est}, {"objective", s.objective},
                {"removed", s.removed}, {"simulations", s.simulations}, {"warnings", s.warnings}};
  };
  json j;
  j["effect"] = r.effect;
  j["verdict"] = r.verdict;
  j["parameters"] = params::toJson(r.parameters);
  j["error_before"] = r.errorBefore;
  j["error_after"] = r.errorAfter;
  j["error_measure"] = "RMS over conditions of the time-averaged centroid shift, % of the drum radius";
  j["objective"] = {{"start", r.startObjective}, {"observations", r.observations}, {"noise_band", r.noiseBand},
                    {"noise_margin", r.noiseMargin}, {"existing", r.existing.objective}};
  j["existing"] = score(r.existing);
  json cand = json::array();
  for (const auto& c : r.candidates) cand.push_back(score(c));
  j["candidates"] = cand;
  json chosen = nullptr;
  for (const auto& c : r.candidates)
    if (c.effect == r.effect) chosen = score(c);
  j["chosen"] = chosen;
  json per = json::array();
  for (const auto& e : r.perCondition)
    per.push_back({{"condition", e.label}, {"rpm", e.speed},
                   {"centroid_shift_percent_r", {{"before", {e.dxBefore, e.dyBefore}}, {"after", {e.dxAfter, e.dyAfter}}}},
                   {"centroid_deviation_percent", {{"before", {e.deviationXBefore, e.deviationYBefore}},
                                                   {"after", {e.deviationXAfter, e.deviationYAfter}}}},
                   {"angle_difference_deg", {{"before", e.angleBefore}, {"after", e.angleAfter}}},
                   {"mismatch_fraction", {{"before", e.mismatchBefore}, {"after", e.mismatchAfter}}},
                   {"image_difference_mm2", {{"before", std::isfinite(e.imageBefore) ? json(e.imageBefore) : json(nullptr)},
                                             {"after", std::isfinite(e.imageAfter) ? json(e.imageAfter) : json(nullptr)}}}});
  j["per_condition"] = per;
  json res = json::array();
  for (const auto& f : r.residual)
    res.push_back({{"condition", f.condition}, {"rpm", f.speed}, {"feature", f.name}, {"measured", f.measured},
                   {"simulated", f.simulated}, {"noise", f.noise}, {"z", f.z()}});
  j["residual"] = res;
  j["simulations"] = r.simulations;
  j["resumed_trials"] = r.resumed;
  j["resumed_simulations"] = r.resumedSimulations;
  j["wall_seconds"] = r.wallSeconds;
  j["cancelled"] = r.cancelled;
  return j;
}

}  // namespace powdertwin::diagnosis
