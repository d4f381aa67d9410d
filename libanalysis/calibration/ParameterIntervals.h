// SPDX-License-Identifier: Apache-2.0
#pragma once
// The uncertainty of a calibration's estimate: at the optimum the response surface's Jacobian
// J_ij = d r_i / d x_j (central differences, physical units) gives the covariance (J^T J)^-1,
// scaled by the reduced chi-square J/(N - n) when the fit is worse than the noise; the 95 %
// interval is +-1.96 sd, clipped to the parameter's range. Warnings: a parameter without
// measurable effect, an interval over the whole range, an estimate at a bound, and a
// correlation above 0.9 between two parameters (with the measurement that would separate them,
// from their signatures).
#include <string>
#include <vector>

#include "libanalysis/calibration/ResponseSurface.h"

namespace powdertwin::calibration {

struct ParameterEstimate {
  std::string name;
  double value = 0.0, low = 0.0, high = 0.0, sd = 0.0;  // 95 % interval, within the parameter's range
  double start = 0.0;
  bool atBound = false;
};

struct ParameterIntervals {
  std::vector<ParameterEstimate> estimates;
  std::vector<std::vector<double>> correlation;
  std::vector<std::string> warnings;
};

// At uBest (unit coordinates), with the objective there (the surface's or a simulated one).
ParameterIntervals intervalsAt(const ResponseSurface& surface, const CalibrationProblem& p, const ParameterScale& scale,
                               const std::vector<double>& uBest, double objective);

// In words: a measurement that would tell parameters a and b apart under the problem's conditions.
std::string separatingMeasurement(const std::string& a, const std::string& b, const CalibrationProblem& p);

}  // namespace powdertwin::calibration
