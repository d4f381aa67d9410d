// SPDX-License-Identifier: Apache-2.0
#pragma once
// The objective of calibration: J = sum over conditions and observations of w_group r^2, with
// r = (simulated - measured) / sqrt(noise_measured^2 + noise_simulated^2), or for a distance
// such as the bed mismatch r = simulated / noise; every noise is estimated from the data
// (DrumFeatures, ShearCondition). J about the number of observations means agreement within the
// noise. A value the twin could not measure (NaN: no bed, no surface) counts as ten noise units.
#include <map>
#include <string>
#include <vector>

#include "libanalysis/calibration/CalibrationProblem.h"

namespace powdertwin::calibration {

// A group's weight in the objective (1 for a group the weights do not name).
double groupWeight(const std::map<std::string, double>& weights, const std::string& group);

// The normalised residuals of condition c (weights folded in; with the problem's noise model,
// its extra noise added and the condition's residuals whitened): what the objective squares and
// sums. values: simulated, a distance's own value; simNoise: the run's own noise (empty: none).
std::vector<double> conditionResiduals(const CalibrationProblem& p, std::size_t c, const std::vector<double>& values,
                                       const std::vector<double>& simNoise);

// Objective of one candidate's simulated values per condition and observation, with the
// simulation's own noise (empty: none); the parts per group when asked for.
double objectiveOf(const CalibrationProblem& p, const std::vector<std::vector<double>>& values,
                   const std::vector<std::vector<double>>& noise, std::map<std::string, double>* parts);

}  // namespace powdertwin::calibration
