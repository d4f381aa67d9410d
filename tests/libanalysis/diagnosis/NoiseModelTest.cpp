// SPDX-License-Identifier: Apache-2.0
// The diagnosis' noise model and decision rule on figures worked out by hand: the bed-to-bed
// scatter from replicates (their variance less the runs' own noise, pooled over the conditions of
// one kind), the discrepancy added in quadrature, the objective they make, and the rule's
// thresholds against tabled chi-square quantiles.
#include <gtest/gtest.h>

#include <cmath>

#include "libanalysis/calibration/Objective.h"
#include "libanalysis/diagnosis/DecisionRule.h"
#include "libanalysis/diagnosis/NoiseModel.h"
#include "libanalysis/params/ParameterNames.h"

using namespace powdertwin;
using calibration::Observation;
using calibration::Simulated;

namespace {

// A condition that is only its observations (the noise model reads nothing else of it).
class FixedCondition : public calibration::Condition {
 public:
  FixedCondition(std::string kind, std::vector<Observation> obs) : kind_(std::move(kind)), obs_(std::move(obs)) {}
  std::string label() const override { return kind_ + "-condition"; }
  std::string kind() const override { return kind_; }
  const std::vector<Observation>& observations() const override { return obs_; }
  nlohmann::json simulationSetup() const override { return {}; }
  Simulated simulate(const params::ParameterSet&, int, const std::atomic<bool>*) const override { return {}; }

 private:
  std::string kind_;
  std::vector<Observation> obs_;
};

Simulated run(std::vector<double> values, std::vector<double> noise) {
  Simulated s;
  s.values = std::move(values);
  s.noise = std::move(noise);
  return s;
}

}  // namespace

TEST(NoiseModel, BedScatterIsTheReplicatesVarianceLessTheirOwnNoisePooledOverConditions) {
  // Two drum conditions with a centroid (value) and a mismatch (distance, keeps its own scale).
  const std::vector<Observation> obs{{"centroid_y_r", "centroid", 0.25, 0.004, false},
                                     {"mismatch", "mismatch", 0.0, 0.01, true}};
  calibration::CalibrationProblem p;
  p.start = params::plainModel();
  p.conditions = {std::make_shared<FixedCondition>("drum", obs), std::make_shared<FixedCondition>("drum", obs)};
  // Condition 0: runs 0.26, 0.28, 0.24 (variance 4e-4), each with its own noise 0.005 (2.5e-5);
  // condition 1: 0.20 three times (variance 0, less 2.5e-5). Pooled: (3.75e-4 - 2.5e-5) / 2.
  const std::vector<Simulated> start{run({0.26, 0.02}, {0.005, 0.0}), run({0.20, 0.01}, {0.005, 0.0})};
  const std::vector<std::vector<Simulated>> replicates{{run({0.28, 0.02}, {0.005, 0.0}), run({0.24, 0.02}, {0.005, 0.0})},
                                                       {run({0.20, 0.01}, {0.005, 0.0}), run({0.20, 0.01}, {0.005, 0.0})}};
  diagnosis::ModelDiscrepancy discrepancy{{{"centroid_y_r", 0.003}}, "test"};
  const diagnosis::NoiseModel m = diagnosis::estimateNoiseModel(p, start, replicates, discrepancy);
  const double bed = std::sqrt((4e-4 - 2.5e-5 - 2.5e-5) / 2.0);
  EXPECT_EQ(m.replicates, 3);
  ASSERT_EQ(m.features.size(), 2u);  // the mismatch has no row: a distance
  for (const auto& f : m.features) {
    EXPECT_NEAR(f.bed, bed, 1e-12);
    EXPECT_DOUBLE_EQ(f.discrepancy, 0.003);
    EXPECT_NEAR(f.total(), std::sqrt(0.004 * 0.004 + 0.005 * 0.005 + 2 * bed * bed + 0.003 * 0.003), 1e-12);
  }
  // The objective of the start runs under the model: each centroid residual over its total noise;
  // the mismatch over its own scale.
  p.noise = m.conditions;
  const double s0 = m.features[0].total(), s1 = m.features[1].total();
  const double J = calibration::objectiveOf(p, {start[0].values, start[1].values}, {start[0].noise, start[1].noise}, nullptr);
  EXPECT_NEAR(J, std::pow(0.01 / s0, 2) + std::pow(0.02 / 0.01, 2) + std::pow(0.05 / s1, 2) + 1.0, 1e-9);
  // The replicate check: each replicate against the start run over own noises and 2 bed^2.
  const double d2 = 2 * 0.005 * 0.005 + 2 * bed * bed;
  const double first = (0.02 * 0.02 / d2 + 0.0) / 2.0, second = (0.02 * 0.02 / d2 + 0.0) / 2.0;
  EXPECT_NEAR(m.replicateRatio, (first + second) / 2.0, 1e-9);
  EXPECT_EQ(m.replicateObservations, 2);
}

TEST(NoiseModel, ShearPointsScatterRelativeToTheirValue) {
  // Two shear tests, tau_pre 1000 and 2000 Pa, replicates off by the same 5 %: one relative
  // scatter for both, in Pa the larger for the larger stress.
  const auto shear = [](double tau) {
    return std::make_shared<FixedCondition>("shear", std::vector<Observation>{{"tau_pre", "shear", tau, 0.0, false}});
  };
  calibration::CalibrationProblem p;
  p.start = params::plainModel();
  p.conditions = {shear(1000.0), shear(2000.0)};
  const std::vector<Simulated> start{run({1000.0}, {0.0}), run({2000.0}, {0.0})};
  const std::vector<std::vector<Simulated>> replicates{{run({1050.0}, {0.0}), run({950.0}, {0.0})},
                                                       {run({2100.0}, {0.0}), run({1900.0}, {0.0})}};
  const diagnosis::NoiseModel m = diagnosis::estimateNoiseModel(p, start, replicates, diagnosis::ModelDiscrepancy::none());
  ASSERT_EQ(m.features.size(), 2u);
  EXPECT_NEAR(m.features[0].bed, 50.0, 1e-9);   // variance (50^2 + 50^2) / 2 of 1000 Pa
  EXPECT_NEAR(m.features[1].bed, 100.0, 1e-9);  // the same 5 % of 2000 Pa
}

TEST(DecisionRule, ThresholdsAreTheTabledChiSquareQuantiles) {
  const diagnosis::DecisionRule rule;  // alpha 0.01
  EXPECT_NEAR(rule.addThreshold(1), 6.635, 1e-3);   // chi-square(1) at 0.99
  EXPECT_NEAR(rule.addThreshold(5), 9.550, 1e-3);   // at 1 - 0.01/5 (Bonferroni over five effects)
  EXPECT_NEAR(rule.fitBand(17), 33.409, 1e-3);      // chi-square(17) at 0.99
  EXPECT_NEAR(rule.fitBand(18), 34.805, 1e-3);
  const diagnosis::DecisionRule loose{0.05};
  EXPECT_NEAR(loose.addThreshold(1), 3.841, 1e-3);
  EXPECT_NEAR(loose.fitBand(10), 18.307, 1e-3);
}
