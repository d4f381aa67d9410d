// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/Calibration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <mutex>
#include <nlopt.hpp>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "libanalysis/calibration/QuadraticModel.h"
#include "libanalysis/params/ParameterNames.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libdem/core/Errors.h"
#include "libdem/io/AtomicFile.h"

namespace powdertwin::calibration {

using nlohmann::json;

params::ParameterSet candidateSet(const CalibrationProblem& p, const std::vector<double>& x) {
  if (x.size() != p.free.size())
    throw std::invalid_argument("calibration: a candidate of " + std::to_string(x.size()) + " values for " +
                                std::to_string(p.free.size()) + " free parameters");
  std::vector<std::pair<std::string, double>> values = p.fixed;
  for (std::size_t k = 0; k < p.free.size(); ++k) values.emplace_back(p.free[k].name, x[k]);
  return withTies(params::withParameters(p.start, values), p.ties);
}

double objectiveOf(const CalibrationProblem& p, const std::vector<std::vector<double>>& values,
                   const std::vector<std::vector<double>>& noise, std::map<std::string, double>* parts) {
  double total = 0.0;
  if (parts) parts->clear();
  for (std::size_t c = 0; c < p.conditions.size(); ++c) {
    const auto& obs = p.conditions[c]->observations();
    for (std::size_t o = 0; o < obs.size(); ++o) {
      const double v = values[c][o];
      const auto w = p.weights.find(obs[o].group);
      const double weight = w == p.weights.end() ? 1.0 : w->second;
      double r2;
      if (!std::isfinite(v)) {
        r2 = 100.0;  // nothing to measure (no bed, no surface): as bad as ten noise units
      } else if (obs[o].distance) {
        r2 = (v / obs[o].noise) * (v / obs[o].noise);
      } else {
        const double sim = noise.empty() ? 0.0 : noise[c][o];
        const double s2 = obs[o].noise * obs[o].noise + sim * sim;
        r2 = (v - obs[o].measured) * (v - obs[o].measured) / s2;
      }
      total += weight * r2;
      if (parts) (*parts)[obs[o].group] += weight * r2;
    }
  }
  return total;
}

std::string simulationKey(const params::ParameterSet& set, const Condition& condition) {
  return params::toJson(set).dump() + "\n" + condition.label();
}

bool SimulationCache::find(const std::string& key, Simulated& out) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = entries_.find(key);
  if (it == entries_.end()) return false;
  out = it->second;
  return true;
}

void SimulationCache::store(const std::string& key, const Simulated& s) {
  const std::lock_guard<std::mutex> lock(mutex_);
  entries_[key] = s;
}

std::size_t SimulationCache::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return entries_.size();
}

std::vector<Trial> simulateCandidates(const CalibrationProblem& p, const std::vector<std::vector<double>>& xs,
                                      int parallel, const std::atomic<bool>* cancel, SimulationCache* cache,
                                      int* simulated, SimulationJournal* journal) {
  const std::size_t nc = p.conditions.size();
  std::vector<Trial> trials(xs.size());
  for (std::size_t k = 0; k < xs.size(); ++k) {
    trials[k].x = xs[k];
    trials[k].values.assign(nc, {});
    trials[k].noise.assign(nc, {});
  }
  std::vector<params::ParameterSet> sets;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    try {
      sets.push_back(candidateSet(p, xs[k]));
      params::validate(sets.back());
    } catch (const std::exception& e) {
      trials[k].failed = true;
      trials[k].error = e.what();
    }
  }
  std::atomic<std::size_t> next{0};
  std::atomic<int> ran{0};
  std::mutex mutex;
  const std::size_t tasks = xs.size() * nc;
  const auto work = [&] {
    for (std::size_t t; (t = next.fetch_add(1)) < tasks;) {
      const std::size_t k = t / nc, c = t % nc;
      if (trials[k].failed || (cancel && cancel->load())) continue;
      try {
        Simulated s;
        const std::string key = cache || journal ? simulationKey(sets[k], *p.conditions[c]) : "";
        if (cache && cache->find(key, s)) {
          // shared with another calibration: free
        } else if (journal && journal->kept.find(key, s)) {
          journal->taken.fetch_add(1);
        } else {
          s = p.conditions[c]->simulate(sets[k], 1, cancel);
          if (cancel && cancel->load()) continue;
          if (cache) cache->store(key, s);
          if (journal && journal->append) {
            const std::lock_guard<std::mutex> lock(mutex);
            journal->append(key, s);
          }
          ran.fetch_add(1);
        }
        const std::lock_guard<std::mutex> lock(mutex);
        trials[k].values[c] = std::move(s.values);
        trials[k].noise[c] = std::move(s.noise);
        trials[k].wallSeconds += s.wallSeconds;
      } catch (const std::exception& e) {
        const std::lock_guard<std::mutex> lock(mutex);
        trials[k].failed = true;
        trials[k].error = p.conditions[c]->label() + ": " + e.what();
      }
    }
  };
  const int workers = std::max(1, std::min<int>(parallel, static_cast<int>(tasks)));
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (simulated) *simulated = ran.load();
  for (auto& tr : trials) {
    if (tr.failed) continue;
    for (std::size_t c = 0; c < nc; ++c)
      if (tr.values[c].size() != p.conditions[c]->observations().size()) tr.failed = true, tr.error = "cancelled";
    if (!tr.failed) tr.objective = objectiveOf(p, tr.values, tr.noise, &tr.parts);
  }
  return trials;
}

