// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/diagnosis/Diagnosis.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>

#include "libanalysis/calibration/CalibrationHistory.h"
#include "libanalysis/calibration/SurfaceMinimiser.h"
#include "libanalysis/common/WorkerPool.h"
#include "libanalysis/drum/DrumComparison.h"
#include "libanalysis/params/ParameterNames.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libdem/core/Errors.h"

namespace powdertwin::diagnosis {

using calibration::CalibrationProblem;
using calibration::Simulated;
using nlohmann::json;

namespace {

// The features a drum condition is compared on in a diagnosis (the bed mismatch, a distance,
// is left to calibration: the features say the same with a noise of their own); the avalanche
// rate only where the measurement shows avalanches.
std::vector<std::string> drumFeatureNames(const calibration::DrumCondition& c) {
  std::vector<std::string> names{"centroid_x_r", "centroid_y_r", "angle_deg", "fill", "flowing_angle_deg", "s_shape"};
  if (c.measurement().avalanches.count() >= 2) names.push_back("avalanche_rate_hz");
  return names;
}

// The problem a diagnosis works on: the conditions compared on their features.
CalibrationProblem diagnosisProblem(const CalibrationProblem& base) {
  CalibrationProblem p = base;
  p.free.clear();
  for (auto& c : p.conditions) {
    calibration::ConditionVariant v;
    if (const auto* d = dynamic_cast<const calibration::DrumCondition*>(c.get())) v.observations = drumFeatureNames(*d);
    if (const auto* s = dynamic_cast<const calibration::ShearCondition*>(c.get())) v.observations = s->shapeObservations();
    if (auto replaced = c->variant(v)) c = replaced;
  }
  return p;
}

// The seed of the k-th replicate of a condition's twin (k = 0: the config's own).
std::uint64_t replicateSeed(std::uint64_t seed, int k) { return seed + 7919ULL * static_cast<std::uint64_t>(k); }

double rms(const std::vector<double>& v) {
  double s = 0;
  int n = 0;
  for (double x : v)
    if (std::isfinite(x)) s += x * x, ++n;
  return n == 0 ? NAN : std::sqrt(s / n);
}

std::string joined(const std::vector<const Effect*>& effects) {
  if (effects.empty()) return "existing";
  std::string s;
  for (const Effect* e : effects) s += (s.empty() ? "" : "+") + e->name;
  return s;
}

int libraryIndex(const Effect* e) {
  const auto& lib = effectLibrary();
  for (std::size_t k = 0; k < lib.size(); ++k)
    if (&lib[k] == e) return static_cast<int>(k);
  return -1;
}

// A model of the selection: the existing parameters and the effects added, fitted.
struct Model {
  std::vector<const Effect*> effects;   // library order
  double fillRatio = 1.0;               // the twin's fill over the config's
  std::vector<calibration::FreeParameter> free;
  CalibrationProblem problem;           // as fitted (its conditions carry the fill)
  calibration::CalibrationResult fit;
  CandidateScore score;
  int parameters() const { return static_cast<int>(free.size()) + (fillRatio != 1.0 ? 1 : 0); }
};

class Diagnoser {
 public:
  Diagnoser(const CalibrationProblem& base, const DiagnosisOptions& options, DiagnosisResult& r)
      : base_(base), problem_(diagnosisProblem(base)), options_(options), r_(r) {}

  void log(const std::string& s) const {
    if (options_.log) options_.log(s);
  }
  bool cancelled() const { return options_.cancel && options_.cancel->load(); }
  const CalibrationProblem& problem() const { return problem_; }

