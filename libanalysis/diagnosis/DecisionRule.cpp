// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/diagnosis/DecisionRule.h"

#include <algorithm>

#include <gsl/gsl_cdf.h>

namespace powdertwin::diagnosis {

double DecisionRule::addThreshold(int m) const { return gsl_cdf_chisq_Qinv(alpha / std::max(1, m), 1.0); }

double DecisionRule::fitBand(int dof) const { return gsl_cdf_chisq_Qinv(alpha, static_cast<double>(std::max(1, dof))); }

}  // namespace powdertwin::diagnosis
