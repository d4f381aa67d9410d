// SPDX-License-Identifier: Apache-2.0
#pragma once
// The response surface of calibration: a polynomial of at most second degree in the free
// parameters (scaled to [0, 1]), fitted by weighted least squares to the simulated values. DEM
// outputs are noisy (a granular flow is chaotic, so two nearby parameter sets differ by more
// than their difference explains); a least-squares surface averages that noise out where an
// interpolating one would chase it. Terms grow with the points available: constant and linear
// terms first, then the squares, then the cross products.
#include <vector>

#include <Eigen/Dense>

namespace powdertwin::calibration {

class QuadraticModel {
 public:
  // points[k] (dimension n), values[k], weights[k] > 0. At least n + 1 points.
  static QuadraticModel fit(const std::vector<std::vector<double>>& points, const std::vector<double>& values,
                            const std::vector<double>& weights);
  // The number of terms a fit to `points` of dimension n uses.
  static int termsFor(int n, int points);

  double value(const std::vector<double>& u) const;
  std::vector<double> gradient(const std::vector<double>& u) const;
  // Root-mean-square residual of the fit (an estimate of the values' noise when the points
  // outnumber the terms; 0 otherwise).
  double residualScatter() const { return scatter_; }
  int terms() const { return static_cast<int>(coefficients_.size()); }

 private:
  int n_ = 0;
  Eigen::VectorXd coefficients_;
  double scatter_ = 0.0;
  std::vector<double> basis(const std::vector<double>& u) const;
};

}  // namespace powdertwin::calibration