  // The starting model under every condition and its seed replicates, side by side; the noise
  // model from them. Returns false when cancelled.
  bool startAndNoise(const params::ParameterSet& start) {
    const std::size_t nc = problem_.conditions.size();
    const int k = std::max(1, options_.replicates);
    CalibrationProblem all = problem_;
    all.start = start;
    all.conditions.clear();
    all.noise.clear();
    for (int rep = 0; rep < k; ++rep)
      for (const auto& c : problem_.conditions) {
        if (rep == 0) {
          all.conditions.push_back(c);
          continue;
        }
        calibration::ConditionVariant v;
        v.seed = replicateSeed(c->seed(), rep);
        auto variant = c->variant(v);
        all.conditions.push_back(variant ? variant : c);
      }
    calibration::CalibrationHistory history(historyFile("replicates"), calibration::historyHeader(all));
    calibration::SimulationJournal journal;
    history.restore(journal);
    journal.append = [&history](const std::string& key, const Simulated& s) { history.appendSimulation(key, s); };
    log("simulating the starting model under " + std::to_string(nc) + " condition(s), " + std::to_string(k) +
        " pouring seed(s) each");
    int count = 0;
    calibration::simulateCandidates(all, {{}}, options_.parallel, options_.cancel, &cache_, &count,
                                    options_.historyDir.empty() ? nullptr : &journal);
    r_.simulations += count;
    r_.resumedSimulations += journal.taken.load();
    if (cancelled()) return false;
    start_.assign(nc, {});
    std::vector<std::vector<Simulated>> replicates(nc);
    for (std::size_t j = 0; j < all.conditions.size(); ++j) {
      Simulated s;
      const std::string key = calibration::simulationKey(start, *all.conditions[j]);
      if (!cache_.find(key, s) && !journal.kept.find(key, s)) continue;
      if (j < nc) start_[j] = s;
      else replicates[j % nc].push_back(s);
    }
    for (std::size_t c = 0; c < nc; ++c)
      if (start_[c].values.size() != problem_.conditions[c]->observations().size())
        throw dem::ParameterError("diagnosis: the starting model could not be simulated under " +
                                  problem_.conditions[c]->label());
    r_.noise = estimateNoiseModel(problem_, start_, replicates, options_.discrepancy);
    problem_.noise = r_.noise.conditions;
    return true;
  }
  const std::vector<Simulated>& start() const { return start_; }

