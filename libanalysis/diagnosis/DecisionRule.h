// SPDX-License-Identifier: Apache-2.0
#pragma once
// The diagnosis' decision rule, a likelihood-ratio test under the noise model (NoiseModel): with
// Gaussian residuals of known covariance, -2 log L = J + const, so the drop in J from adding an
// effect's parameter to a model nested in it is chi-square with one degree of freedom when the
// effect is absent (half chi-square-0, half chi-square-1 at a parameter's bound, which the
// one-degree quantile covers). Greedy forward selection: at each step every effect not yet in
// the model is fitted jointly with the model's parameters, and the best is added when its drop
// exceeds the (1 - alpha/m) quantile of chi-square-1, m the effects tried at that step
// (Bonferroni: the chance of adding an absent effect stays below alpha). A model explains the
// measurements when its J lies below the (1 - alpha) quantile of chi-square with N - k degrees
// of freedom (N observations, k fitted parameters); the selection stops there, and a best model
// still above it is "unexplained".
namespace powdertwin::diagnosis {

struct DecisionRule {
  double alpha = 0.01;
  // The drop in J an added effect must exceed, with m effects tried at the step.
  double addThreshold(int m) const;
  // The largest J within the noise for dof degrees of freedom.
  double fitBand(int dof) const;
};

}  // namespace powdertwin::diagnosis
