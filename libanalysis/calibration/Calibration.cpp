// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/Calibration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "libanalysis/calibration/CalibrationHistory.h"
#include "libanalysis/calibration/CandidateDesign.h"
#include "libanalysis/calibration/ResponseSurface.h"
#include "libanalysis/calibration/SurfaceMinimiser.h"
#include "libanalysis/params/ParameterNames.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libdem/core/Errors.h"

namespace powdertwin::calibration {

namespace {

// Runs candidates (unit coordinates) into the result's trials, taking those the history already
// holds, and counts what they cost.
class TrialRunner {
 public:
  TrialRunner(const CalibrationProblem& p, const CalibrationOptions& options, CalibrationResult& result)
      : p_(p), options_(options), result_(result), scale_{p.free}, history_(options.history, historyHeader(p)),
        parallel_(options.parallel > 0 ? options.parallel : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))) {
    history_.restore(journal_);
    journal_.append = [this](const std::string& key, const Simulated& s) { history_.appendSimulation(key, s); };
  }

  void evaluate(const std::vector<std::vector<double>>& us) {
    std::vector<std::vector<double>> todo;
    std::vector<std::size_t> where;
    std::vector<Trial> batch(us.size());
    for (std::size_t k = 0; k < us.size(); ++k) {
      const std::vector<double> x = scale_.toPhysical(us[k]);
      batch[k].index = static_cast<int>(result_.trials.size() + k);
      if (history_.take(batch[k].index, x, batch[k])) {
        ++result_.resumed;
      } else {
        todo.push_back(x);
        where.push_back(k);
      }
    }
    if (!todo.empty()) {
      int count = 0;
      auto fresh = simulateCandidates(p_, todo, parallel_, options_.cancel, options_.cache, &count,
                                      options_.history.empty() ? nullptr : &journal_);
      for (std::size_t k = 0; k < fresh.size(); ++k) {
        fresh[k].index = batch[where[k]].index;
        batch[where[k]] = std::move(fresh[k]);
      }
      result_.simulations += count;
    }
    for (auto& t : batch) {
      if (cancelled() && t.error == "cancelled") continue;  // not complete: not kept
      if (t.source == "simulated") history_.append(t);
      if (options_.onTrial) options_.onTrial(t);
      result_.trials.push_back(t);
    }
  }
  // Simulations spent: run now, or taken from the history (a shared cache's are free).
  int spent() const {
    return result_.simulations + result_.resumed * static_cast<int>(p_.conditions.size()) + journal_.taken.load();
  }
  int resumedSimulations() const { return journal_.taken.load(); }
  int parallel() const { return parallel_; }
  bool cancelled() const { return options_.cancel && options_.cancel->load(); }
  void log(const std::string& s) const {
    if (options_.log) options_.log(s);
  }
  const ParameterScale& scale() const { return scale_; }

 private:
  const CalibrationProblem& p_;
  const CalibrationOptions& options_;
  CalibrationResult& result_;
  ParameterScale scale_;
  CalibrationHistory history_;
  SimulationJournal journal_;
  int parallel_;
};

int successful(const std::vector<Trial>& trials) {
  int ok = 0;
  for (const auto& t : trials) ok += t.failed ? 0 : 1;
  return ok;
}