  // Fits a model: the existing parameters and the effects' parameters (ranges widened up to
  // their physical limit while a fit ends at an upper bound), from `start`. A model that extends
  // another under the same conditions starts from that one's trials (calibration's prior), so
  // its design adds only points along the new parameter.
  Model fit(std::vector<const Effect*> effects, const params::ParameterSet& start, double fillRatio,
            const Model* extends = nullptr) {
    std::sort(effects.begin(), effects.end(), [](const Effect* a, const Effect* b) { return libraryIndex(a) < libraryIndex(b); });
    Model m;
    m.effects = effects;
    m.fillRatio = fillRatio;
    m.free = options_.existing;
    for (const Effect* e : effects)
      if (!e->fill) m.free.push_back({e->parameter, e->lower, e->upper});
    m.problem = problem_;
    if (fillRatio != 1.0)
      for (auto& c : m.problem.conditions)
        if (c->kind() == "drum") {
          calibration::ConditionVariant v;
          v.fill = c->fill() * fillRatio;
          if (auto f = c->variant(v)) c = f;
        }
    const std::string name = joined(effects);
    const bool continues = extends && extends->fillRatio == fillRatio;
    m.problem.start = continues ? extends->problem.start : start;
    const Model* earlier = continues ? extends : nullptr;
    const int nc = static_cast<int>(m.problem.conditions.size());
    for (int widening = 0;; ++widening) {
      m.problem.free = m.free;
      calibration::CalibrationOptions o;
      o.parallel = options_.parallel;
      o.cancel = options_.cancel;
      o.cache = &cache_;
      o.history = historyFile(name + (widening > 0 ? "-wider" + std::to_string(widening) : ""));
      if (earlier) o.prior = calibration::embedTrials(earlier->fit, earlier->problem, m.problem);
      // A fit of its own: the design around the start and a few steps; beside earlier trials,
      // the points along the new parameter and as many steps.
      m.problem.budget = (o.prior.empty() ? options_.candidatesPerEffect : options_.candidatesPerEffect - 1) * nc;
      const calibration::CalibrationResult c = calibration::calibrate(m.problem, o);
      r_.simulations += c.simulations;
      r_.resumed += c.resumed;
      r_.resumedSimulations += c.resumedSimulations;
      m.score.simulations += c.simulations;
      m.fit = c;
      log(name + ": objective " + std::to_string(c.objective) + " (" + std::to_string(c.simulations) + " simulations)");
      if (cancelled()) break;
      // An effect's parameter at the upper bound of its range: refitted over a wider one.
      bool widened = false;
      for (std::size_t q = options_.existing.size(); q < m.free.size(); ++q) {
        const auto& e = c.estimates[q];
        const Effect* effect = nullptr;
        for (const Effect* x : effects)
          if (x->parameter == m.free[q].name) effect = x;
        const double limit = effect ? physicalLimit(*effect, m.problem.start) : m.free[q].upper;
        const double span = m.free[q].upper - m.free[q].lower;
        if (e.atBound && e.value > m.free[q].upper - 1e-3 * span && m.free[q].upper < limit * (1.0 - 1e-9)) {
          m.free[q].upper = std::min(limit, 3.0 * m.free[q].upper);
          m.score.widened.push_back(m.free[q].name + " to " + std::to_string(m.free[q].upper) + " (limit: " +
                                    (effect ? effect->limitReason : std::string("the catalogue's")) + ")");
          widened = true;
        }
      }
      if (!widened) break;
      earlier = &m;  // the same model over a wider range: its trials stand
      log(name + ": a parameter ended at the upper bound of its range; refitted over a wider one");
    }
    m.score.effect = name;
    for (const Effect* e : effects) m.score.effects.push_back(e->name);
    m.score.estimates = m.fit.estimates;
    if (fillRatio != 1.0) {
      const double f = base_.conditions.empty() ? 0.0 : fillOf(problem_) * fillRatio;
      m.score.estimates.push_back({"fill", f, f * (1.0 - 1.96 * fillRatioSd_), f * (1.0 + 1.96 * fillRatioSd_),
                                   f * fillRatioSd_, fillOf(problem_), false});
    }
    m.score.objective = m.fit.objective;
    m.score.removed = r_.startObjective > 0 ? 1.0 - m.fit.objective / r_.startObjective : 0.0;
    m.score.parameters = m.parameters();
    m.score.warnings = m.fit.warnings;
    return m;
  }

  // The twin's fill over the config's that makes the bed's area the measured one, from the
  // model's simulated fills (the trial nearest its estimate) against the measured ones,
  // averaged over the drum conditions.
  double fillRatioFor(const Model& m) {
    std::vector<double> ratios;
    const calibration::Trial* t = nullptr;
    for (const auto& trial : m.fit.trials)
      if (trial.index == m.fit.bestTrial) t = &trial;
    if (!t) return 1.0;
    for (std::size_t c = 0; c < m.problem.conditions.size(); ++c) {
      const auto& obs = m.problem.conditions[c]->observations();
      for (std::size_t o = 0; o < obs.size(); ++o)
        if (obs[o].name == "fill" && std::isfinite(t->values[c][o]) && t->values[c][o] > 0)
          ratios.push_back(m.fillRatio * obs[o].measured / t->values[c][o]);
    }
    if (ratios.empty()) return 1.0;
    double mean = 0, var = 0;
    for (double x : ratios) mean += x;
    mean /= static_cast<double>(ratios.size());
    for (double x : ratios) var += (x - mean) * (x - mean);
    fillRatioSd_ = ratios.size() > 1 ? std::sqrt(var / static_cast<double>(ratios.size() - 1) / static_cast<double>(ratios.size())) / mean : 0.0;
    return mean;
  }

