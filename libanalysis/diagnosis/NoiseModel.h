// SPDX-License-Identifier: Apache-2.0
#pragma once
// The diagnosis' noise model: what a residual of the right model looks like. Per observation
// the residual's variance is
//   noise_measured^2 + noise_simulated^2   (the time averages' own, from block means of each run)
//   + 2 bed^2                              (the measurement's bed and the twin's each differ from
//                                           the mean bed: pouring is random)
//   + discrepancy^2                        (twin against the engine or instrument, ModelDiscrepancy)
// bed^2 from seed replicates of the starting model: the variance of a feature's time average over
// the replicates less the runs' own noise, pooled over the conditions of one kind (a drum feature
// over the speeds; a shear point relative to its value). The features of one drum condition are
// correlated (a bed that sits higher has its centroid and its fill move together): the time-noise
// part carries the correlation of the measured per-frame series; bed and discrepancy parts are
// taken independent. Under the model J = sum r^2 of the whitened residuals is chi-square with N
// degrees of freedom; the replicates check it (J of each replicate against the start run over N).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "libanalysis/calibration/CalibrationProblem.h"
#include "libanalysis/calibration/ObservationNoise.h"
#include "libanalysis/diagnosis/ModelDiscrepancy.h"

namespace powdertwin::diagnosis {

struct FeatureNoise {
  std::string condition, name;
  double measurement = 0.0, simulation = 0.0, bed = 0.0, discrepancy = 0.0;
  double total() const;  // sqrt(measurement^2 + simulation^2 + 2 bed^2 + discrepancy^2)
};

struct NoiseModel {
  std::vector<calibration::ConditionNoise> conditions;  // per condition of the problem
  std::vector<FeatureNoise> features;
  int replicates = 0;                  // runs of the starting model (the start's own seed included)
  double replicateRatio = 0.0;         // mean over replicates of J(replicate vs start run) / N
  int replicateObservations = 0;       // N of that check
  std::string discrepancySource;
  nlohmann::json toJson() const;
};

// start[c]: the starting model under condition c (the config's seed); replicates[c]: under other
// seeds. Distances (bed mismatch, shear curve) keep their own scale.
NoiseModel estimateNoiseModel(const calibration::CalibrationProblem& p, const std::vector<calibration::Simulated>& start,
                              const std::vector<std::vector<calibration::Simulated>>& replicates,
                              const ModelDiscrepancy& discrepancy);

}  // namespace powdertwin::diagnosis
