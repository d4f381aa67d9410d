// SPDX-License-Identifier: Apache-2.0
// Froude number and flow regime (closed form, the paper's values), avalanche detection.
#include <gtest/gtest.h>

#include <cmath>

#include "libanalysis/drum/Avalanches.h"
#include "libanalysis/drum/FroudeNumber.h"

using namespace powdertwin::drum;

TEST(FroudeNumber, PaperSpeedsInThe27mmDrum) {
  // The paper quotes 0.06, 0.29, 0.53 for 44, 98, 132 rpm.
  EXPECT_NEAR(froudeNumber(44, 0.027), 0.06, 0.005);
  EXPECT_NEAR(froudeNumber(98, 0.027), 0.29, 0.005);
  EXPECT_NEAR(froudeNumber(132, 0.027), 0.53, 0.005);
  const double w = 60 * 2 * M_PI / 60;
  EXPECT_DOUBLE_EQ(froudeNumber(60, 0.1, 9.81), w * w * 0.1 / 9.81);
  EXPECT_EQ(flowRegime(froudeNumber(44, 0.027)), "cascading");
  EXPECT_EQ(flowRegime(froudeNumber(98, 0.027)), "cataracting");
  EXPECT_EQ(flowRegime(froudeNumber(132, 0.027)), "cataracting");
  EXPECT_EQ(flowRegime(froudeNumber(2, 0.027)), "rolling");
  EXPECT_EQ(flowRegime(1e-5), "slumping");
  EXPECT_EQ(flowRegime(1.2), "centrifuging");
  EXPECT_THROW(froudeNumber(std::nan(""), 0.027), std::invalid_argument);
  EXPECT_THROW(froudeNumber(44, -1), std::invalid_argument);
}

TEST(Avalanches, SawtoothWithNoise) {
  // Angle climbs 30 -> 40° over 20 frames and drops back in 2 frames, 5 times, noise 0.2°.
  std::vector<double> a;
  unsigned s = 12345;
  auto noise = [&] {
    s = s * 1103515245u + 12345u;
    return ((s >> 8) % 1000 / 1000.0 - 0.5) * 0.4;
  };
  for (int cycle = 0; cycle < 5; ++cycle) {
    for (int i = 0; i < 20; ++i) a.push_back(30 + 0.5 * i + noise());
    a.push_back(35 + noise());
    a.push_back(30 + noise());
  }
  const AvalancheStats st = detectAvalanches(a, 25.0);
  EXPECT_EQ(st.count(), 5u);
  EXPECT_NEAR(st.meanAmplitudeDeg, 9.5, 0.6);
  EXPECT_NEAR(st.frequencyHz, 5 * 25.0 / a.size(), 1e-9);
}

TEST(Avalanches, SteadyRollingHasNone) {
  std::vector<double> a;
  for (int i = 0; i < 100; ++i) a.push_back(33 + 0.3 * std::sin(i * 1.7));
  EXPECT_EQ(detectAvalanches(a, 25.0).count(), 0u);
  a[50] = std::nan("");  // a frame without a surface is skipped
  EXPECT_EQ(detectAvalanches(a, 25.0).count(), 0u);
}
