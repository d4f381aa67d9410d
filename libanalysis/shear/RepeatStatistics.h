// SPDX-License-Identifier: Apache-2.0
#pragma once
// Mean ± standard deviation over repeated measurements (the paper's Table 1 gives the
// simple, i.e. sample, standard deviation with n − 1).
#include <cmath>
#include <cstddef>
#include <vector>

namespace powdertwin::shear {

struct MeanStd {
  double mean = NAN;
  double std = NAN;  // sample standard deviation; NaN for a single value
  std::size_t count = 0;
};

// Non-finite values (e.g. ffc of a locus without cohesion) are left out and not counted.
MeanStd meanStd(const std::vector<double>& values);

}  // namespace powdertwin::shear
