// SPDX-License-Identifier: Apache-2.0
// Series as a DEM twin of the ring shear cell writes them (SyntheticShearTest's twin options):
// sampled at 1 to 100 Hz, τ scattering by a few per cent with correlated noise, σ overshooting
// as each shear starts, τ creeping back while the load is lowered, a pre-shear peak. Every
// shear must be found, the points recovered within what the noise allows, and a pre-shear
// that did not reach steady state flagged.
#include <gtest/gtest.h>

#include <cmath>

#include "libanalysis/shear/LocusEvaluation.h"
#include "libanalysis/shear/ShearSegmentation.h"
#include "libanalysis/shear/SyntheticShearTest.h"

using namespace powdertwin::shear;

namespace {

// The twin's run: three shears at 0.4/0.6/0.8 of a 4 kPa pre-shear.
LocusTruth twinLocus() {
  LocusTruth t = locusFromFlowability(4000, 31, 6.0, 0.9, 105);
  t.shearFractions = {0.4, 0.6, 0.8};
  return t;
}

SynthesisOptions twinOptions(double rate) {
  SynthesisOptions o;
  o.sampleInterval = 1.0 / rate;
  o.tauNoise = 2;
  o.sigmaNoise = 2;
  o.tauScatter = 0.04;
  o.sigmaScatter = 0.01;
  o.scatterCorrelation = 0.1;
  o.normalOvershoot = 0.07;
  o.overshootTime = 1.0;
  o.unloadCreep = 250;
  o.preshearOvershoot = 0.15;
  o.preshearPeakTime = 5;
  return o;
}

// Three standard errors of a mean of scattered τ over `window` seconds (AR(1) scatter).
double meanTolerance(double scatter, double level, double dt, double correlation, double window) {
  const double rho = correlation > 0 ? std::exp(-dt / correlation) : 0.0;
  const double n = std::max(1.0, window / dt);
  return 3.5 * scatter * level * std::sqrt((1 + rho) / (1 - rho) / n);
}

}  // namespace

TEST(TwinSeriesSegmentation, FindsEveryShearAtEveryRateAndSeed) {
  // (Before segmentation went by durations, 2 Hz seed 1 ended in "only one shear to failure",
  // 10 Hz found 5 to 8 shears and 20 Hz and more stopped with "not below its pre-shear".)
  const LocusTruth t = twinLocus();
  for (double rate : {1.0, 2.0, 10.0, 100.0}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      SCOPED_TRACE(testing::Message() << rate << " Hz, seed " << seed);
      const SynthesisOptions o = twinOptions(rate);
      const ShearSeries s = synthesizeShearTest({t}, o, seed);
      const auto loci = segmentShearSeries(s);
      ASSERT_EQ(loci.size(), 1u);
      const ShearPoints& p = loci[0];
      ASSERT_EQ(p.points.size(), 3u);
      ASSERT_EQ(p.preshears.size(), 3u);
      ASSERT_EQ(p.preshearChecks.size(), 3u);
      const double dt = o.sampleInterval;
      for (std::size_t k = 0; k < 3; ++k) {
        const double sigma = t.shearFractions[k] * t.sigmaPre, peak = t.tauPeakAt(sigma);
        EXPECT_NEAR(p.points[k].sigma, sigma, 0.01 * sigma) << k;
        // At 1 Hz the peak is the largest recorded sample (a window of one sample), which the
        // scatter biases upwards by about one standard deviation; from 10 Hz on it is a 1 s mean.
        const double maxBias = dt >= 1.0 ? 1.5 * o.tauScatter * peak : 0.0;
        EXPECT_NEAR(p.points[k].tauPeak, peak,
                    meanTolerance(o.tauScatter, peak, dt, o.scatterCorrelation, 1.0) + maxBias) << k;
        EXPECT_TRUE(p.points[k].hasSteady) << k;
      }
      for (std::size_t k = 0; k < 3; ++k) {
        const SteadyStateCheck& c = p.preshearChecks[k];
        ASSERT_TRUE(c.tested);
        EXPECT_TRUE(c.reached) << k << ": drift " << c.drift << " Pa, limit " << c.limit << " Pa";
        EXPECT_LE(c.criterion(), 1.0);
        EXPECT_NEAR(p.preshears[k].tau, t.tauPre,
                    meanTolerance(o.tauScatter, t.tauPre, dt, o.scatterCorrelation, c.end - c.begin)) << k;
        EXPECT_NEAR(p.preshears[k].sigma, t.sigmaPre, 0.01 * t.sigmaPre) << k;
      }
      const LocusEvaluation e = evaluateLocus(p);
      EXPECT_TRUE(e.valid()) << e.problem;
    }
  }
}

