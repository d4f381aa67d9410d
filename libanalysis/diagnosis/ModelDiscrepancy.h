// SPDX-License-Identifier: Apache-2.0
#pragma once
// The discrepancy between the twin and the engine or instrument that made the data: what
// remains of the residual on a control (data made with the very model the twin starts from)
// beyond the measurement's noise and the beds' scatter. It enters the noise model as a further
// standard deviation per feature, added in quadrature (NoiseModel), and so the objective, the
// decision rule and every interval (the covariance of ParameterIntervals is taken under it).
#include <map>
#include <string>

namespace powdertwin::diagnosis {

struct ModelDiscrepancy {
  // Per observation name: an absolute standard deviation for drum features (R, deg, fill
  // fraction, Hz), a relative one (fraction of the measured value) for shear points.
  std::map<std::string, double> sd;
  std::string source;  // where the figures come from

  double of(const std::string& name) const {
    const auto it = sd.find(name);
    return it == sd.end() ? 0.0 : it->second;
  }
  // Estimated from the bundled LIGGGHTS-made controls of the plain model (data/drum lab-c and
  // lab-c-s49979693, rendered by the recipes' own renderer): tools/bench/discrepancy_bench.sh
  // prints the table again.
  static ModelDiscrepancy bundled();
  static ModelDiscrepancy none() { return {{}, "none"}; }
};

}  // namespace powdertwin::diagnosis
