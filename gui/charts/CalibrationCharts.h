// SPDX-License-Identifier: Apache-2.0
#pragma once
// Charts of a calibration: the objective of every trial in the order simulated, with the best
// so far (the convergence plot of the CLI's report and the desktop application's live view).
#include <vector>

class QChart;

namespace powdertwin::charts {

// objectives[k] of trial k (NaN for a trial that could not be simulated); log scale on y.
QChart* convergenceChart(const std::vector<double>& objectives);

}  // namespace powdertwin::charts