// The trust-region loop after the design: returns the last surface minimum it found.
std::vector<double> searchTrustRegion(const CalibrationProblem& p, TrialRunner& runner, CalibrationResult& result,
                                      const std::vector<double>& u0) {
  const std::size_t n = p.free.size();
  const int perCandidate = static_cast<int>(p.conditions.size());
  const ParameterScale& scale = runner.scale();
  // Centred on the best candidate simulated so far, first wide enough to hold the whole design.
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
  while (!runner.cancelled()) {
    if (successful(result.trials) < 2) break;
    const ResponseSurface surface = ResponseSurface::fit(p, result.trials, scale);
    double best = 0.0;
    centre = bestSoFar(best);
    std::vector<double> lo(n), hi(n);
    for (std::size_t k = 0; k < n; ++k) {
      lo[k] = std::max(0.0, centre[k] - radius);
      hi[k] = std::min(1.0, centre[k] + radius);
    }
    optimum = minimiseSurface(surface, p, lo, hi, centre);
    const double predicted = surface.objective(p, optimum);
    double step = 0.0;
    if (!previous.empty())
      for (std::size_t k = 0; k < n; ++k) step = std::max(step, std::fabs(optimum[k] - previous[k]));
    previous = optimum;
    quiet = !result.trials.empty() && step < 0.02 && result.trials.size() > n + 1 ? quiet + 1 : 0;
    const int left = (p.budget - runner.spent()) / perCandidate;
    if (left < 1 || quiet >= 2 || radius < 0.02) break;
    std::vector<std::vector<double>> simulated;
    for (const auto& t : result.trials) simulated.push_back(scale.toUnit(t.x));
    const int size = std::min(left, std::max(1, runner.parallel() / perCandidate));
    const auto batch = batchAround(optimum, radius, size, simulated);
    if (batch.empty()) {
      radius *= 0.5;
      continue;
    }
    const std::size_t first = result.trials.size();
    runner.evaluate(batch);
    if (result.trials.size() == first) break;
    // The surface is confirmed when the batch brings a better candidate (by more than a tenth
    // of a noise unit); else the region narrows around the best one.
    double improved = 1e300;
    for (std::size_t k = first; k < result.trials.size(); ++k)
      if (!result.trials[k].failed) improved = std::min(improved, result.trials[k].objective);
    const bool confirmed = improved < best - 0.1;
    radius = confirmed ? std::min(0.5, radius * 1.5) : radius * 0.5;
    runner.log("trials " + std::to_string(result.trials.size()) + ": best of the batch " + std::to_string(improved) +
               " (surface minimum " + std::to_string(predicted) + ", best before " + std::to_string(best) +
               "), trust radius " + std::to_string(radius));
  }
  return optimum;
}

// The estimate: the final surface's minimum over the whole box, or a simulated candidate that
// beats it; with its intervals and warnings. Returns the estimate in unit coordinates.
std::vector<double> estimate(const CalibrationProblem& p, const TrialRunner& runner, CalibrationResult& result,
                             const std::vector<double>& optimum) {
  const std::size_t n = p.free.size();
  const ParameterScale& scale = runner.scale();
  if (successful(result.trials) < 2) {
    result.estimates.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double v = params::getParameter(p.start, p.free[k].name);
      result.estimates[k] = {p.free[k].name, v, p.free[k].lower, p.free[k].upper, INFINITY, v, false};
    }
    result.warnings.push_back("too few successful simulations for a calibration");
    return optimum;
  }
  const ResponseSurface surface = ResponseSurface::fit(p, result.trials, scale);
  std::vector<double> uBest =
      minimiseSurface(surface, p, std::vector<double>(n, 0.0), std::vector<double>(n, 1.0), optimum);
  std::vector<double> r = surface.residuals(p, uBest);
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
    r = surface.residuals(p, uBest);
    result.objective = bestSimulated->objective;
    result.objectiveFrom = "trial";
    runner.log("the best simulated candidate (trial " + std::to_string(bestSimulated->index + 1) + ", objective " +
               std::to_string(bestSimulated->objective) + ") beats the surface's minimum: it is the estimate");
  }
  ParameterIntervals intervals = intervalsAt(surface, p, scale, uBest, result.objective);
  result.estimates = std::move(intervals.estimates);
  result.correlation = std::move(intervals.correlation);
  result.warnings.insert(result.warnings.end(), intervals.warnings.begin(), intervals.warnings.end());
  // Parts at the optimum: the simulated candidate's, or the surface's.
  result.parts.clear();
  if (result.objectiveFrom == "trial") {
    result.parts = bestSimulated->parts;
  } else {
    std::size_t i = 0;
    for (const auto& c : p.conditions)
      for (const auto& o : c->observations()) result.parts[o.group] += r[i] * r[i], ++i;
  }
  return uBest;
}

}  // namespace