namespace {

struct Scale {
  std::vector<FreeParameter> free;
  std::vector<double> toUnit(const std::vector<double>& x) const {
    std::vector<double> u(x.size());
    for (std::size_t k = 0; k < x.size(); ++k) u[k] = (x[k] - free[k].lower) / (free[k].upper - free[k].lower);
    return u;
  }
  std::vector<double> toPhysical(const std::vector<double>& u) const {
    std::vector<double> x(u.size());
    for (std::size_t k = 0; k < u.size(); ++k)
      x[k] = free[k].lower + std::clamp(u[k], 0.0, 1.0) * (free[k].upper - free[k].lower);
    return x;
  }
};

// One response surface per (condition, observation), over the successful trials.
struct Surfaces {
  std::vector<std::vector<QuadraticModel>> models;
  std::vector<std::vector<double>> simNoise;  // mean simulated noise per observation

  static Surfaces fit(const CalibrationProblem& p, const std::vector<Trial>& trials, const Scale& scale) {
    Surfaces s;
    std::vector<std::vector<double>> us;
    std::vector<const Trial*> ok;
    for (const auto& t : trials)
      if (!t.failed) {
        ok.push_back(&t);
        us.push_back(scale.toUnit(t.x));
      }
    const std::vector<double> weights(ok.size(), 1.0);
    for (std::size_t c = 0; c < p.conditions.size(); ++c) {
      const auto& obs = p.conditions[c]->observations();
      s.models.emplace_back();
      s.simNoise.emplace_back();
      for (std::size_t o = 0; o < obs.size(); ++o) {
        std::vector<double> y;
        double noise = 0.0;
        for (const Trial* t : ok) {
          double v = t->values[c][o];
          if (!std::isfinite(v)) v = obs[o].distance ? 10.0 * obs[o].noise : obs[o].measured + 10.0 * obs[o].noise;
          // A distance is fitted squared: |d| is V-shaped at its minimum, d^2 a parabola.
          y.push_back(obs[o].distance ? v * v : v);
          noise += t->noise.empty() || t->noise[c].size() <= o ? 0.0 : t->noise[c][o];
        }
        s.models.back().push_back(QuadraticModel::fit(us, y, weights));
        s.simNoise.back().push_back(ok.empty() ? 0.0 : noise / static_cast<double>(ok.size()));
      }
    }
    return s;
  }

