// SPDX-License-Identifier: Apache-2.0
// The R² of a simulated against a measured shear test (the paper's Table 4): the same test run a
// hundred times faster is the same curve; a τ off by a factor gives the closed-form R²; a peak
// reached at another moment of its phase is still compared with the measured peak; phases one
// side lacks are said.
#include <gtest/gtest.h>

#include <cmath>

#include "libanalysis/shear/ShearCurveComparison.h"
#include "libanalysis/shear/ShearCurveFeatures.h"
#include "libanalysis/shear/SyntheticShearTest.h"

using namespace powdertwin::shear;

namespace {

LocusTruth locus(double sigmaPre = 4000) {
  LocusTruth t = locusFromFlowability(sigmaPre, 31, 6.0, 0.9, 105);
  t.shearFractions = {0.4, 0.6, 0.8};
  return t;
}

SynthesisOptions instrument() {
  SynthesisOptions o;
  o.finalPreshear = true;
  return o;
}

// The instrument's protocol with every duration divided by 100, sampled at 100 Hz, noise-free,
// its phases labelled (as the twin writes them).
SynthesisOptions twinRate() {
  SynthesisOptions o = instrument();
  const double k = 0.01;
  o.sampleInterval = 1.0 * k;
  o.firstPreshear *= k;
  o.preshear *= k;
  o.shear *= k;
  o.peakTime *= k;
  o.preshearRise *= k;
  o.unload *= k;
  o.ramp *= k;
  o.tauNoise = 0;
  o.sigmaNoise = 0;
  o.labelPhases = true;
  return o;
}

}  // namespace

TEST(ShearCurveComparison, TheSameTestAHundredTimesFasterIsTheSameCurve) {
  const ShearSeries measured = synthesizeShearTest({locus()}, instrument(), 1);
  const ShearSeries simulated = synthesizeShearTest({locus()}, twinRate(), 2);
  const ShearCurveComparison c = compareShearCurves(measured, simulated);
  EXPECT_EQ(c.measuredPhases, c.simulatedPhases);
  EXPECT_EQ(c.phases.size(), c.measuredPhases);
  EXPECT_GE(c.phases.size(), 7u);  // pre-shear, three shears, each followed by a pre-shear
  EXPECT_TRUE(c.warnings.empty()) << c.warnings.front();
  EXPECT_GT(c.r2, 0.99);
  for (const auto& p : c.phases) {
    EXPECT_NEAR(p.sigmaSimulated, p.sigmaMeasured, 0.02 * p.sigmaMeasured);
    EXPECT_NEAR(p.tauSimulated, p.tauMeasured, 0.03 * p.tauMeasured) << phaseName(p.phase);
  }
  // A series compared with itself agrees exactly.
  EXPECT_DOUBLE_EQ(compareShearCurves(measured, measured).r2, 1.0);
}

TEST(ShearCurveComparison, AShearStressOffByAFactorGivesTheClosedFormR2) {
  const ShearSeries measured = synthesizeShearTest({locus()}, instrument(), 1);
  ShearSeries simulated = synthesizeShearTest({locus()}, twinRate(), 2);
  const double factor = 1.1;
  for (double& t : simulated.shearStress) t *= factor;
  const ShearCurveComparison c = compareShearCurves(measured, simulated);
  // With τs = f τm on the compared samples: R² = 1 − (f − 1)² Σ τm² / Σ (τm − mean)².
  const ShearCurveComparison same = compareShearCurves(measured, synthesizeShearTest({locus()}, twinRate(), 2));
  ASSERT_GT(same.samples, 100u);
  // The compared samples are the measured phases' (the same in both comparisons); their sums from
  // the per-phase means and the measured series itself.
  double sum = 0, sumSq = 0;
  std::size_t n = 0;
  for (const PhaseSpan& span : shearPhaseSpans(measured))
    for (std::size_t k = span.begin; k < span.end; ++k) {
      sum += measured.shearStress[k];
      sumSq += measured.shearStress[k] * measured.shearStress[k];
      ++n;
    }
  ASSERT_EQ(n, c.samples);
  const double mean = sum / static_cast<double>(n);
  const double variance = sumSq - static_cast<double>(n) * mean * mean;
  const double expected = 1.0 - (factor - 1) * (factor - 1) * sumSq / variance;
  EXPECT_NEAR(c.r2, expected, 0.02) << "closed form " << expected;
  EXPECT_LT(c.r2, same.r2 - 0.05);
}

