// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a calibration is asked: the start set, the measured conditions, the free parameters with
// their bounds, the values fixed before it starts, the parameters tied to others, the
// objective's weights and the budget.
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "libanalysis/calibration/CalibrationConfig.h"
#include "libanalysis/calibration/Condition.h"
#include "libanalysis/calibration/ObservationNoise.h"

namespace powdertwin::calibration {

struct CalibrationProblem {
  params::ParameterSet start;
  std::vector<std::shared_ptr<const Condition>> conditions;
  std::vector<FreeParameter> free;
  std::vector<std::pair<std::string, double>> fixed;
  std::vector<ParameterTie> ties;  // applied after the free values
  std::map<std::string, double> weights = defaultObjectiveWeights();
  int budget = 40;  // simulations (a candidate costs one per condition)
  // The noise the objective adds to the data's own, per condition (empty: none; a diagnosis'
  // noise model, ObservationNoise).
  std::vector<ConditionNoise> noise;
};

// The parameter set of a candidate: the start, the fixed values, then the free ones, then the ties.
params::ParameterSet candidateSet(const CalibrationProblem& p, const std::vector<double>& x);

// The conditions of a config: its drum videos (analysed now) and shear exports.
std::vector<std::shared_ptr<const Condition>> conditionsOf(const CalibrationConfig& config);
CalibrationProblem problemOf(const CalibrationConfig& config);

}  // namespace powdertwin::calibration
