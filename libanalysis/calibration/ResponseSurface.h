// SPDX-License-Identifier: Apache-2.0
#pragma once
// The surrogate of calibration: one least-squares quadratic surface (QuadraticModel) per
// condition and observation, fitted to every successful trial in unit coordinates, and the
// normalised residuals and objective it predicts anywhere in the box at no simulation's cost.
#include <vector>

#include "libanalysis/calibration/CandidateSimulation.h"
#include "libanalysis/calibration/ParameterScale.h"
#include "libanalysis/calibration/QuadraticModel.h"

namespace powdertwin::calibration {

class ResponseSurface {
 public:
  // A value the twin could not measure is fitted as ten noise units off; a distance is fitted
  // squared (|d| is V-shaped at its minimum, d^2 a parabola).
  static ResponseSurface fit(const CalibrationProblem& p, const std::vector<Trial>& trials, const ParameterScale& scale);

  // Normalised residuals (weights folded in) at u, in condition and observation order.
  std::vector<double> residuals(const CalibrationProblem& p, const std::vector<double>& u) const;
  double objective(const CalibrationProblem& p, const std::vector<double>& u) const;

 private:
  std::vector<std::vector<QuadraticModel>> models_;
  std::vector<std::vector<double>> simNoise_;  // mean simulated noise per observation
};

}  // namespace powdertwin::calibration
