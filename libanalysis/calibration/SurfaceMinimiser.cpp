// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/SurfaceMinimiser.h"

#include <algorithm>
#include <exception>
#include <nlopt.hpp>
#include <stdexcept>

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

std::vector<double> surfaceOptimum(const CalibrationProblem& p, const std::vector<Trial>& trials) {
  const ParameterScale scale{p.free};
  const std::size_t n = p.free.size();
  const Trial* best = nullptr;
  int ok = 0;
  for (const auto& t : trials)
    if (!t.failed) {
      ++ok;
      if (!best || t.objective < best->objective) best = &t;
    }
  if (!best) throw std::invalid_argument("calibration: no successful trial to fit a surface to");
  if (ok < 2) return best->x;
  const ResponseSurface surface = ResponseSurface::fit(p, trials, scale);
  const std::vector<double> u =
      minimiseSurface(surface, p, std::vector<double>(n, 0.0), std::vector<double>(n, 1.0), scale.toUnit(best->x));
  // A simulated trial better than the surface's promise stands, as in calibrate.
  return surface.objective(p, u) <= best->objective ? scale.toPhysical(u) : best->x;
}

}  // namespace powdertwin::calibration
