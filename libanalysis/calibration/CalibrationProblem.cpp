// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/CalibrationProblem.h"

#include <stdexcept>

#include "libanalysis/common/WorkerPool.h"
#include "libanalysis/params/ParameterNames.h"

namespace powdertwin::calibration {

params::ParameterSet candidateSet(const CalibrationProblem& p, const std::vector<double>& x) {
  if (x.size() != p.free.size())
    throw std::invalid_argument("calibration: a candidate of " + std::to_string(x.size()) + " values for " +
                                std::to_string(p.free.size()) + " free parameters");
  std::vector<std::pair<std::string, double>> values = p.fixed;
  for (std::size_t k = 0; k < p.free.size(); ++k) values.emplace_back(p.free[k].name, x[k]);
  return withTies(params::withParameters(p.start, values), p.ties);
}

std::vector<std::shared_ptr<const Condition>> conditionsOf(const CalibrationConfig& config) {
  std::vector<std::shared_ptr<const Condition>> out;
  // One store of beds for every speed; the settled bed gets the cores the waiting simulations leave.
  const auto beds = std::make_shared<DrumBeds>(config.bedFolder, workerCount(config.parallel, config.videos.size()));
  for (const auto& v : config.videos)
    out.push_back(std::make_shared<DrumCondition>(v.file, v.rpm, config.drum, config.backend, config.reuseBedSeconds, beds));
  for (const auto& e : config.exports) out.push_back(std::make_shared<ShearCondition>(e, config.shearCell, config.backend));
  return out;
}

CalibrationProblem problemOf(const CalibrationConfig& config) {
  CalibrationProblem p;
  p.start = config.start;
  p.conditions = conditionsOf(config);
  p.free = config.free;
  p.fixed = config.fixed;
  p.ties = config.ties;
  p.weights = config.weights;
  p.budget = config.budget;
  return p;
}

}  // namespace powdertwin::calibration