  // The analyses of a set under every condition of a problem, side by side: from the cache, else
  // simulated (a run taken from a history carries no analysis, so it is simulated again).
  std::vector<std::optional<drum::DrumAnalysis>> analysesOf(const CalibrationProblem& p, const params::ParameterSet& set) {
    return analysesOf(p, std::vector<params::ParameterSet>(p.conditions.size(), set));
  }
  // sets[c] under condition c.
  std::vector<std::optional<drum::DrumAnalysis>> analysesOf(const CalibrationProblem& p,
                                                            const std::vector<params::ParameterSet>& sets) {
    std::vector<std::optional<drum::DrumAnalysis>> out(p.conditions.size());
    std::mutex mutex;
    runTasks(p.conditions.size(), options_.parallel, [&](std::size_t c) {
      const auto& condition = *p.conditions[c];
      const std::string key = calibration::simulationKey(sets[c], condition);
      Simulated s;
      try {
        if (!cache_.find(key, s) || (!s.drum && condition.kind() == "drum")) {
          s = condition.simulate(sets[c], 1, options_.cancel);
          if (s.values.empty()) return;  // cancelled
          cache_.store(key, s);
          const std::lock_guard lock(mutex);
          ++r_.simulations;
        }
        out[c] = s.drum;
      } catch (const std::exception& e) {
        log(condition.label() + ": " + e.what());
      }
    });
    return out;
  }

  // Leave one condition out: the model's free parameters fitted to the others on the response
  // surfaces of its calibration, that set simulated under the condition left out.
  std::vector<std::optional<drum::DrumAnalysis>> heldOut(const Model& m) {
    const std::size_t nc = m.problem.conditions.size();
    std::vector<std::optional<drum::DrumAnalysis>> out(nc);
    if (nc < 2) return out;
    std::vector<params::ParameterSet> sets;
    for (std::size_t c = 0; c < nc; ++c) {
      CalibrationProblem others = m.problem;
      others.conditions.erase(others.conditions.begin() + static_cast<long>(c));
      if (!others.noise.empty()) others.noise.erase(others.noise.begin() + static_cast<long>(c));
      std::vector<calibration::Trial> trials;
      for (auto t : m.fit.trials) {
        if (t.failed) continue;
        t.values.erase(t.values.begin() + static_cast<long>(c));
        t.noise.erase(t.noise.begin() + static_cast<long>(c));
        t.objective = calibration::objectiveOf(others, t.values, t.noise, &t.parts);
        trials.push_back(std::move(t));
      }
      sets.push_back(calibration::candidateSet(m.problem, calibration::surfaceOptimum(others, trials)));
    }
    return analysesOf(m.problem, sets);
  }

  bool cached(const std::string& key, Simulated& s) const { return cache_.find(key, s); }

  static double fillOf(const CalibrationProblem& p) {
    for (const auto& c : p.conditions)
      if (c->kind() == "drum") return c->fill();
    return 0.0;
  }

 private:
  std::filesystem::path historyFile(const std::string& name) const {
    if (options_.historyDir.empty()) return {};
    std::filesystem::create_directories(options_.historyDir);
    return options_.historyDir / (name + ".jsonl");
  }

