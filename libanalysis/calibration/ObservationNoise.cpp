// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/ObservationNoise.h"

#include <stdexcept>

namespace powdertwin::calibration {

ConditionNoise::ConditionNoise(std::vector<double> extra, Eigen::MatrixXd correlation)
    : extra_(std::move(extra)), correlation_(std::move(correlation)) {
  if (correlation_.size() == 0) return;
  const auto n = static_cast<Eigen::Index>(extra_.size());
  if (correlation_.rows() != n || correlation_.cols() != n)
    throw std::invalid_argument("noise model: a correlation of the wrong size for the condition's observations");
  const Eigen::LLT<Eigen::MatrixXd> llt(correlation_);
  if (llt.info() != Eigen::Success) throw std::invalid_argument("noise model: the correlation is not positive definite");
  lower_ = llt.matrixL();
}

void ConditionNoise::whiten(std::vector<double>& d) const {
  if (lower_.size() == 0) return;
  Eigen::Map<Eigen::VectorXd> v(d.data(), static_cast<Eigen::Index>(d.size()));
  lower_.triangularView<Eigen::Lower>().solveInPlace(v);
}

nlohmann::json ConditionNoise::toJson() const {
  nlohmann::json corr = nlohmann::json::array();
  for (Eigen::Index i = 0; i < correlation_.rows(); ++i) {
    std::vector<double> row(static_cast<std::size_t>(correlation_.cols()));
    for (Eigen::Index j = 0; j < correlation_.cols(); ++j) row[static_cast<std::size_t>(j)] = correlation_(i, j);
    corr.push_back(row);
  }
  return {{"extra", extra_}, {"correlation", corr}};
}

}  // namespace powdertwin::calibration
