// SPDX-License-Identifier: Apache-2.0
// Figures with the digits that mean something: from an uncertainty, a resolution or a number of
// significant digits, never the 16 of a double.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "libanalysis/common/Figures.h"

using powdertwin::formatFigure;
using powdertwin::formatWithInterval;
using powdertwin::formatWithUncertainty;
using powdertwin::Precision;

TEST(Figures, ARawDoubleGetsThreeSignificantDigits) {
  // The demo's calibrated cohesion, as a double prints it: 359.2668416594824.
  EXPECT_EQ(formatFigure(359.2668416594824), "359");
  EXPECT_EQ(formatFigure(0.59123456), "0.591");
  EXPECT_EQ(formatFigure(12345.678), "12300");
  EXPECT_EQ(formatFigure(-0.0123456), "-0.0123");
  // Nothing is said to be known beyond what was given.
  EXPECT_EQ(formatFigure(0.5), "0.5");
  EXPECT_EQ(formatFigure(30.0), "30");
  EXPECT_EQ(formatFigure(0.0), "0");
}

TEST(Figures, VeryLargeAndSmallValuesTakeAnExponent) {
  EXPECT_EQ(formatFigure(5e6), "5e+06");
  EXPECT_EQ(formatFigure(1.2345e-5), "1.23e-05");
  EXPECT_EQ(formatFigure(5.0e6, Precision::resolution(1e4)), "5.00e+06");
  EXPECT_EQ(formatFigure(999999.0, Precision::significant(3)), "1e+06");
}

TEST(Figures, TheUncertaintySetsTheDigits) {
  EXPECT_EQ(formatWithUncertainty(0.59123, 0.01234), "0.591 ± 0.012");
  EXPECT_EQ(formatWithUncertainty(359.2668416594824, 120.3), "360 ± 120");
  EXPECT_EQ(formatWithUncertainty(359.2668416594824, 4.2), "359.3 ± 4.2");
  EXPECT_EQ(formatWithUncertainty(1.0, 0.1), "1.00 ± 0.10");  // the zeros mean something here
  // Without a usable uncertainty, three significant digits.
  EXPECT_EQ(formatWithUncertainty(359.2668, 0.0), "359");
  EXPECT_EQ(formatWithUncertainty(359.2668, std::nan("")), "359");
}

TEST(Figures, AnIntervalIsShownToItsHalfWidth) {
  EXPECT_EQ(formatWithInterval(189.8123, 178.7456, 200.9321), "190 [179, 201]");
  EXPECT_EQ(formatWithInterval(189.8123, 188.7456, 190.9321), "189.8 [188.7, 190.9]");
  EXPECT_EQ(formatWithInterval(0.6123, 0.55, 0.67), "0.612 [0.550, 0.670]");
  EXPECT_EQ(formatWithInterval(0.6123, 0.6123, 0.6123), "0.612 [0.612, 0.612]");
}

TEST(Figures, TheResolutionIsTheLastDigit) {
  EXPECT_EQ(formatFigure(171.23456, Precision::resolution(0.1)), "171.2");
  EXPECT_EQ(formatFigure(171.25, Precision::resolution(0.05)), "171.25");
  EXPECT_EQ(formatFigure(44.0, Precision::resolution(0.1)), "44.0");
  EXPECT_EQ(formatFigure(1234.0, Precision::resolution(10)), "1230");
  EXPECT_EQ(formatFigure(0.30000000000000004, Precision::resolution(0.01)), "0.30");
  EXPECT_EQ(formatFigure(-0.001, Precision::resolution(0.01)), "0.00");
}

TEST(Figures, NonFiniteValuesAreNamed) {
  EXPECT_EQ(formatFigure(std::nan("")), "-");
  EXPECT_EQ(formatFigure(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(formatFigure(-std::numeric_limits<double>::infinity()), "-inf");
}
