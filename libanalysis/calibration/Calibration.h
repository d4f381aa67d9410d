// SPDX-License-Identifier: Apache-2.0
#pragma once
// Calibration: the free parameters that bring the twin's simulated observations closest to the
// measured ones, in few simulations, with an interval for each and a warning where the
// measurements cannot tell two of them apart.
//
// Objective: J = sum over conditions and observations of w_group r^2, r = (simulated - measured)
// / sqrt(noise_measured^2 + noise_simulated^2) (a distance such as the bed mismatch: r =
// simulated / noise); every noise is estimated from the data (DrumFeatures). J ~ number of
// observations means agreement within the noise.
//
// Method (derivative-free, bounded, batch-parallel): a design of 2n + 1 candidates around the
// start; then, repeatedly, a quadratic response surface per observation is fitted by least
// squares to every simulated candidate (QuadraticModel), its objective minimised within the
// bounds and a trust region (NLopt BOBYQA on the surface, which costs no simulation), and a batch
// of candidates simulated side by side: the surface's minimum and points around it that keep the
// surface well posed. The trust region grows when the minimum's simulation confirms the surface
// and shrinks when it does not. Common random numbers: every candidate fills its drum from the
// same placement seed, so differences between candidates are the parameters' doing, not the
// seed's.
//
// Uncertainty: the surface's Jacobian J_ij = d r_i / d x_j at the optimum gives the covariance
// (J^T J)^-1 (scaled by the reduced chi-square when the fit is worse than the noise); the 95 %
// interval is +-1.96 sd; a correlation above 0.9 between two parameters is an identifiability
// warning that names a measurement that would separate them.
#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "libanalysis/calibration/CalibrationConfig.h"
#include "libanalysis/calibration/Condition.h"

namespace powdertwin::calibration {

struct Trial {
  int index = 0;
  std::vector<double> x;                    // free parameters, physical units, config order
  std::vector<std::vector<double>> values;  // per condition, per observation
  std::vector<std::vector<double>> noise;
  double objective = 0.0;
  std::map<std::string, double> parts;      // per observation group
  double wallSeconds = 0.0;
  bool failed = false;                      // the twin refused or blew up (error says why)
  std::string error;
  std::string source = "simulated";         // or "history" when resumed
};

struct ParameterEstimate {
  std::string name;
  double value = 0.0, low = 0.0, high = 0.0, sd = 0.0;  // 95 % interval, within the parameter's range
  double start = 0.0;
  bool atBound = false;
};

struct CalibrationProblem {
  params::ParameterSet start;
  std::vector<std::shared_ptr<const Condition>> conditions;
  std::vector<FreeParameter> free;
  std::vector<std::pair<std::string, double>> fixed;
  std::vector<ParameterTie> ties;  // applied after the free values
  std::map<std::string, double> weights = defaultObjectiveWeights();
  int budget = 40;  // simulations (a candidate costs one per condition)
};

// Simulations already run, by parameter set and condition: calibrations of one diagnosis share
// them (every effect's calibration starts from the same start set). Thread-safe.
class SimulationCache {
 public:
  bool find(const std::string& key, Simulated& out) const;
  void store(const std::string& key, const Simulated& s);
  std::size_t size() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, Simulated> entries_;
};

struct CalibrationOptions {
  int parallel = 0;  // simulations at once (0: one per core)
  const std::atomic<bool>* cancel = nullptr;
  std::filesystem::path history;  // JSON lines, appended per trial; read back to resume
  std::function<void(const Trial&)> onTrial;
  std::function<void(const std::string&)> log;
  SimulationCache* cache = nullptr;  // shared simulations (not counted again)
};

struct CalibrationResult {
  params::ParameterSet parameters;          // the start with the calibrated values
  std::vector<ParameterEstimate> estimates;
  std::vector<std::vector<double>> correlation;
  std::vector<std::string> warnings;        // identifiability, bounds, failed trials
  std::vector<Trial> trials;
  int simulations = 0;                      // run now (trials from a history not counted)
  int resumed = 0;                          // trials taken from the history
  int resumedSimulations = 0;               // single simulations taken from it (of a batch cut short)
  double wallSeconds = 0.0;
  double objective = 0.0;                   // at the optimum: the surface's value, or the
                                            // simulated one of a candidate that beat it
  std::string objectiveFrom = "surface";    // "surface" or "trial"
  std::map<std::string, double> parts;
  double startObjective = 0.0;              // of the first (start) candidate
  int observations = 0;
  int bestTrial = -1;                       // simulated trial nearest the optimum
  bool cancelled = false;
};

// Objective of one candidate's simulated values (and the parts per group).
double objectiveOf(const CalibrationProblem& p, const std::vector<std::vector<double>>& values,
                   const std::vector<std::vector<double>>& noise, std::map<std::string, double>* parts);

CalibrationResult calibrate(const CalibrationProblem& problem, const CalibrationOptions& options = {});

// The parameter set of a candidate: the start, the fixed values, then the free ones, then the ties.
params::ParameterSet candidateSet(const CalibrationProblem& p, const std::vector<double>& x);

// The cache's key of a parameter set under a condition.
std::string simulationKey(const params::ParameterSet& set, const Condition& condition);

// The simulations a calibration's history kept one by one (so that a kill in the middle of a
// batch loses only the simulations still running): taken instead of simulating again, and
// counted as spent, unlike a shared cache's.
struct SimulationJournal {
  SimulationCache kept;
  std::function<void(const std::string& key, const Simulated& s)> append;  // called under a lock
  std::atomic<int> taken{0};
};

// Runs every candidate under every condition, `parallel` simulations at once, each on one
// thread; results in input order. Failures are recorded in the trial, not thrown.
std::vector<Trial> simulateCandidates(const CalibrationProblem& p, const std::vector<std::vector<double>>& xs,
                                      int parallel, const std::atomic<bool>* cancel, SimulationCache* cache = nullptr,
                                      int* simulated = nullptr, SimulationJournal* journal = nullptr);

// The conditions of a config: its drum videos (analysed now) and shear exports.
std::vector<std::shared_ptr<const Condition>> conditionsOf(const CalibrationConfig& config);
CalibrationProblem problemOf(const CalibrationConfig& config);

nlohmann::json toJson(const CalibrationResult& r, const CalibrationProblem& p);

}  // namespace powdertwin::calibration
