// SPDX-License-Identifier: Apache-2.0
#pragma once
// Noise an objective adds to what the data and each run estimate themselves (a diagnosis'
// noise model, diagnosis/NoiseModel): per condition and observation a further standard
// deviation, added in quadrature (the twin's own bed-to-bed scatter, the model discrepancy),
// and the correlation between the observations of one condition. With it the residuals of a
// condition are d_o = (simulated - measured) / s_o, s_o^2 = noise_measured^2 + noise_simulated^2
// + extra_o^2, whitened by the correlation R (r = L^-1 d, R = L L^T), so that J = sum r^2 is a
// chi-square of as many degrees of freedom as observations when the noise model holds.
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

namespace powdertwin::calibration {

class ConditionNoise {
 public:
  ConditionNoise() = default;
  // extra: per observation, >= 0. correlation: empty (independent) or observations x
  // observations, symmetric positive definite (a distance observation's row and column are
  // those of the identity).
  ConditionNoise(std::vector<double> extra, Eigen::MatrixXd correlation);

  const std::vector<double>& extra() const { return extra_; }
  const Eigen::MatrixXd& correlation() const { return correlation_; }
  // r = L^-1 d in place (nothing without a correlation).
  void whiten(std::vector<double>& d) const;
  nlohmann::json toJson() const;

 private:
  std::vector<double> extra_;
  Eigen::MatrixXd correlation_;
  Eigen::MatrixXd lower_;  // Cholesky factor of the correlation
};

}  // namespace powdertwin::calibration