CalibrationResult calibrate(const CalibrationProblem& p, const CalibrationOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (p.free.empty()) throw dem::ParameterError("calibration: no free parameter");
  if (p.conditions.empty()) throw dem::ParameterError("calibration: no measured condition");
  const std::size_t n = p.free.size();
  const int perCandidate = static_cast<int>(p.conditions.size());
  CalibrationResult result;
  TrialRunner runner(p, options, result);
  const ParameterScale& scale = runner.scale();

  // The start set's values (clipped into the bounds) and 2n axial points around them.
  std::vector<double> u0(n);
  for (std::size_t k = 0; k < n; ++k)
    u0[k] = std::clamp((params::getParameter(p.start, p.free[k].name) - p.free[k].lower) /
                           (p.free[k].upper - p.free[k].lower), 0.0, 1.0);
  std::vector<std::vector<double>> design;
  std::vector<double> centre = u0;
  if (options.prior.empty()) {
    design = startDesign(u0, p.budget, perCandidate);
  } else {
    // The earlier trials first; the design along the parameters they did not vary, around the best.
    for (Trial t : options.prior) {
      t.index = static_cast<int>(result.trials.size());
      t.objective = objectiveOf(p, t.values, t.noise, &t.parts);
      t.source = "prior";
      result.trials.push_back(std::move(t));
    }
    const Trial* best = &result.trials.front();
    for (const auto& t : result.trials)
      if (t.objective < best->objective) best = &t;
    centre = scale.toUnit(best->x);
    std::vector<bool> varied(n, false);
    for (const auto& t : result.trials)
      for (std::size_t k = 0; k < n; ++k) varied[k] = varied[k] || std::fabs(t.x[k] - result.trials.front().x[k]) > 1e-12;
    design = priorDesign(centre, varied, p.budget, perCandidate);
  }
  runner.log("design: " + std::to_string(design.size()) + " candidates x " + std::to_string(perCandidate) + " conditions" +
             (options.prior.empty() ? "" : " beside " + std::to_string(options.prior.size()) + " earlier trials"));
  runner.evaluate(design);
  if (!result.trials.empty() && !result.trials.front().failed) result.startObjective = result.trials.front().objective;

  const std::vector<double> optimum = searchTrustRegion(p, runner, result, centre);
  result.cancelled = runner.cancelled();
  const std::vector<double> uBest = estimate(p, runner, result, optimum);

  int failed = 0;
  for (const auto& t : result.trials) failed += t.failed ? 1 : 0;
  if (failed > 0) result.warnings.push_back(std::to_string(failed) + " candidate(s) could not be simulated (see the trial table)");
  std::vector<double> xBest(n);
  for (std::size_t k = 0; k < n; ++k) xBest[k] = result.estimates[k].value;
  result.parameters = candidateSet(p, xBest);
  double nearest = 1e300;
  for (const auto& t : result.trials) {
    if (t.failed) continue;
    double d = 0;
    const auto u = scale.toUnit(t.x);
    for (std::size_t k = 0; k < n; ++k) d += (u[k] - uBest[k]) * (u[k] - uBest[k]);
    if (d < nearest) nearest = d, result.bestTrial = t.index;
  }
  result.resumedSimulations = runner.resumedSimulations();
  result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

std::vector<Trial> embedTrials(const CalibrationResult& result, const CalibrationProblem& earlier,
                               const CalibrationProblem& now) {
  std::vector<Trial> out;
  if (earlier.conditions.size() != now.conditions.size()) return out;
  for (std::size_t c = 0; c < now.conditions.size(); ++c)
    if (simulationKey(now.start, *now.conditions[c]) != simulationKey(now.start, *earlier.conditions[c]) ||
        now.conditions[c]->simulationSetup() != earlier.conditions[c]->simulationSetup())
      return out;
  for (const auto& t : result.trials) {
    if (t.failed) continue;
    const params::ParameterSet set = candidateSet(earlier, t.x);
    std::vector<double> x(now.free.size());
    for (std::size_t k = 0; k < now.free.size(); ++k) x[k] = params::getParameter(set, now.free[k].name);
    // Only a set `now` reaches with these values exactly (what it does not free must agree).
    if (params::toJson(candidateSet(now, x)).dump() != params::toJson(set).dump()) continue;
    Trial e = t;
    e.x = x;
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace powdertwin::calibration
