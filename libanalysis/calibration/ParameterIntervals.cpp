// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/ParameterIntervals.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include <Eigen/Dense>

#include "libanalysis/calibration/ParameterSignatures.h"
#include "libanalysis/params/ParameterNames.h"

namespace powdertwin::calibration {

std::string separatingMeasurement(const std::string& a, const std::string& b, const CalibrationProblem& p) {
  const ParameterSignature* sa = signatureOf(a);
  const ParameterSignature* sb = signatureOf(b);
  std::set<double> speeds;
  bool shear = false;
  for (const auto& c : p.conditions) {
    if (c->kind() == "drum") speeds.insert(c->speed());
    if (c->kind() == "shear") shear = true;
  }
  std::string out;
  if (sa && sb && std::string(sa->speed) != sb->speed && speeds.size() < 3)
    out = "a drum video at another speed would separate them (" + a + " " + sa->speed + "; " + b + " " + sb->speed + ")";
  if (sa && sb && std::string(sa->shear) != sb->shear && !shear)
    out += std::string(out.empty() ? "" : "; ") + "a ring shear test would separate them (" + a + ": " + sa->shear +
           "; " + b + ": " + sb->shear + ")";
  if (out.empty()) out = "a measurement under a different condition is needed to separate them";
  return out;
}

ParameterIntervals intervalsAt(const ResponseSurface& surface, const CalibrationProblem& p, const ParameterScale& scale,
                               const std::vector<double>& uBest, double objective) {
  using Eigen::Index;
  const std::size_t n = p.free.size();
  const std::vector<double> r = surface.residuals(p, uBest);
  const std::vector<double> xBest = scale.toPhysical(uBest);
  // Jacobian of the residuals in physical units by central differences on the surface.
  Eigen::MatrixXd J(static_cast<Index>(r.size()), static_cast<Index>(n));
  for (std::size_t k = 0; k < n; ++k) {
    const double h = 1e-4;
    std::vector<double> a = uBest, b = uBest;
    a[k] = std::max(0.0, uBest[k] - h);
    b[k] = std::min(1.0, uBest[k] + h);
    const auto ra = surface.residuals(p, a), rb = surface.residuals(p, b);
    const double dx = (b[k] - a[k]) * (p.free[k].upper - p.free[k].lower);
    for (std::size_t i = 0; i < r.size(); ++i) J(static_cast<Index>(i), static_cast<Index>(k)) = (rb[i] - ra[i]) / dx;
  }
  const Eigen::MatrixXd F = J.transpose() * J;
  const int dof = static_cast<int>(r.size()) - static_cast<int>(n);
  const double inflate = dof > 0 ? std::max(1.0, objective / dof) : 1.0;
  const Eigen::MatrixXd C = F.completeOrthogonalDecomposition().pseudoInverse() * inflate;
  ParameterIntervals out;
  out.estimates.resize(n);
  out.correlation.assign(n, std::vector<double>(n, 0.0));
  for (std::size_t k = 0; k < n; ++k) {
    const Index i = static_cast<Index>(k);
    const double sd = std::sqrt(std::max(0.0, C(i, i)));
    ParameterEstimate& e = out.estimates[k];
    e = {p.free[k].name, xBest[k], xBest[k] - 1.96 * sd, xBest[k] + 1.96 * sd, sd,
         params::getParameter(p.start, p.free[k].name), uBest[k] < 1e-3 || uBest[k] > 1.0 - 1e-3};
    if (F(i, i) <= 0.0) {
      e.low = p.free[k].lower;
      e.high = p.free[k].upper;
      e.sd = INFINITY;
      out.warnings.push_back(p.free[k].name + " has no measurable effect on these measurements: it is not determined");
    }
    // The interval lies within the parameter's range (a friction is never negative); one that
    // spans the whole range says the measurements do not fix the parameter.
    if (std::isfinite(e.sd) && e.low <= p.free[k].lower && e.high >= p.free[k].upper)
      out.warnings.push_back(p.free[k].name + " is not determined by these measurements: its 95 % interval covers "
                             "the whole range");
    e.low = std::max(e.low, p.free[k].lower);
    e.high = std::min(e.high, p.free[k].upper);
    if (e.atBound)
      out.warnings.push_back(p.free[k].name + " ended at a bound of its range (" + std::to_string(p.free[k].lower) +
                             " .. " + std::to_string(p.free[k].upper) + "): widen the bounds or check the model");
  }
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) {
      const double ca = C(static_cast<Index>(a), static_cast<Index>(a));
      const double cb = C(static_cast<Index>(b), static_cast<Index>(b));
      out.correlation[a][b] = ca > 0 && cb > 0 ? C(static_cast<Index>(a), static_cast<Index>(b)) / std::sqrt(ca * cb) : 0.0;
    }
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      if (std::fabs(out.correlation[a][b]) > 0.9) {
        char corr[16];
        std::snprintf(corr, sizeof corr, "%.2f", out.correlation[a][b]);
        out.warnings.push_back(p.free[a].name + " and " + p.free[b].name +
                               " cannot be told apart by these measurements (correlation " + corr +
                               "): raising one and " + (out.correlation[a][b] > 0 ? "raising" : "lowering") +
                               " the other fits equally well; " + separatingMeasurement(p.free[a].name, p.free[b].name, p));
      }
  return out;
}

}  // namespace powdertwin::calibration
