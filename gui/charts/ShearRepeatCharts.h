// SPDX-License-Identifier: Apache-2.0
#pragma once
// Charts across several shear tests: the flow function (σc over σ1) and the static and dynamic
// friction coefficients over normal stress, each point the mean over repeats with ± one
// standard deviation as error bars (the paper's Figure 4 and Table 1). Inputs come straight from
// summarizeRepeats(), the call `powdertwin shear analyze` makes. The caller owns the chart.
#include <vector>

#include "libanalysis/shear/ShearEvaluation.h"

class QChart;

namespace powdertwin::charts {

// σc over σ1 [kPa] per sample, with Jenike's class boundaries ffc = 1, 2, 4, 10 as guides.
QChart* flowFunctionChart(const std::vector<shear::RepeatSummary>& repeats);

// μs (filled) and μd (open) over the pre-shear normal stress [kPa] per sample.
QChart* frictionCoefficientChart(const std::vector<shear::RepeatSummary>& repeats);

}  // namespace powdertwin::charts
