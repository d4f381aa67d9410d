// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/RepeatStatistics.h"

#include <gsl/gsl_statistics_double.h>

namespace powdertwin::shear {

MeanStd meanStd(const std::vector<double>& values) {
  std::vector<double> finite;
  for (double v : values)
    if (std::isfinite(v)) finite.push_back(v);
  MeanStd out;
  out.count = finite.size();
  if (finite.empty()) return out;
  out.mean = gsl_stats_mean(finite.data(), 1, finite.size());
  if (finite.size() > 1) out.std = gsl_stats_sd_m(finite.data(), 1, finite.size(), out.mean);
  return out;
}

}  // namespace powdertwin::shear