  // Normalised residuals (weights folded in) at u.
  std::vector<double> residuals(const CalibrationProblem& p, const std::vector<double>& u) const {
    std::vector<double> r;
    for (std::size_t c = 0; c < p.conditions.size(); ++c) {
      const auto& obs = p.conditions[c]->observations();
      for (std::size_t o = 0; o < obs.size(); ++o) {
        const auto w = p.weights.find(obs[o].group);
        const double sw = std::sqrt(w == p.weights.end() ? 1.0 : w->second);
        const double v = models[c][o].value(u);
        if (obs[o].distance) {
          r.push_back(sw * std::sqrt(std::max(0.0, v)) / obs[o].noise);
        } else {
          const double s = std::sqrt(obs[o].noise * obs[o].noise + simNoise[c][o] * simNoise[c][o]);
          r.push_back(sw * (v - obs[o].measured) / s);
        }
      }
    }
    return r;
  }
  double objective(const CalibrationProblem& p, const std::vector<double>& u) const {
    double j = 0.0;
    for (double r : residuals(p, u)) j += r * r;
    return j;
  }
};

// The surface's minimum within [lo, hi] (unit coordinates): a coarse scan, then Nelder-Mead.
std::vector<double> minimise(const Surfaces& s, const CalibrationProblem& p, std::vector<double> lo,
                             std::vector<double> hi, const std::vector<double>& from) {
  const std::size_t n = lo.size();
  std::vector<double> best = from;
  for (std::size_t k = 0; k < n; ++k) best[k] = std::clamp(best[k], lo[k], hi[k]);
  double bestJ = s.objective(p, best);
  // Scan a grid of up to ~400 points.
  const int per = n == 1 ? 101 : n == 2 ? 21 : n == 3 ? 8 : 4;
  std::vector<int> idx(n, 0);
  for (;;) {
    std::vector<double> u(n);
    for (std::size_t k = 0; k < n; ++k) u[k] = lo[k] + (hi[k] - lo[k]) * idx[k] / (per - 1);
    const double j = s.objective(p, u);
    if (j < bestJ) bestJ = j, best = u;
    std::size_t k = 0;
    while (k < n && ++idx[k] == per) idx[k++] = 0;
    if (k == n) break;
  }
  nlopt::opt opt(nlopt::LN_NELDERMEAD, static_cast<unsigned>(n));
  for (std::size_t k = 0; k < n; ++k)
    if (hi[k] - lo[k] < 1e-12) hi[k] = lo[k] + 1e-12;
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  struct Data {
    const Surfaces* s;
    const CalibrationProblem* p;
  } data{&s, &p};
  opt.set_min_objective(
      [](const std::vector<double>& u, std::vector<double>&, void* d) {
        auto* dd = static_cast<Data*>(d);
        return dd->s->objective(*dd->p, u);
      },
      &data);
  opt.set_xtol_abs(1e-6);
  opt.set_maxeval(4000);
  try {
    double j = bestJ;
    std::vector<double> u = best;
    opt.optimize(u, j);
    if (j < bestJ) best = u;
  } catch (const std::exception&) {
    // Nelder-Mead's own stopping (roundoff) is no failure: the scan's best stands.
  }
  return best;
}

// A number the history wrote: NaN and infinities are not JSON and were written as null.
double storedNumber(const json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }
std::vector<double> storedNumbers(const json& j) {
  std::vector<double> v;
  for (const json& x : j) v.push_back(storedNumber(x));
  return v;
}

// Appended JSON lines: a header, then a line per simulation as it finishes and a line per trial
// once its batch is complete.
class History {
 public:
  History(const std::filesystem::path& file, const json& header) : file_(file) {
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
  // The stored trial with this index and these parameters, if any.
  // A line that parses but lacks a field (edited by hand) is simulated again.
  bool take(int index, const std::vector<double>& x, Trial& t) const {
    try {
      return takeStored(index, x, t);
    } catch (const json::exception&) {
      return false;
    }
  }
  bool takeStored(int index, const std::vector<double>& x, Trial& t) const {
    if (static_cast<std::size_t>(index) >= loaded_.size()) return false;
    const json& j = loaded_[static_cast<std::size_t>(index)];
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
  // The single simulations kept, into a journal (those a line cut short cannot give are skipped).
  void restore(SimulationJournal& journal) const {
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
  void appendSimulation(const std::string& key, const Simulated& s) {
    if (file_.empty()) return;
    const json j = {{"simulation", key}, {"values", s.values}, {"noise", s.noise}, {"wall_seconds", s.wallSeconds}};
    std::ofstream out(file_, std::ios::app);
    out << j.dump(-1, ' ', false, json::error_handler_t::replace) << "\n";
    out.flush();
  }
  void append(const Trial& t) {
    if (file_.empty()) return;
    json j = {{"index", t.index},     {"x", t.x},         {"values", t.values},
              {"noise", t.noise},     {"objective", t.objective}, {"parts", t.parts},
              {"wall_seconds", t.wallSeconds}, {"failed", t.failed}, {"error", t.error}};
    // NaN is not JSON: a value the twin could not measure is written as null and read back as NaN.
    std::ofstream out(file_, std::ios::app);
    out << j.dump(-1, ' ', false, json::error_handler_t::replace) << "\n";
    out.flush();
  }

 private:
  std::filesystem::path file_;
  std::vector<json> loaded_;      // trials, in index order
  std::vector<json> simulations_;  // single simulations
  bool matches_ = false;
};

struct Signature {
  const char* name;
  const char* speed;  // how its effect on the drum changes with speed
  const char* shear;  // what it does to a shear locus
};

const Signature kSignatures[] = {
    {"drag_alpha", "grows with the drum speed", "nothing"},
    {"rolling_friction", "shifts the angle at every speed and steepens the S-shape", "raises the locus' slope"},
    {"cohesion_energy_density", "raises the angle most at low speed and brings avalanches", "raises tau_c"},
    {"static_friction", "steepens the bed at every speed", "raises the locus' slope"},
    {"dynamic_friction", "steepens the flowing layer at every speed", "raises the steady shear stress"},
    {"wall_friction", "lets the bed slip on the shell at low values", "changes the shear cell's wall share"},
    {"end_wall_friction", "matters most in a short drum", "nothing"},
    {"restitution", "matters most when the bed cataracts (high speed)", "little"},
};

std::string separatingMeasurement(const std::string& a, const std::string& b, const CalibrationProblem& p) {
  const Signature* sa = nullptr;
  const Signature* sb = nullptr;
  for (const auto& s : kSignatures) {
    if (a == s.name) sa = &s;
    if (b == s.name) sb = &s;
  }
  std::set<double> speeds;
  bool shear = false;
  for (const auto& c : p.conditions) {
    if (c->kind() == "drum") speeds.insert(c->speed());
    if (c->kind() == "shear") shear = true;
  }
  std::string out;
  if (sa && sb && std::string(sa->speed) != sb->speed && speeds.size() < 3)
    out = "a drum video at another speed would separate them (" + a + " " + sa->speed + "; " + b + " " + sb->speed + ")";
  if (sa && sb && std::string(sa->shear) != sb->shear && !shear)
    out += std::string(out.empty() ? "" : "; ") + "a ring shear test would separate them (" + a + ": " + sa->shear +
           "; " + b + ": " + sb->shear + ")";
  if (out.empty()) out = "a measurement under a different condition is needed to separate them";
  return out;
}

json headerOf(const CalibrationProblem& p) {
  json conditions = json::array();
  for (const auto& c : p.conditions) conditions.push_back({{"label", c->label()}, {"setup", c->simulationSetup()}});
  json free = json::array();
  for (const auto& f : p.free) free.push_back({f.name, f.lower, f.upper});
  json header = {{"history", "powdertwin-calibration"}, {"version", 2}, {"start", params::toJson(p.start)},
                 {"fixed", p.fixed}, {"free", free}, {"conditions", conditions}, {"weights", p.weights},
                 {"budget", p.budget}};
  for (const auto& t : p.ties) header["ties"][t.target] = t.source;
  return header;
}

}  // namespace

CalibrationResult calibrate(const CalibrationProblem& p, const CalibrationOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (p.free.empty()) throw dem::ParameterError("calibration: no free parameter");
  if (p.conditions.empty()) throw dem::ParameterError("calibration: no measured condition");
  const std::size_t n = p.free.size();
  const int perCandidate = static_cast<int>(p.conditions.size());
  const int parallel = options.parallel > 0 ? options.parallel : std::max(1u, std::thread::hardware_concurrency());
  const Scale scale{p.free};
  History history(options.history, headerOf(p));
  SimulationJournal journal;
  history.restore(journal);
  journal.append = [&history](const std::string& key, const Simulated& s) { history.appendSimulation(key, s); };
  CalibrationResult result;
  const auto log = [&](const std::string& s) {
    if (options.log) options.log(s);
  };
  const auto cancelled = [&] { return options.cancel && options.cancel->load(); };

  // Runs candidates (unit coordinates), taking those the history already holds.
  const auto evaluate = [&](const std::vector<std::vector<double>>& us) {
    std::vector<std::vector<double>> todo;
    std::vector<std::size_t> where;
    std::vector<Trial> batch(us.size());
    for (std::size_t k = 0; k < us.size(); ++k) {
      const std::vector<double> x = scale.toPhysical(us[k]);
      batch[k].index = static_cast<int>(result.trials.size() + k);
      if (history.take(batch[k].index, x, batch[k])) {
        ++result.resumed;
      } else {
        todo.push_back(x);
        where.push_back(k);
      }
    }
    if (!todo.empty()) {
      int count = 0;
      auto fresh = simulateCandidates(p, todo, parallel, options.cancel, options.cache, &count,
                                      options.history.empty() ? nullptr : &journal);
      for (std::size_t k = 0; k < fresh.size(); ++k) {
        fresh[k].index = batch[where[k]].index;
        batch[where[k]] = std::move(fresh[k]);
      }
      result.simulations += count;
    }
    for (auto& t : batch) {
      if (cancelled() && t.error == "cancelled") continue;  // not complete: not kept
      if (t.source == "simulated") history.append(t);
      if (options.onTrial) options.onTrial(t);
      result.trials.push_back(t);
    }
  };
  // Simulations spent: run now, or taken from the history (a shared cache's are free).
  const auto spent = [&] { return result.simulations + result.resumed * perCandidate + journal.taken.load(); };

  // Start: the start set's values (clipped into the bounds) and 2n axial points around them.
  std::vector<double> u0(n);
  for (std::size_t k = 0; k < n; ++k)
    u0[k] = std::clamp((params::getParameter(p.start, p.free[k].name) - p.free[k].lower) /
                           (p.free[k].upper - p.free[k].lower), 0.0, 1.0);
  std::vector<std::vector<double>> design{u0};
  for (std::size_t k = 0; k < n; ++k)
    for (double step : {0.3, -0.3}) {
      std::vector<double> u = u0;
      u[k] += step;
      if (u[k] > 1.0) u[k] = u0[k] - 2.0 * std::fabs(step) > 0.0 ? u0[k] - 2.0 * std::fabs(step) : 0.0;
      if (u[k] < 0.0) u[k] = u0[k] + 2.0 * std::fabs(step) < 1.0 ? u0[k] + 2.0 * std::fabs(step) : 1.0;
      design.push_back(u);
    }
  // Keep distinct points only (a start at a bound folds two axial points together).
  std::vector<std::vector<double>> unique;
  for (const auto& u : design) {
    bool seen = false;
    for (const auto& v : unique) {
      double d = 0;
      for (std::size_t k = 0; k < n; ++k) d += (u[k] - v[k]) * (u[k] - v[k]);
      seen = seen || d < 1e-6;
    }
    if (!seen) unique.push_back(u);
  }
  while (static_cast<int>(unique.size()) * perCandidate > p.budget && unique.size() > n + 1) unique.pop_back();
  log("design: " + std::to_string(unique.size()) + " candidates x " + std::to_string(perCandidate) + " conditions");
  evaluate(unique);
  if (!result.trials.empty() && !result.trials.front().failed) result.startObjective = result.trials.front().objective;

  // The trust region: centred on the best candidate simulated so far, first wide enough to hold
  // the whole design.
  double radius = 0.5;
  std::vector<double> centre = u0, previous;
  const auto bestSoFar = [&](double& objective) {
    objective = 1e300;
    std::vector<double> u = centre;
    for (const auto& t : result.trials)
      if (!t.failed && t.objective < objective) objective = t.objective, u = scale.toUnit(t.x);
    return u;
  };
  std::vector<double> optimum = u0;
  int quiet = 0;
  while (!cancelled()) {
    int ok = 0;
    for (const auto& t : result.trials) ok += t.failed ? 0 : 1;
    if (ok < 2) break;
    const Surfaces surfaces = Surfaces::fit(p, result.trials, scale);
    double best = 0.0;
    centre = bestSoFar(best);
    std::vector<double> lo(n), hi(n);
    for (std::size_t k = 0; k < n; ++k) {
      lo[k] = std::max(0.0, centre[k] - radius);
      hi[k] = std::min(1.0, centre[k] + radius);
    }
    optimum = minimise(surfaces, p, lo, hi, centre);
    const double predicted = surfaces.objective(p, optimum);
    double step = 0.0;
    if (!previous.empty())
      for (std::size_t k = 0; k < n; ++k) step = std::max(step, std::fabs(optimum[k] - previous[k]));
    previous = optimum;
    quiet = !result.trials.empty() && step < 0.02 && result.trials.size() > n + 1 ? quiet + 1 : 0;
    const int left = (p.budget - spent()) / perCandidate;
    if (left < 1 || quiet >= 2 || radius < 0.02) break;
    // The batch: the surface's minimum, then points around it that keep the surface well posed.
    // Common random numbers make a candidate's simulation repeatable: a point already simulated
    // would only give the same numbers again, so none is proposed twice.
    const auto known = [&](const std::vector<double>& u, const std::vector<std::vector<double>>& more) {
      const auto near = [&](const std::vector<double>& v) {
        double d = 0;
        for (std::size_t k = 0; k < n; ++k) d = std::max(d, std::fabs(u[k] - v[k]));
        return d < 0.005;
      };
      for (const auto& t : result.trials)
        if (near(scale.toUnit(t.x))) return true;
      for (const auto& v : more)
        if (near(v)) return true;
      return false;
    };
    std::vector<std::vector<double>> batch;
    const bool minimumKnown = known(optimum, {});
    if (!minimumKnown) batch.push_back(optimum);
    const int size = std::min(left, std::max(1, parallel / perCandidate));
    for (int b = 0; static_cast<int>(batch.size()) < size && b < 4 * static_cast<int>(n); ++b) {
      std::vector<double> u = optimum;
      const std::size_t k = static_cast<std::size_t>(b) % n;
      const double sign = (b / static_cast<int>(n)) % 2 == 0 ? 1.0 : -1.0;
      const double reach = (b / static_cast<int>(2 * n)) == 0 ? 0.5 : 0.25;
      u[k] = std::clamp(u[k] + sign * reach * radius, 0.0, 1.0);
      if (!known(u, batch)) batch.push_back(u);
    }
    if (batch.empty()) {
      radius *= 0.5;
      continue;
    }
    const std::size_t first = result.trials.size();
    evaluate(batch);
    if (result.trials.size() == first) break;
    // The surface is confirmed when the batch brings a better candidate (by more than a tenth
    // of a noise unit); else the region narrows around the best one.
    double improved = 1e300;
    for (std::size_t k = first; k < result.trials.size(); ++k)
      if (!result.trials[k].failed) improved = std::min(improved, result.trials[k].objective);
    const bool confirmed = improved < best - 0.1;
    radius = confirmed ? std::min(0.5, radius * 1.5) : radius * 0.5;
    log("trials " + std::to_string(result.trials.size()) + ": best of the batch " + std::to_string(improved) +
        " (surface minimum " + std::to_string(predicted) + ", best before " + std::to_string(best) +
        "), trust radius " + std::to_string(radius));
  }
  result.cancelled = cancelled();

  // The estimate: the final surface's minimum over the whole box.
  int ok = 0;
  for (const auto& t : result.trials) ok += t.failed ? 0 : 1;
  std::vector<double> uBest = optimum;
  std::vector<ParameterEstimate> est(n);
  if (ok >= 2) {
    const Surfaces surfaces = Surfaces::fit(p, result.trials, scale);
    uBest = minimise(surfaces, p, std::vector<double>(n, 0.0), std::vector<double>(n, 1.0), optimum);
    std::vector<double> r = surfaces.residuals(p, uBest);
    result.objective = 0.0;
    for (double v : r) result.objective += v * v;
    result.observations = static_cast<int>(r.size());
    // A simulated candidate better than the surface's promise at its minimum is a measured fact
    // the surface missed (it averages over a region): the estimate is then that candidate, and
    // the objective its simulated one, so that a verdict on the noise band (diagnosis) and the
    // interval's inflation rest on what was simulated.
    const Trial* bestSimulated = nullptr;
    for (const auto& t : result.trials)
      if (!t.failed && std::isfinite(t.objective) && (!bestSimulated || t.objective < bestSimulated->objective))
        bestSimulated = &t;
    if (bestSimulated && bestSimulated->objective < result.objective) {
      uBest = scale.toUnit(bestSimulated->x);
      r = surfaces.residuals(p, uBest);
      result.objective = bestSimulated->objective;
      result.objectiveFrom = "trial";
      log("the best simulated candidate (trial " + std::to_string(bestSimulated->index + 1) + ", objective " +
          std::to_string(bestSimulated->objective) + ") beats the surface's minimum: it is the estimate");
    }
    // Jacobian of the residuals in physical units by central differences on the surface.
    const std::vector<double> xBest = scale.toPhysical(uBest);
    Eigen::MatrixXd J(static_cast<Eigen::Index>(r.size()), static_cast<Eigen::Index>(n));
    for (std::size_t k = 0; k < n; ++k) {
      const double h = 1e-4;
      std::vector<double> a = uBest, b = uBest;
      a[k] = std::max(0.0, uBest[k] - h);
      b[k] = std::min(1.0, uBest[k] + h);
      const auto ra = surfaces.residuals(p, a), rb = surfaces.residuals(p, b);
      const double dx = (b[k] - a[k]) * (p.free[k].upper - p.free[k].lower);
      for (std::size_t i = 0; i < r.size(); ++i) J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = (rb[i] - ra[i]) / dx;
    }
    const Eigen::MatrixXd F = J.transpose() * J;
    const int dof = static_cast<int>(r.size()) - static_cast<int>(n);
    const double inflate = dof > 0 ? std::max(1.0, result.objective / dof) : 1.0;
    const Eigen::MatrixXd C = F.completeOrthogonalDecomposition().pseudoInverse() * inflate;
    result.correlation.assign(n, std::vector<double>(n, 0.0));
    for (std::size_t k = 0; k < n; ++k) {
      const double sd = std::sqrt(std::max(0.0, C(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k))));
      est[k] = {p.free[k].name, xBest[k], xBest[k] - 1.96 * sd, xBest[k] + 1.96 * sd, sd,
                params::getParameter(p.start, p.free[k].name), uBest[k] < 1e-3 || uBest[k] > 1.0 - 1e-3};
      if (F(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k)) <= 0.0) {
        est[k].low = p.free[k].lower;
        est[k].high = p.free[k].upper;
        est[k].sd = INFINITY;
        result.warnings.push_back(p.free[k].name + " has no measurable effect on these measurements: it is not determined");
      }
      // The interval lies within the parameter's range (a friction is never negative); one that
      // spans the whole range says the measurements do not fix the parameter.
      if (std::isfinite(est[k].sd) && est[k].low <= p.free[k].lower && est[k].high >= p.free[k].upper)
        result.warnings.push_back(p.free[k].name + " is not determined by these measurements: its 95 % interval covers "
                                  "the whole range");
      est[k].low = std::max(est[k].low, p.free[k].lower);
      est[k].high = std::min(est[k].high, p.free[k].upper);
      if (est[k].atBound)
        result.warnings.push_back(p.free[k].name + " ended at a bound of its range (" + std::to_string(p.free[k].lower) +
                                  " .. " + std::to_string(p.free[k].upper) + "): widen the bounds or check the model");
    }
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = 0; b < n; ++b) {
        const double ca = C(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(a));
        const double cb = C(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(b));
        result.correlation[a][b] = ca > 0 && cb > 0 ? C(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) / std::sqrt(ca * cb) : 0.0;
      }
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b)
        if (std::fabs(result.correlation[a][b]) > 0.9) {
          char corr[16];
          std::snprintf(corr, sizeof corr, "%.2f", result.correlation[a][b]);
          result.warnings.push_back(p.free[a].name + " and " + p.free[b].name +
                                    " cannot be told apart by these measurements (correlation " + corr +
                                    "): raising one and " + (result.correlation[a][b] > 0 ? "raising" : "lowering") +
                                    " the other fits equally well; " + separatingMeasurement(p.free[a].name, p.free[b].name, p));
        }
    // Parts at the optimum: the simulated candidate's, or the surface's.
    result.parts.clear();
    if (result.objectiveFrom == "trial") {
      result.parts = bestSimulated->parts;
    } else {
      std::size_t i = 0;
      for (const auto& c : p.conditions)
        for (const auto& o : c->observations()) result.parts[o.group] += r[i] * r[i], ++i;
    }
  } else {
    for (std::size_t k = 0; k < n; ++k) {
      const double v = params::getParameter(p.start, p.free[k].name);
      est[k] = {p.free[k].name, v, p.free[k].lower, p.free[k].upper, INFINITY, v, false};
    }
    result.warnings.push_back("too few successful simulations for a calibration");
  }
  int failed = 0;
  for (const auto& t : result.trials) failed += t.failed ? 1 : 0;
  if (failed > 0) result.warnings.push_back(std::to_string(failed) + " candidate(s) could not be simulated (see the trial table)");
  result.estimates = est;
  std::vector<double> xBest(n);
  for (std::size_t k = 0; k < n; ++k) xBest[k] = est[k].value;
  result.parameters = candidateSet(p, xBest);
  double nearest = 1e300;
  for (const auto& t : result.trials) {
    if (t.failed) continue;
    double d = 0;
    const auto u = scale.toUnit(t.x);
    for (std::size_t k = 0; k < n; ++k) d += (u[k] - uBest[k]) * (u[k] - uBest[k]);
    if (d < nearest) nearest = d, result.bestTrial = t.index;
  }
  result.resumedSimulations = journal.taken.load();
  result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

