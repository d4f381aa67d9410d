// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/ShearCurveFeatures.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace powdertwin::shear {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Peak of the running mean of five samples over [first, first + n), and the mean of the last
// fifth: their ratio.
double peakOverEnd(const std::vector<double>& tau, std::size_t first, std::size_t n) {
  if (n < 10 || first + n > tau.size()) return kNaN;
  double peak = -std::numeric_limits<double>::infinity();
  for (std::size_t k = first; k + 5 <= first + n; ++k) {
    double m = 0.0;
    for (std::size_t j = k; j < k + 5; ++j) m += tau[j];
    peak = std::max(peak, m / 5.0);
  }
  const std::size_t tail = std::max<std::size_t>(2, n / 5);
  double end = 0.0;
  for (std::size_t k = first + n - tail; k < first + n; ++k) end += tau[k];
  end /= static_cast<double>(tail);
  return end > 0.0 ? peak / end : kNaN;
}

CurveFeatures featuresOf(const ShearCurveComparison& c, const std::vector<double>& tau) {
  CurveFeatures f{kNaN, kNaN};
  double ratios = 0.0;
  int shears = 0;
  for (const PhaseAgreement& p : c.phases) {
    const double r = peakOverEnd(tau, p.first, p.samples);
    if (!std::isfinite(r)) continue;
    if (p.phase == ShearPhase::PreShear && !std::isfinite(f.preshearOvershoot)) f.preshearOvershoot = r - 1.0;
    if (p.phase == ShearPhase::ShearToFailure) ratios += r, ++shears;
  }
  if (shears > 0) f.peakSteadyRatio = ratios / shears;
  return f;
}

}  // namespace

CurveFeaturePair curveFeatures(const ShearCurveComparison& comparison) {
  return {featuresOf(comparison, comparison.tauMeasured), featuresOf(comparison, comparison.tauSimulated)};
}

}  // namespace powdertwin::shear