  const CalibrationProblem& base_;
  CalibrationProblem problem_;
  const DiagnosisOptions& options_;
  DiagnosisResult& r_;
  calibration::SimulationCache cache_;
  std::vector<Simulated> start_;
  double fillRatioSd_ = 0.0;
};

}  // namespace

DiagnosisResult diagnose(const CalibrationProblem& base, const DiagnosisOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (base.conditions.empty()) throw dem::ParameterError("diagnosis: no measured condition");
  DiagnosisResult r;
  r.alpha = options.rule.alpha;
  Diagnoser d(base, options, r);
  // The start set with the fixed values; the problem's free parameters are not the diagnosis'.
  CalibrationProblem startProblem = base;
  startProblem.free.clear();
  const params::ParameterSet start = calibration::candidateSet(startProblem, {});

  // 1-2. The starting model, its replicates and the noise model; its residual.
  if (!d.startAndNoise(start)) return r.cancelled = true, r;
  const CalibrationProblem& p = d.problem();
  {
    std::vector<std::vector<double>> values, noise;
    for (const auto& s : d.start()) values.push_back(s.values), noise.push_back(s.noise);
    r.startObjective = calibration::objectiveOf(p, values, noise, nullptr);
    std::size_t row = 0;
    for (std::size_t c = 0; c < p.conditions.size(); ++c) {
      const auto& obs = p.conditions[c]->observations();
      for (std::size_t o = 0; o < obs.size(); ++o) {
        if (obs[o].distance) continue;
        const double sd = r.noise.features[row++].total();
        r.residual.push_back({p.conditions[c]->label(), p.conditions[c]->speed(), obs[o].name, obs[o].measured,
                              d.start()[c].values[o], sd});
      }
      r.observations += static_cast<int>(obs.size());
    }
  }
  const int N = r.observations;
  d.log("starting model: objective " + std::to_string(r.startObjective) + " (" + std::to_string(N) +
        " observations; bed-to-bed scatter from " + std::to_string(r.noise.replicates) + " seeds, replicate check J/N " +
        std::to_string(r.noise.replicateRatio) + ")");

  // 3. The existing parameters recalibrated, then effects added by greedy forward selection.
  Model current = d.fit({}, start, 1.0);
  if (d.cancelled()) return r.cancelled = true, r;
  r.existing = current.score;
  const auto explains = [&](const Model& m) { return m.fit.objective <= options.rule.fitBand(N - m.parameters()); };
  std::vector<Model> tried;
  std::vector<const Effect*> library;
  for (const auto& e : effectLibrary())
    if (options.effects.empty() || std::find(options.effects.begin(), options.effects.end(), e.name) != options.effects.end())
      library.push_back(&e);
  bool hasDrum = false;
  for (const auto& c : p.conditions) hasDrum = hasDrum || c->kind() == "drum";
  while (!explains(current) && current.effects.size() < 2) {
    std::vector<Model> step;
    for (const Effect* e : library) {
      if (std::find(current.effects.begin(), current.effects.end(), e) != current.effects.end()) continue;
      if (e->fill && !hasDrum) continue;
      std::vector<const Effect*> effects = current.effects;
      effects.push_back(e);
      const double ratio = e->fill ? d.fillRatioFor(current) : current.fillRatio;
      step.push_back(d.fit(effects, current.fit.parameters, ratio, &current));
      if (d.cancelled()) return r.cancelled = true, r;
    }
    if (step.empty()) break;
    std::sort(step.begin(), step.end(), [](const Model& a, const Model& b) { return a.fit.objective < b.fit.objective; });
    SelectionStep s;
    s.from = current.score.effect;
    s.objective = current.fit.objective;
    s.threshold = options.rule.addThreshold(static_cast<int>(step.size()));
    s.best = step.front().score.effect;
    s.drop = current.fit.objective - step.front().fit.objective;
    s.added = s.drop > s.threshold;
    for (auto& m : step) m.score.drop = current.fit.objective - m.fit.objective;
    if (r.selection.empty()) r.noiseMargin = s.threshold;
    r.selection.push_back(s);
    d.log("selection: " + s.best + " lowers the objective by " + std::to_string(s.drop) + " (needed: " +
          std::to_string(s.threshold) + ")");
    const bool added = s.added;
    Model best = step.front();
    for (auto& m : step) tried.push_back(std::move(m));
    if (!added) break;
    current = std::move(best);
  }
  std::sort(tried.begin(), tried.end(), [](const Model& a, const Model& b) { return a.fit.objective < b.fit.objective; });
  for (const auto& m : tried) r.candidates.push_back(m.score);

  // 4. The verdict.
  r.noiseBand = options.rule.fitBand(N - current.parameters());
  const bool within = explains(current);
  char numbers[160];
  std::snprintf(numbers, sizeof numbers, "J = %.1f for %d observations, noise band %.1f", current.fit.objective, N,
                r.noiseBand);
  if (within && current.effects.empty()) {
    r.effect = "none";
    r.verdict = std::string("no missing effect: recalibrating the existing parameters explains the measurements within "
                            "their noise (") + numbers + ")";
  } else if (within) {
    r.effect = current.score.effect;
    std::string signatures;
    for (const Effect* e : current.effects) signatures += (signatures.empty() ? "" : "; ") + e->signature;
    r.verdict = std::string(current.effects.size() > 1 ? "missing effects: " : "missing effect: ") + r.effect + " (" +
                signatures + "; " + numbers + ")";
  } else {
    r.effect = "unexplained";
    const Model* partial = &current;
    if (current.effects.empty() && !tried.empty()) partial = &tried.front();
    r.bestPartial = partial->score.effect;
    std::snprintf(numbers, sizeof numbers, "J = %.1f for %d observations, noise band %.1f", partial->fit.objective, N,
                  options.rule.fitBand(N - partial->parameters()));
    r.verdict = "unexplained: the best model tried (" + r.bestPartial + ") leaves a residual above the noise (" + numbers +
                "): an effect outside the library, or a measurement the twin does not reproduce";
    if (partial != &current) current = *partial;
  }
  r.parameters = current.fit.parameters;

  // 5. The final model simulated; errors before, after and held out.
  r.before = d.analysesOf(p, start);
  r.after = d.analysesOf(current.problem, r.parameters);
  const auto held = options.heldOut ? d.heldOut(current) : std::vector<std::optional<drum::DrumAnalysis>>{};
  std::vector<double> before, after, heldOut;
  for (std::size_t c = 0; c < p.conditions.size(); ++c) {
    const auto* dc = dynamic_cast<const calibration::DrumCondition*>(p.conditions[c].get());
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
    const auto image = [&](const params::ParameterSet& set, const calibration::Condition& condition) {
      Simulated sim;
      return d.cached(calibration::simulationKey(set, condition), sim) && sim.detail.contains("image_difference_mm2")
                 ? sim.detail["image_difference_mm2"].get<double>()
                 : NAN;
    };
    e.imageBefore = image(start, *p.conditions[c]), e.imageAfter = image(r.parameters, *current.problem.conditions[c]);
    if (c < held.size() && held[c]) {
      const drum::DrumComparison h = drum::compareDrums(dc->measurement(), *held[c]);
      e.dxHeldOut = 100 * h.shiftR.x, e.dyHeldOut = 100 * h.shiftR.y;
    }
    r.perCondition.push_back(e);
    before.push_back(e.dxBefore), before.push_back(e.dyBefore);
    after.push_back(e.dxAfter), after.push_back(e.dyAfter);
    heldOut.push_back(e.dxHeldOut), heldOut.push_back(e.dyHeldOut);
  }
  r.errorBefore = rms(before) * std::sqrt(2.0);  // per condition: the length of the shift
  r.errorAfter = rms(after) * std::sqrt(2.0);
  r.errorHeldOut = rms(heldOut) * std::sqrt(2.0);
  r.cancelled = d.cancelled();
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

json toJson(const DiagnosisResult& r) {
  const auto score = [](const CandidateScore& s) {
    json est = json::object();
    for (const auto& e : s.estimates) est[e.name] = {{"value", e.value}, {"low", e.low}, {"high", e.high}};
    return json{{"effect", s.effect},   {"effects", s.effects}, {"parameters", est},
                {"objective", s.objective}, {"removed", s.removed}, {"drop", s.drop},
                {"fitted_parameters", s.parameters}, {"simulations", s.simulations},
                {"widened", s.widened}, {"warnings", s.warnings}};
  };
  const auto number = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
  json j;
  j["effect"] = r.effect;
  j["verdict"] = r.verdict;
  j["best_partial"] = r.bestPartial.empty() ? json(nullptr) : json(r.bestPartial);
  j["parameters"] = params::toJson(r.parameters);
  j["error_before"] = r.errorBefore;
  j["error_after"] = r.errorAfter;
  j["error_heldout"] = number(r.errorHeldOut);
  j["error_measure"] = "RMS over conditions of the time-averaged centroid shift, % of the drum radius";
  j["objective"] = {{"start", r.startObjective}, {"observations", r.observations}, {"noise_band", r.noiseBand},
                    {"noise_margin", r.noiseMargin}, {"existing", r.existing.objective}};
  j["decision_rule"] = "likelihood ratio under the noise model: an effect is added when it lowers J by more than the "
                       "chi-square(1) quantile at alpha/m (m effects tried); a model explains the measurements when J "
                       "lies below the chi-square(N - k) quantile at 1 - alpha";
  j["alpha"] = r.alpha;
  j["existing"] = score(r.existing);
  json cand = json::array();
  for (const auto& c : r.candidates) cand.push_back(score(c));
  j["candidates"] = cand;
  json chosen = nullptr, partial = nullptr;
  for (const auto& c : r.candidates) {
    if (c.effect == r.effect) chosen = score(c);
    if (c.effect == r.bestPartial) partial = score(c);
  }
  if (r.bestPartial == "existing") partial = score(r.existing);
  j["chosen"] = chosen;
  j["best_partial_fit"] = partial;
  json steps = json::array();
  for (const auto& s : r.selection)
    steps.push_back({{"from", s.from}, {"objective", s.objective}, {"threshold", s.threshold}, {"best", s.best},
                     {"drop", s.drop}, {"added", s.added}});
  j["selection"] = steps;
  json per = json::array();
  for (const auto& e : r.perCondition) {
    const bool held = std::isfinite(e.dxHeldOut);
    per.push_back({{"condition", e.label}, {"rpm", e.speed},
                   {"centroid_shift_percent_r", {{"before", {e.dxBefore, e.dyBefore}}, {"after", {e.dxAfter, e.dyAfter}},
                                                 {"heldout", held ? json{e.dxHeldOut, e.dyHeldOut} : json(nullptr)}}},
                   {"centroid_deviation_percent", {{"before", {e.deviationXBefore, e.deviationYBefore}},
                                                   {"after", {e.deviationXAfter, e.deviationYAfter}}}},
                   {"angle_difference_deg", {{"before", e.angleBefore}, {"after", e.angleAfter}}},
                   {"mismatch_fraction", {{"before", e.mismatchBefore}, {"after", e.mismatchAfter}}},
                   {"image_difference_mm2", {{"before", std::isfinite(e.imageBefore) ? json(e.imageBefore) : json(nullptr)},
                                             {"after", std::isfinite(e.imageAfter) ? json(e.imageAfter) : json(nullptr)}}},
                   {"error_after", std::hypot(e.dxAfter, e.dyAfter)},
                   {"error_heldout", held ? json(std::hypot(e.dxHeldOut, e.dyHeldOut)) : json(nullptr)}});
  }
  j["per_condition"] = per;
  json res = json::array();
  for (const auto& f : r.residual)
    res.push_back({{"condition", f.condition}, {"rpm", f.speed}, {"feature", f.name}, {"measured", f.measured},
                   {"simulated", f.simulated}, {"noise", f.noise}, {"z", f.z()}});
  j["residual"] = res;
  j["noise"] = r.noise.toJson();
  j["simulations"] = r.simulations;
  j["resumed_trials"] = r.resumed;
  j["resumed_simulations"] = r.resumedSimulations;
  j["wall_seconds"] = r.wallSeconds;
  j["cancelled"] = r.cancelled;
  return j;
}

}  // namespace powdertwin::diagnosis