json toJson(const CalibrationResult& r, const CalibrationProblem& p) {
  json j;
  j["parameters"] = params::toJson(r.parameters);
  j["simulations"] = r.simulations;
  j["resumed_trials"] = r.resumed;
  j["resumed_simulations"] = r.resumedSimulations;
  j["candidates"] = r.trials.size();
  j["wall_seconds"] = r.wallSeconds;
  j["objective"] = {{"value", r.objective}, {"parts", r.parts}, {"observations", r.observations},
                    {"start", r.startObjective}, {"from", r.objectiveFrom}};
  json unc = json::object();
  for (const auto& e : r.estimates)
    unc[e.name] = {{"value", e.value}, {"low", e.low}, {"high", e.high},
                   {"sd", std::isfinite(e.sd) ? json(e.sd) : json(nullptr)}, {"start", e.start}, {"at_bound", e.atBound}};
  j["uncertainty"] = unc;
  j["correlation"] = r.correlation;
  j["warnings"] = r.warnings;
  json trials = json::array();
  for (const auto& t : r.trials) {
    json x = json::object();
    for (std::size_t k = 0; k < p.free.size(); ++k) x[p.free[k].name] = t.x[k];
    trials.push_back({{"index", t.index}, {"parameters", x}, {"objective", t.failed ? json(nullptr) : json(t.objective)},
                      {"parts", t.parts}, {"wall_seconds", t.wallSeconds}, {"failed", t.failed}, {"error", t.error},
                      {"source", t.source}});
  }
  j["trials"] = trials;
  j["best_trial"] = r.bestTrial;
  j["cancelled"] = r.cancelled;
  json conditions = json::array();
  for (const auto& c : p.conditions) {
    json obs = json::array();
    for (const auto& o : c->observations()) obs.push_back({{"name", o.name}, {"measured", o.measured}, {"noise", o.noise}});
    conditions.push_back({{"label", c->label()}, {"kind", c->kind()}, {"observations", obs}});
  }
  j["conditions"] = conditions;
  return j;
}

std::vector<std::shared_ptr<const Condition>> conditionsOf(const CalibrationConfig& config) {
  std::vector<std::shared_ptr<const Condition>> out;
  for (const auto& v : config.videos)
    out.push_back(std::make_shared<DrumCondition>(v.file, v.rpm, config.drum, config.backend, config.reuseBedSeconds));
  for (const auto& e : config.exports) out.push_back(std::make_shared<ShearCondition>(e, config.shearCell, config.backend));
  return out;
}

CalibrationProblem problemOf(const CalibrationConfig& config) {
  CalibrationProblem p;
  p.start = config.start;
  p.conditions = conditionsOf(config);
  p.free = config.free;
  p.fixed = config.fixed;
  p.ties = config.ties;
  p.weights = config.weights;
  p.budget = config.budget;
  return p;
}

}  // namespace powdertwin::calibration
