// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/QuadraticModel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace powdertwin::calibration {

int QuadraticModel::termsFor(int n, int points) {
  const int linear = 1 + n;
  const int squares = linear + n;
  const int full = squares + n * (n - 1) / 2;
  // One point more than terms, so the fit also sees its own scatter.
  if (points >= full + 1) return full;
  if (points >= squares) return squares;
  return std::min(points, linear);
}

std::vector<double> QuadraticModel::basis(const std::vector<double>& u) const {
  std::vector<double> b{1.0};
  for (int i = 0; i < n_; ++i) b.push_back(u[static_cast<std::size_t>(i)]);
  const int t = static_cast<int>(coefficients_.size() == 0 ? 0 : coefficients_.size());
  if (t == 0 || t > 1 + n_) {
    for (int i = 0; i < n_; ++i) b.push_back(u[static_cast<std::size_t>(i)] * u[static_cast<std::size_t>(i)]);
    for (int i = 0; i < n_; ++i)
      for (int j = i + 1; j < n_; ++j) b.push_back(u[static_cast<std::size_t>(i)] * u[static_cast<std::size_t>(j)]);
  }
  if (t > 0) b.resize(static_cast<std::size_t>(t));
  return b;
}

QuadraticModel QuadraticModel::fit(const std::vector<std::vector<double>>& points, const std::vector<double>& values,
                                   const std::vector<double>& weights) {
  if (points.empty()) throw std::invalid_argument("quadratic model: no points");
  QuadraticModel m;
  m.n_ = static_cast<int>(points.front().size());
  const int terms = termsFor(m.n_, static_cast<int>(points.size()));
  const auto rows = static_cast<Eigen::Index>(points.size());
  Eigen::MatrixXd A(rows, terms);
  Eigen::VectorXd y(rows);
  for (Eigen::Index k = 0; k < rows; ++k) {
    const std::vector<double> b = m.basis(points[static_cast<std::size_t>(k)]);
    const double w = std::sqrt(weights[static_cast<std::size_t>(k)]);
    for (int t = 0; t < terms; ++t) A(k, t) = w * b[static_cast<std::size_t>(t)];
    y(k) = w * values[static_cast<std::size_t>(k)];
  }
  // A rank-revealing solve: a degenerate design (points on a line in 2-D) leaves the
  // unidentified terms at zero instead of failing.
  m.coefficients_ = A.completeOrthogonalDecomposition().solve(y);
  if (rows > terms) {
    const Eigen::VectorXd r = A * m.coefficients_ - y;
    m.scatter_ = std::sqrt(r.squaredNorm() / static_cast<double>(rows - terms));
  }
  return m;
}

double QuadraticModel::value(const std::vector<double>& u) const {
  const std::vector<double> b = basis(u);
  double v = 0.0;
  for (std::size_t t = 0; t < b.size(); ++t) v += coefficients_(static_cast<Eigen::Index>(t)) * b[t];
  return v;
}

std::vector<double> QuadraticModel::gradient(const std::vector<double>& u) const {
  std::vector<double> g(static_cast<std::size_t>(n_), 0.0);
  const int t = terms();
  for (int i = 0; i < n_; ++i) g[static_cast<std::size_t>(i)] = coefficients_(1 + i);
  if (t > 1 + n_) {
    for (int i = 0; i < n_ && 1 + n_ + i < t; ++i)
      g[static_cast<std::size_t>(i)] += 2.0 * coefficients_(1 + n_ + i) * u[static_cast<std::size_t>(i)];
    int k = 1 + 2 * n_;
    for (int i = 0; i < n_; ++i)
      for (int j = i + 1; j < n_; ++j, ++k) {
        if (k >= t) break;
        g[static_cast<std::size_t>(i)] += coefficients_(k) * u[static_cast<std::size_t>(j)];
        g[static_cast<std::size_t>(j)] += coefficients_(k) * u[static_cast<std::size_t>(i)];
      }
  }
  return g;
}

}  // namespace powdertwin::calibration
