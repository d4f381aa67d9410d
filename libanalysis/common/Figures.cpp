// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/common/Figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace powdertwin {
namespace {

// The power of ten of the leading digit of x > 0 (log10 alone is off by one near the powers).
int leadingPlace(double x) {
  int p = static_cast<int>(std::floor(std::log10(x)));
  if (std::pow(10.0, p + 1) <= x) ++p;
  if (std::pow(10.0, p) > x) --p;
  return p;
}

bool usable(double step) { return std::isfinite(step) && step > 0.0; }

// x rounded to a multiple of 10^place, computed so that 0.1-steps do not pick up binary noise.
double roundedTo(double x, int place) {
  if (place >= 0) {
    const double unit = std::pow(10.0, place);
    return std::round(x / unit) * unit;
  }
  const double scale = std::pow(10.0, -place);
  return std::round(x * scale) / scale;
}

// Drops the zeros at the end of the decimals (and the point when none is left).
std::string trimmed(std::string s) {
  const std::size_t e = s.find_first_of("eE");
  std::string mantissa = s.substr(0, e), exponent = e == std::string::npos ? "" : s.substr(e);
  if (mantissa.find('.') != std::string::npos) {
    mantissa.erase(mantissa.find_last_not_of('0') + 1);
    if (!mantissa.empty() && mantissa.back() == '.') mantissa.pop_back();
  }
  return mantissa + exponent;
}

}  // namespace

int Precision::place(double value) const {
  switch (kind_) {
    case Kind::Resolution:
      if (usable(step_)) return leadingPlace(step_);
      break;
    case Kind::Uncertainty:
      if (usable(step_)) return leadingPlace(step_) - 1;
      break;
    case Kind::Significant:
      if (value == 0.0 || !std::isfinite(value)) return 1 - std::max(digits_, 1);
      return leadingPlace(std::abs(value)) - std::max(digits_, 1) + 1;
  }
  return Precision::significant(4).place(value);
}

std::string formatFigure(double value, Precision precision) {
  if (std::isnan(value)) return "-";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  const int place = precision.place(value);
  double r = roundedTo(value, place);
  if (r == 0.0) r = 0.0;  // no "-0.00"
  char buf[64];
  const double magnitude = std::abs(r);
  if (r != 0.0 && (magnitude >= 1e6 || magnitude < 1e-3)) {
    std::snprintf(buf, sizeof buf, "%.*e", std::max(0, leadingPlace(magnitude) - place), r);
  } else {
    std::snprintf(buf, sizeof buf, "%.*f", std::max(0, -place), r);
  }
  return precision.dropsTrailingZeros() ? trimmed(buf) : std::string(buf);
}

std::string formatWithUncertainty(double value, double uncertainty) {
  if (!usable(uncertainty)) return formatFigure(value);
  const Precision p = Precision::uncertainty(uncertainty);
  return formatFigure(value, p) + " ± " + formatFigure(uncertainty, p);
}

std::string formatWithInterval(double value, double low, double high) {
  const double half = 0.5 * std::abs(high - low);
  const Precision p = usable(half) ? Precision::uncertainty(half) : Precision::significant(3);
  return formatFigure(value, p) + " [" + formatFigure(low, p) + ", " + formatFigure(high, p) + "]";
}

}  // namespace powdertwin
