// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/SurfaceMinimiser.h"

#include <algorithm>
#include <exception>
#include <nlopt.hpp>

namespace powdertwin::calibration {

std::vector<double> minimiseSurface(const ResponseSurface& s, const CalibrationProblem& p, std::vector<double> lo,
                                    std::vector<double> hi, const std::vector<double>& from) {
  const std::size_t n = lo.size();
  std::vector<double> best = from;
  for (std::size_t k = 0; k < n; ++k) best[k] = std::clamp(best[k], lo[k], hi[k]);
  double bestJ = s.objective(p, best);
  // Scan a grid of up to ~400 points.
  const int per = n == 1 ? 101 : n == 2 ? 21 : n == 3 ? 8 : 4;
  std::vector<int> idx(n, 0);
  for (;;) {
    std::vector<double> u(n);
    for (std::size_t k = 0; k < n; ++k) u[k] = lo[k] + (hi[k] - lo[k]) * idx[k] / (per - 1);
    const double j = s.objective(p, u);
    if (j < bestJ) bestJ = j, best = u;
    std::size_t k = 0;
    while (k < n && ++idx[k] == per) idx[k++] = 0;
    if (k == n) break;
  }
  nlopt::opt opt(nlopt::LN_NELDERMEAD, static_cast<unsigned>(n));
  for (std::size_t k = 0; k < n; ++k)
    if (hi[k] - lo[k] < 1e-12) hi[k] = lo[k] + 1e-12;
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  struct Data {
    const ResponseSurface* s;
    const CalibrationProblem* p;
  } data{&s, &p};
  opt.set_min_objective(
      [](const std::vector<double>& u, std::vector<double>&, void* d) {
        auto* dd = static_cast<Data*>(d);
        return dd->s->objective(*dd->p, u);
      },
      &data);
  opt.set_xtol_abs(1e-6);
  opt.set_maxeval(4000);
  try {
    double j = bestJ;
    std::vector<double> u = best;
    opt.optimize(u, j);
    if (j < bestJ) best = u;
  } catch (const std::exception&) {
    // Nelder-Mead's own stopping (roundoff) is no failure: the scan's best stands.
  }
  return best;
}

}  // namespace powdertwin::calibration
