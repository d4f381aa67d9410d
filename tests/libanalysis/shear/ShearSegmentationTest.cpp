// SPDX-License-Identifier: Apache-2.0
// Segmentation on series that look like real recordings rather than the clean protocol:
// a resting lid before loading, overshoot at each pre-shear, negative shear stress while the
// drive reverses, a finer sampling rate and phase labels from the twin.
#include <gtest/gtest.h>

#include <cmath>

#include "libanalysis/shear/LocusEvaluation.h"
#include "libanalysis/shear/ShearSegmentation.h"
#include "libanalysis/shear/SyntheticShearTest.h"

using namespace powdertwin::shear;

namespace {

ShearSeries roughened(const ShearSeries& clean, double preshearLevel) {
  const double undershootBelow = 0.05 * preshearLevel;
  ShearSeries s;
  // 10 s with only the lid's weight on the sample before the test starts.
  for (int i = 0; i < 20; ++i) {
    s.time.push_back(i * 0.5);
    s.normalStress.push_back(150.0);
    s.shearStress.push_back(3.0 * std::sin(i));
  }
  const double t0 = 10.0;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    double tau = clean.shearStress[i];
    // The drive reverses to unload: τ dips below zero for a moment.
    if (i > 0 && tau < undershootBelow && clean.shearStress[i - 1] > tau) tau -= 40.0;
    s.time.push_back(t0 + clean.time[i]);
    s.normalStress.push_back(clean.normalStress[i]);
    s.shearStress.push_back(tau);
  }
  return s;
}

}  // namespace

TEST(ShearSegmentation, ToleratesRestingLidUndershootAndFineSampling) {
  const LocusTruth t = locusFromFlowability(5000, 33, 6.0, 0.9);
  SynthesisOptions o;
  o.sampleInterval = 0.5;
  o.tauNoise = 2;
  o.sigmaNoise = 1;
  const ShearSeries s = roughened(synthesizeShearTest({t}, o, 11), 5000);
  const auto loci = segmentShearSeries(s);
  ASSERT_EQ(loci.size(), 1u);
  ASSERT_EQ(loci[0].points.size(), 4u);
  const LocusEvaluation e = evaluateLocus(loci[0]);
  ASSERT_TRUE(e.valid()) << e.problem;
  EXPECT_NEAR(e.sigma1, t.sigma1, 0.01 * t.sigma1);
  EXPECT_NEAR(e.sigmaC, t.sigmaC, 0.06 * t.sigmaC);
}

TEST(ShearSegmentation, UsesPhaseLabelsWhenTheSourceHasThem) {
  const LocusTruth t = locusFromFlowability(3000, 30, 7.0, 0.85);
  SynthesisOptions o;
  o.tauNoise = 0;
  o.sigmaNoise = 0;
  o.labelPhases = true;
  o.finalPreshear = true;
  ShearSeries s = synthesizeShearTest({t}, o, 1);
  const auto labelled = segmentShearSeries(s);
  ASSERT_EQ(labelled.size(), 1u);
  EXPECT_EQ(labelled[0].points.size(), 4u);
  EXPECT_EQ(labelled[0].preshears.size(), 5u);  // the final pre-shear counts too
  EXPECT_NEAR(labelled[0].points[2].tauPeak, t.tauPeakAt(0.6 * 3000), 1e-6);
  EXPECT_NEAR(labelled[0].points[2].tauSteady, 0.85 * t.tauPeakAt(0.6 * 3000), 1e-3);
  // The labels decide: unlabel the final pre-shear and it no longer counts, while the
  // inference from the load alone still finds it.
  std::size_t last = s.phase.size();
  while (last > 0 && s.phase[last - 1] != ShearPhase::PreShear) --last;
  while (last > 0 && s.phase[last - 1] == ShearPhase::PreShear) s.phase[--last] = ShearPhase::Unknown;
  const auto relabelled = segmentShearSeries(s);
  ASSERT_EQ(relabelled.size(), 1u);
  EXPECT_EQ(relabelled[0].preshears.size(), 4u);
  s.phase.clear();
  const auto inferred = segmentShearSeries(s);
  ASSERT_EQ(inferred.size(), 1u);
  EXPECT_EQ(inferred[0].preshears.size(), 5u);
  EXPECT_NEAR(inferred[0].preshear.tau, labelled[0].preshear.tau, 1e-6 * t.tauPre);
}

TEST(ShearSegmentation, SaysWhatIsMissing) {
  ShearSeries s;
  for (int i = 0; i < 8; ++i) {
    s.time.push_back(i);
    s.normalStress.push_back(1000);
    s.shearStress.push_back(500);
  }
  EXPECT_THROW(segmentShearSeries(s), std::invalid_argument);  // too few samples
  const LocusTruth t = locusFromFlowability(4000, 30, 6.0);
  LocusTruth one = t;
  one.shearFractions = {0.5};
  SynthesisOptions o;
  o.tauNoise = 0;
  o.sigmaNoise = 0;
  try {
    segmentShearSeries(synthesizeShearTest({one}, o, 1));
    FAIL() << "one shear point accepted as a locus";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("only one shear to failure"), std::string::npos) << e.what();
  }
}

TEST(ShearSegmentation, TakesThePeakAfterAFastUnloadNotTheUnloadRamp) {
  // An instrument-style export (1 Hz) whose unloading is fast and overlaps the load change: τ
  // falls to zero within 3 s while σ drops. Halfway down the load τ is still above the peak of a
  // shear at 0.2 σpre; a shear's peak must come from its own rise, after τ was relieved. (Before
  // the shearing of a phase started at its lowest τ, the first point of seed 3 was taken at 91 s
  // from the unload ramp: 1612 Pa instead of its peak of 810 Pa.)
  const LocusTruth t = locusFromFlowability(4000, 33, 6.0, 0.9);
  SynthesisOptions o;
  o.tauNoise = 3;
  o.sigmaNoise = 2;
  o.unload = 3;
  o.unloadOverlap = 3;
  o.ramp = 2;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    const auto loci = segmentShearSeries(synthesizeShearTest({t}, o, seed));
    ASSERT_EQ(loci.size(), 1u);
    ASSERT_EQ(loci[0].points.size(), 4u);
    for (std::size_t k = 0; k < 4; ++k) {
      const ShearToFailure& p = loci[0].points[k];
      const double sigma = t.shearFractions[k] * t.sigmaPre;
      EXPECT_NEAR(p.sigma, sigma, 0.01 * sigma) << k;
      EXPECT_NEAR(p.tauPeak, t.tauPeakAt(sigma), 10.0) << k;  // the largest 1 Hz sample: noise 3 Pa
    }
  }
}