TEST(ShearCurveComparison, APeakReachedLaterInItsPhaseIsStillComparedWithThePeak) {
  const ShearSeries measured = synthesizeShearTest({locus()}, instrument(), 1);
  SynthesisOptions late = twinRate();
  late.peakTime = 0.5 * late.shear;  // the peak halfway through the shear, not at a quarter of it
  const ShearCurveComparison c = compareShearCurves(measured, synthesizeShearTest({locus()}, late, 2));
  ASSERT_EQ(c.phases.size(), c.measuredPhases);
  EXPECT_GT(c.r2, 0.95);
  for (const auto& p : c.phases) {
    if (p.phase == ShearPhase::ShearToFailure) {
      EXPECT_LT(p.rmsDifference, 0.1 * p.tauMeasured);
    }
  }
}

TEST(ShearCurveComparison, PhasesOneSideLacksAreSaid) {
  // The measurement holds two loci (4 and 6 kPa), the simulation only the first.
  const ShearSeries measured = synthesizeShearTest({locus(4000), locus(6000)}, instrument(), 1);
  const ShearSeries simulated = synthesizeShearTest({locus(4000)}, twinRate(), 2);
  const ShearCurveComparison c = compareShearCurves(measured, simulated);
  EXPECT_EQ(c.phases.size(), c.simulatedPhases);
  EXPECT_GT(c.measuredPhases, c.simulatedPhases);
  ASSERT_FALSE(c.warnings.empty());
  EXPECT_NE(c.warnings.back().find("measured phase(s) without a simulated counterpart"), std::string::npos)
      << c.warnings.back();
  EXPECT_GT(c.r2, 0.98);  // what was paired still agrees
  // Shears run at other loads than measured are warned about.
  LocusTruth other = locus(4000);
  other.shearFractions = {0.2, 0.6, 0.8};
  const ShearCurveComparison off = compareShearCurves(
      synthesizeShearTest({locus(4000)}, instrument(), 1), synthesizeShearTest({other}, twinRate(), 2));
  ASSERT_FALSE(off.warnings.empty());
  EXPECT_NE(off.warnings.front().find("differs from the measured"), std::string::npos) << off.warnings.front();
}

// The shape features a diagnosis reads: a pre-shear that overshoots by 15 % and shears whose
// steady τ is 80 % of the peak, against a curve without overshoot that flows at 95 % of its peak.
TEST(ShearCurveFeatures, OvershootAndPeakOverSteadyOfBothCurves) {
  LocusTruth peaky = locus();
  peaky.steadyRatio = 0.8;
  SynthesisOptions measuredOptions = instrument();
  measuredOptions.preshearOvershoot = 0.15;
  LocusTruth flat = locus();
  flat.steadyRatio = 0.95;
  const ShearSeries measured = synthesizeShearTest({peaky}, measuredOptions, 1);
  const ShearSeries simulated = synthesizeShearTest({flat}, twinRate(), 2);
  const CurveFeaturePair f = curveFeatures(compareShearCurves(measured, simulated));
  // The bump rides on τ's rise towards τpre and is averaged over five samples: what shows of
  // the 15 % is about a third; without it the measure stays within 2.5 %.
  EXPECT_GT(f.measured.preshearOvershoot, 0.04);
  EXPECT_LT(f.simulated.preshearOvershoot, 0.025);
  EXPECT_GT(f.measured.preshearOvershoot, f.simulated.preshearOvershoot + 0.025);
  EXPECT_NEAR(f.measured.peakSteadyRatio, 1.0 / 0.8, 0.08);
  EXPECT_NEAR(f.simulated.peakSteadyRatio, 1.0 / 0.95, 0.05);
  EXPECT_GT(f.measured.peakSteadyRatio, f.simulated.peakSteadyRatio + 0.1);
}
