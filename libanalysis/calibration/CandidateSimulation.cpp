// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/CandidateSimulation.h"

#include <mutex>

#include "libanalysis/calibration/Objective.h"
#include "libanalysis/common/WorkerPool.h"

namespace powdertwin::calibration {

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
  std::atomic<int> ran{0};
  std::mutex mutex;
  const auto task = [&](std::size_t t) {
    const std::size_t k = t / nc, c = t % nc;
    if (trials[k].failed || (cancel && cancel->load())) return;
    try {
      Simulated s;
      const std::string key = cache || journal ? simulationKey(sets[k], *p.conditions[c]) : "";
      if (cache && cache->find(key, s)) {
        // shared with another calibration: free
      } else if (journal && journal->kept.find(key, s)) {
        journal->taken.fetch_add(1);
      } else {
        s = p.conditions[c]->simulate(sets[k], 1, cancel);
        if (cancel && cancel->load()) return;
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
  };
  runTasks(xs.size() * nc, parallel, task);
  if (simulated) *simulated = ran.load();
  for (auto& tr : trials) {
    if (tr.failed) continue;
    for (std::size_t c = 0; c < nc; ++c)
      if (tr.values[c].size() != p.conditions[c]->observations().size()) tr.failed = true, tr.error = "cancelled";
    if (!tr.failed) tr.objective = objectiveOf(p, tr.values, tr.noise, &tr.parts);
  }
  return trials;
}

}  // namespace powdertwin::calibration
