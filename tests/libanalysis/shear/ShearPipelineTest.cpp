// SPDX-License-Identifier: Apache-2.0
// From a virtual shear test through every export dialect, the reader, segmentation and
// evaluation back to the construction.
#include <gtest/gtest.h>

#include <cmath>

#include "libanalysis/shear/ShearEvaluation.h"
#include "libanalysis/shear/ShearExportReader.h"
#include "libanalysis/shear/ShearExportWriter.h"
#include "libanalysis/shear/SyntheticShearTest.h"

using namespace powdertwin::shear;

namespace {

ShearSeries virtualTest(const std::vector<LocusTruth>& loci, double noise, std::uint64_t seed, bool labels = false) {
  SynthesisOptions o;
  o.tauNoise = noise;
  o.sigmaNoise = noise;
  o.labelPhases = labels;
  ShearSeries s = synthesizeShearTest(loci, o, seed);
  s.metadata.sample = "NMC-622 test";
  s.metadata.cell = "XS";
  s.metadata.shearArea = 24.0e-4;
  s.metadata.preshearNormalStress = loci.front().sigmaPre;
  return s;
}

void expectMatches(const LocusEvaluation& r, const LocusTruth& t, double rel) {
  ASSERT_TRUE(r.valid()) << r.problem;
  EXPECT_NEAR(r.sigma1, t.sigma1, rel * t.sigma1);
  EXPECT_NEAR(r.sigma2, t.sigma2, rel * t.sigma1);
  EXPECT_NEAR(r.sigmaC, t.sigmaC, rel * t.sigmaC);
  EXPECT_NEAR(r.ffc, t.ffc, rel * t.ffc);
  EXPECT_NEAR(r.phiE, t.phiE, rel * t.phiE);
  EXPECT_NEAR(r.phiLin, t.phiLin, rel * t.phiLin);
  EXPECT_NEAR(r.tauC, t.cohesion, rel * t.cohesion);
}

}  // namespace

TEST(ShearPipeline, NoiseFreeSeriesEvaluatesToTheConstruction) {
  const LocusTruth t = locusFromFlowability(4000, 32, 6.5, 0.9);
  const ShearSeries s = virtualTest({t}, 0.0, 1);
  const auto loci = segmentShearSeries(s);
  ASSERT_EQ(loci.size(), 1u);
  ASSERT_EQ(loci[0].points.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(loci[0].points[k].sigma, t.shearFractions[k] * 4000, 1e-6);
    EXPECT_NEAR(loci[0].points[k].tauPeak, t.tauPeakAt(t.shearFractions[k] * 4000), 1e-6);
    EXPECT_NEAR(loci[0].points[k].tauSteady, 0.9 * t.tauPeakAt(t.shearFractions[k] * 4000), 1e-3);
  }
  EXPECT_NEAR(loci[0].preshear.tau, t.tauPre, 1e-3 * t.tauPre);
  expectMatches(evaluateLocus(loci[0]), t, 0.002);
}

TEST(ShearPipeline, EveryDialectRoundTripsThroughTheReader) {
  const LocusTruth t = locusFromFlowability(5000, 31, 6.8, 0.88);
  const ShearSeries s = virtualTest({t}, 3.0, 7, true);
  for (ExportStyle style : {germanSemicolonStyle(), englishTabStyle(), commaKpaMinutesStyle(), forceColumnsStyle()}) {
    style.phaseColumn = true;
    SCOPED_TRACE(style.name);
    const std::string text = writeShearSeries(s, style);
    const ShearExport back = parseShearExport(text, style.name + ".txt");
    ASSERT_EQ(back.kind, ShearExport::Kind::TimeSeries);
    ASSERT_EQ(back.series.size(), s.size());
    EXPECT_EQ(back.metadata.sample, s.metadata.sample);
    ASSERT_EQ(back.series.phase.size(), s.size());
    const double timeTol = style.timeUnit == "min" ? 0.6e-5 * 60 : 0.006;
    const double stressTol = style.forces ? 0.6e-5 / 24e-4 : (style.stressUnit == "kPa" ? 0.06 : 0.06);
    for (std::size_t i = 0; i < s.size(); i += 7) {
      EXPECT_NEAR(back.series.time[i], s.time[i], timeTol);
      EXPECT_NEAR(back.series.normalStress[i], s.normalStress[i], stressTol);
      EXPECT_NEAR(back.series.shearStress[i], s.shearStress[i], stressTol);
      EXPECT_EQ(back.series.phase[i], s.phase[i]);
    }
    const auto evaluated = evaluateShearExport(back);
    ASSERT_EQ(evaluated.size(), 1u);
    expectMatches(evaluated[0].result, t, 0.05);
  }
}