TEST(TwinSeriesSegmentation, NoiseFreeSeriesGivesTheSamePointsAtAnyRate) {
  // The same protocol sampled at 1, 20 and 200 Hz: every threshold is a duration, so the
  // points agree (up to where the samples fall).
  const LocusTruth t = twinLocus();
  std::vector<ShearPoints> byRate;
  for (double rate : {1.0, 20.0, 200.0}) {
    SynthesisOptions o;
    o.sampleInterval = 1.0 / rate;
    o.tauNoise = 0;
    o.sigmaNoise = 0;
    o.normalOvershoot = 0.07;
    o.unloadCreep = 250;
    const auto loci = segmentShearSeries(synthesizeShearTest({t}, o, 5));
    ASSERT_EQ(loci.size(), 1u) << rate;
    ASSERT_EQ(loci[0].points.size(), 3u) << rate;
    byRate.push_back(loci[0]);
  }
  for (std::size_t r = 1; r < byRate.size(); ++r)
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_NEAR(byRate[r].points[k].tauPeak, byRate[0].points[k].tauPeak, 1e-3 * byRate[0].points[k].tauPeak);
      EXPECT_NEAR(byRate[r].points[k].sigma, byRate[0].points[k].sigma, 2e-3 * byRate[0].points[k].sigma);
      EXPECT_NEAR(byRate[r].preshear.tau, byRate[0].preshear.tau, 1e-3 * byRate[0].preshear.tau);
    }
}

TEST(TwinSeriesSegmentation, LabelledAndUnlabelledTwinSeriesAgree) {
  const LocusTruth t = twinLocus();
  SynthesisOptions o = twinOptions(50);
  o.labelPhases = true;
  ShearSeries s = synthesizeShearTest({t}, o, 9);
  const auto labelled = segmentShearSeries(s);
  s.phase.clear();
  const auto inferred = segmentShearSeries(s);
  ASSERT_EQ(labelled.size(), 1u);
  ASSERT_EQ(inferred.size(), 1u);
  ASSERT_EQ(labelled[0].points.size(), inferred[0].points.size());
  for (std::size_t k = 0; k < labelled[0].points.size(); ++k)
    EXPECT_NEAR(labelled[0].points[k].tauPeak, inferred[0].points[k].tauPeak, 1e-9);
}

