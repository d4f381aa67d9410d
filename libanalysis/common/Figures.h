// SPDX-License-Identifier: Apache-2.0
#pragma once
// Numbers as a reader should see them: with the digits that mean something and no more. What is
// known of a value sets how many: its uncertainty (a standard deviation, half a confidence
// interval) shown to two significant digits and the value to the same place; the resolution of
// what gave it (a pixel, a sample, a setting typed with three digits); or, when neither is known,
// a number of significant digits. Every text a person reads — the CLI's tables, the GUI, the
// caveats of an exported deck, the report — formats its figures here; JSON keeps every digit.
#include <string>

namespace powdertwin {

// How many digits a figure has, by what is known of it.
class Precision {
 public:
  // The last digit shown is the largest power of ten not above `step` (0.05 -> hundredths).
  static Precision resolution(double step) { return {Kind::Resolution, step, 0}; }
  // The uncertainty to two significant digits; the value to the same place.
  static Precision uncertainty(double u) { return {Kind::Uncertainty, u, 0}; }
  // `digits` significant digits, trailing zeros dropped (0.5 stays "0.5": nothing says more).
  static Precision significant(int digits) { return {Kind::Significant, 0.0, digits}; }

  // The power of ten of the last digit shown for `value` (-2: hundredths).
  int place(double value) const;
  bool dropsTrailingZeros() const { return kind_ == Kind::Significant; }

 private:
  enum class Kind { Resolution, Uncertainty, Significant };
  Precision(Kind kind, double step, int digits) : kind_(kind), step_(step), digits_(digits) {}
  Kind kind_;
  double step_;
  int digits_;
};

// The figure in decimals with a '.' ("359", "0.591", "-12.40"), with an exponent when it is very
// large or small ("5e+06", "1.23e-05"); "-" for NaN. An uncertainty or resolution that is not a
// positive number falls back to four significant digits.
std::string formatFigure(double value, Precision precision);
// Three significant digits: for a value of which nothing more is known.
inline std::string formatFigure(double value) { return formatFigure(value, Precision::significant(3)); }

// "0.591 ± 0.012": the value to the place of its uncertainty's second significant digit.
std::string formatWithUncertainty(double value, double uncertainty);
// "0.591 [0.570, 0.612]": a value and its interval, all to the place of the half-width's second
// significant digit.
std::string formatWithInterval(double value, double low, double high);

}  // namespace powdertwin
