// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/YieldLocus.h"

#include <gsl/gsl_fit.h>

#include <stdexcept>
#include <string>

namespace powdertwin::shear {

YieldLocus fitYieldLocus(const std::vector<StressPoint>& points) {
  if (points.size() < 2)
    throw std::invalid_argument("a yield locus needs at least two shear points, got " + std::to_string(points.size()));
  std::vector<double> x, y;
  for (const auto& p : points) {
    x.push_back(p.sigma);
    y.push_back(p.tau);
  }
  double lo = x[0], hi = x[0];
  for (double v : x) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(hi - lo > 1e-9 * std::max(1.0, std::abs(hi))))
    throw std::invalid_argument("the shear points all have the same normal stress: no yield locus can be fitted");

  double c0 = 0, c1 = 0, cov00 = 0, cov01 = 0, cov11 = 0, sumsq = 0;
  gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  YieldLocus locus;
  locus.intercept = c0;
  locus.slope = c1;
  locus.pointCount = points.size();
  if (points.size() > 2) {
    locus.interceptError = std::sqrt(cov00);
    locus.slopeError = std::sqrt(cov11);
    locus.covariance = cov01;
  }
  double mean = 0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  double total = 0;
  for (double v : y) total += (v - mean) * (v - mean);
  locus.rSquared = total > 0 ? 1.0 - sumsq / total : 1.0;
  if (!(locus.slope > 0))
    throw std::domain_error("the yield locus does not rise with normal stress (slope " + std::to_string(locus.slope) +
                            "): the peaks do not describe incipient flow");
  return locus;
}

YieldLocus fitYieldLocus(const ShearPoints& points) {
  std::vector<StressPoint> peaks;
  for (const auto& p : points.points) peaks.push_back({p.sigma, p.tauPeak});
  return fitYieldLocus(peaks);
}

YieldLocus fitSteadyShearLocus(const ShearPoints& points) {
  std::vector<StressPoint> steady;
  for (const auto& p : points.points) {
    if (!p.hasSteady) throw std::invalid_argument("a shear point has no steady value after its peak");
    steady.push_back({p.sigma, p.tauSteady});
  }
  return fitYieldLocus(steady);
}

}  // namespace powdertwin::shear