TEST(TwinSeriesSegmentation, FlagsAPreshearThatDidNotReachSteadyState) {
  // Pre-shears cut short while τ still falls from the DEM pre-shear peak: a drift of about
  // 5 % of τpre over the tested stretch, which 2 % scatter lets one see from some 20 Hz on.
  const LocusTruth t = twinLocus();
  for (double rate : {25.0, 100.0}) {
    for (std::uint64_t seed : {1u, 2u}) {
      SCOPED_TRACE(testing::Message() << rate << " Hz, seed " << seed);
      SynthesisOptions o = twinOptions(rate);
      o.tauScatter = 0.02;
      o.scatterCorrelation = 0;
      o.preshearOvershoot = 0.5;
      o.preshearPeakTime = 6;
      o.firstPreshear = 16;
      o.preshear = 16;
      const auto loci = segmentShearSeries(synthesizeShearTest({t}, o, seed));
      ASSERT_EQ(loci.size(), 1u);
      const ShearPoints& p = loci[0];
      ASSERT_EQ(p.points.size(), 3u);
      EXPECT_EQ(p.unsteadyPreshears(), p.preshears.size());
      for (const auto& c : p.preshearChecks) {
        EXPECT_FALSE(c.reached);
        EXPECT_LT(c.drift, 0);  // still falling from the peak
        EXPECT_GT(c.criterion(), 1.0);
      }
      const LocusEvaluation e = evaluateLocus(p);
      ASSERT_FALSE(e.warnings.empty());
      EXPECT_NE(e.warnings.back().find("steady state"), std::string::npos) << e.warnings.back();
      // The same run with pre-shears long enough is not flagged.
      o.firstPreshear = 90;
      o.preshear = 60;
      const auto steady = segmentShearSeries(synthesizeShearTest({t}, o, seed));
      ASSERT_EQ(steady.size(), 1u);
      EXPECT_EQ(steady[0].unsteadyPreshears(), 0u);
    }
  }
}

TEST(TwinSeriesSegmentation, NoSteadyValueWithoutAPlateauAfterThePeak) {
  const LocusTruth t = twinLocus();
  SynthesisOptions o;
  o.sampleInterval = 0.05;
  o.tauNoise = 2;
  o.sigmaNoise = 2;
  // Stopped 1 s after the peak: too short for a steady value.
  o.peakTime = 8;
  o.shear = 9;
  auto loci = segmentShearSeries(synthesizeShearTest({t}, o, 3));
  ASSERT_EQ(loci.size(), 1u);
  for (const auto& p : loci[0].points) EXPECT_FALSE(p.hasSteady);
  // Stopped at the peak: what follows is the unloading, which falls throughout.
  o.shear = 8;
  loci = segmentShearSeries(synthesizeShearTest({t}, o, 3));
  ASSERT_EQ(loci.size(), 1u);
  for (const auto& p : loci[0].points) {
    EXPECT_FALSE(p.hasSteady);
    if (p.steadyCheck.tested) {
      EXPECT_FALSE(p.steadyCheck.reached);
    }
  }
  // The full protocol has one after every peak.
  o.shear = 30;
  loci = segmentShearSeries(synthesizeShearTest({t}, o, 3));
  for (const auto& p : loci[0].points) EXPECT_TRUE(p.hasSteady);
}

// The twin runs the protocol about a hundred times faster than the instrument: its series,
// labelled or not, is cut alike once the durations are scaled to it (segmentationTimeScale):
// the same shears, and points that differ by less than the series' 4 % scatter (the windows
// are not scaled by exactly a hundred, so their averages differ a little).
TEST(TwinSeriesSegmentation, AHundredTimesFasterSeriesGivesTheSamePoints) {
  const ShearSeries slow = synthesizeShearTest({twinLocus()}, twinOptions(10.0), 3);
  ShearSeries fast = slow;
  for (double& t : fast.time) t /= 100.0;
  EXPECT_DOUBLE_EQ(segmentationTimeScale(slow), 1.0);
  EXPECT_LT(segmentationTimeScale(fast), 0.05);
  const auto a = segmentShearSeries(slow);
  const auto b = segmentShearSeries(fast);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  ASSERT_EQ(b[0].points.size(), a[0].points.size());
  for (std::size_t k = 0; k < a[0].points.size(); ++k) {
    EXPECT_NEAR(b[0].points[k].sigma, a[0].points[k].sigma, 0.01 * a[0].points[k].sigma);
    EXPECT_NEAR(b[0].points[k].tauPeak, a[0].points[k].tauPeak, 0.02 * a[0].points[k].tauPeak);
  }
  EXPECT_NEAR(b[0].preshear.tau, a[0].preshear.tau, 0.02 * a[0].preshear.tau);
}
