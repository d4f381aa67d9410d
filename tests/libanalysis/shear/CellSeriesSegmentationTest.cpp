// SPDX-License-Identifier: Apache-2.0
// Series from another engine's ring shear cell, run with the tester's own steps: pre-shear,
// reverse until τ is relieved, unload, shear to failure, reverse, reload, pre-shear again.
// Phases of 0.1-1.2 s, τ scattering by a few per cent, σ overshooting as each shear starts and
// sagging while the drive reverses, τ creeping while the load changes. Segmentation must find
// exactly the shears to failure (not the reversals or the load changes) and give their points,
// whatever the phase lengths: the two bundled LIGGGHTS series (data/shear/reference-series,
// against the engine's own phase labels and extraction) and synthetic series of the same steps
// with phase lengths, scatter, overshoot, sag and creep varied over a wide range.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "libanalysis/shear/LocusEvaluation.h"
#include "libanalysis/shear/ShearEvaluation.h"
#include "libanalysis/shear/ShearExportReader.h"
#include "libanalysis/shear/ShearSegmentation.h"
#include "libanalysis/shear/SyntheticShearTest.h"

using namespace powdertwin::shear;
namespace fs = std::filesystem;

namespace {

const fs::path kFolder = fs::path(POWDERTWIN_SOURCE_DIR) / "data" / "shear" / "reference-series";

nlohmann::json reference(const std::string& name) {
  std::ifstream in(kFolder / (name + ".json"));
  if (!in) throw std::runtime_error("missing " + (kFolder / (name + ".json")).string());
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(CellSeriesSegmentation, ReferenceEngineSeriesGiveTheirThreeShears) {
  // (Before the reliefs of τ took part, the rolling series gave eight shears and the base series
  // four: reversals, at a σ a few per cent below their phase's, counted as shears.)
  for (const std::string name : {"base_sigma8000", "rolling_sigma4000"}) {
    const nlohmann::json ref = reference(name);
    const auto& shears = ref.at("shear_points");
    double refTauPre = 0.0;
    for (const auto& p : ref.at("preshear")) refTauPre += p.at("tau_pre").get<double>() / ref.at("preshear").size();
    const double refSlope = ref.at("yield_locus").at("slope");
    // The export as the instrument's reader takes it (no labels), and the engine's labelled record.
    for (const std::string& file : {name + ".txt", name + "_phases.txt"}) {
      SCOPED_TRACE(file);
      const ShearExport ex = readShearExport(kFolder / file);
      EXPECT_EQ(ex.series.phase.empty(), file == name + ".txt");
      const auto loci = evaluateShearExport(ex);
      ASSERT_EQ(loci.size(), 1u);
      const LocusEvaluation& e = loci[0].result;
      ASSERT_TRUE(e.valid()) << e.problem;
      ASSERT_EQ(e.points.points.size(), shears.size());
      for (std::size_t k = 0; k < shears.size(); ++k) {
        const ShearToFailure& p = e.points.points[k];
        const double tStart = shears[k].at("t_start"), tEnd = shears[k].at("t_end");
        EXPECT_GE(p.timePeak, tStart) << k;
        EXPECT_LE(p.timePeak, tEnd) << k;
        EXPECT_NEAR(p.sigma, shears[k].at("sigma_phase_mean").get<double>(),
                    0.02 * shears[k].at("sigma_phase_mean").get<double>()) << k;
        EXPECT_NEAR(p.tauPeak, shears[k].at("tau_peak").get<double>(), 0.05 * shears[k].at("tau_peak").get<double>()) << k;
      }
      EXPECT_EQ(e.points.preshears.size(), ref.at("preshear").size());
      EXPECT_NEAR(e.points.preshear.tau, refTauPre, 0.07 * refTauPre);
      EXPECT_NEAR(e.locus.slope, refSlope, 0.06);
    }
  }
}

namespace {

// The tester's steps as a DEM cell runs them, every duration and imperfection drawn at random
// over a wide range: phases 0.15-1.5 s, reliefs and load changes 0.02-0.2 s, sampled at 100 or
// 200 Hz; τ scatter 2-4 % (correlated up to 0.03 s), σ overshooting up to 8 % as each shear
// starts and sagging up to 9 % while τ is relieved, τ creeping up to a quarter of τpre while the
// load changes, every phase's length jittered by up to 30 %.
struct Case {
  LocusTruth truth;
  SynthesisOptions options;
};

Case testerStepsCase(std::mt19937_64& rng) {
  auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  Case c;
  c.truth = locusFromFlowability(U(0, 1) < 0.5 ? 4000 : 8000, U(24, 34), U(8, 80), U(0.8, 0.95), U(80, 100));
  c.truth.shearFractions = {0.4, 0.6, 0.8};
  SynthesisOptions& o = c.options;
  o.sampleInterval = U(0, 1) < 0.5 ? 0.005 : 0.01;
  o.tauNoise = 2;
  o.sigmaNoise = 2;
  o.firstPreshear = U(0.5, 1.5);
  o.preshear = U(0.3, 1.2);
  o.shear = U(0.15, 1.2);
  o.peakTime = std::min(U(0.03, 0.12), 0.5 * o.shear);
  o.preshearRise = U(0.03, 0.1);
  o.unload = U(0.05, 0.2);
  o.ramp = U(0.02, 0.15);
  o.tauScatter = U(0.02, 0.04);
  o.sigmaScatter = U(0.005, 0.02);
  o.scatterCorrelation = U(0.0, 0.03);
  o.normalOvershoot = U(0, 0.08);
  o.overshootTime = U(0.02, 0.1);
  o.unloadCreep = U(0, 0.2) * c.truth.tauPre;
  o.reloadCreep = U(0, 0.25) * c.truth.tauPre;
  o.creepTime = U(0.02, 0.2);
  o.preshearOvershoot = U(0, 0.1);
  o.preshearPeakTime = U(0.05, 0.2);
  o.reliefSag = U(0, 0.09);
  o.durationJitter = U(0, 0.3);
  o.finalPreshear = true;
  o.labelPhases = true;
  return c;
}

}  // namespace

TEST(CellSeriesSegmentation, TesterStepsOfADemCellAtAnyPhaseLength) {
  // Without labels, the series' own structure (the reliefs of τ, the levels of σ) must give the
  // same phases as the generator's labels: the same three shears at the same points, the same
  // pre-shears. (Against the construction itself a single series' peaks scatter with τ, so the
  // noise-free variant below checks the points.)
  std::mt19937_64 rng(20261225);
  for (int k = 0; k < 60; ++k) {
    const Case c = testerStepsCase(rng);
    const SynthesisOptions& o = c.options;
    SCOPED_TRACE(testing::Message() << "case " << k << ": pre-shear " << o.preshear << " s, shear " << o.shear
                                    << " s, relief " << o.unload << " s, load change " << o.ramp << " s, at "
                                    << 1 / o.sampleInterval << " Hz, overshoot " << o.normalOvershoot << ", sag "
                                    << o.reliefSag << ", creep " << o.unloadCreep << "/" << o.reloadCreep << " Pa");
    ShearSeries s = synthesizeShearTest({c.truth}, o, 1000 + k);
    const auto labelled = segmentShearSeries(s);
    s.phase.clear();
    const auto inferred = segmentShearSeries(s);
    ASSERT_EQ(labelled.size(), 1u);
    ASSERT_EQ(inferred.size(), 1u);
    ASSERT_EQ(labelled[0].points.size(), 3u);
    ASSERT_EQ(inferred[0].points.size(), 3u);
    EXPECT_EQ(inferred[0].preshears.size(), 4u);
    for (std::size_t i = 0; i < 3; ++i) {
      const ShearToFailure &a = inferred[0].points[i], &b = labelled[0].points[i];
      EXPECT_NEAR(a.sigma, b.sigma, 0.02 * b.sigma) << i;
      EXPECT_NEAR(a.tauPeak, b.tauPeak, 0.03 * b.tauPeak) << i;
    }
    EXPECT_NEAR(inferred[0].preshear.tau, labelled[0].preshear.tau, 0.03 * labelled[0].preshear.tau);
    EXPECT_NEAR(evaluateLocus(inferred[0]).locus.slope, evaluateLocus(labelled[0]).locus.slope, 0.03);
  }
}

TEST(CellSeriesSegmentation, TesterStepsWithoutScatterGiveTheConstruction) {
  // The same steps without the scatter of τ: the points, τpre and the slope of the construction
  // (τpre closer than the 7 % asked of another engine's series; the slope within its 0.06: σ of
  // a short shear holds some of the overshoot, so the points sit a little right of the locus).
  std::mt19937_64 rng(7);
  for (int k = 0; k < 40; ++k) {
    Case c = testerStepsCase(rng);
    SynthesisOptions& o = c.options;
    o.tauScatter = 0;
    o.sigmaScatter = 0;
    // Every pre-shear reaches steady flow.
    o.preshearRise = std::min(o.preshearRise, 0.1 * o.preshear);
    o.preshearPeakTime = std::min(o.preshearPeakTime, 0.1 * o.preshear);
    o.labelPhases = false;
    SCOPED_TRACE(testing::Message() << "case " << k << ": pre-shear " << o.preshear << " s, shear " << o.shear
                                    << " s, relief " << o.unload << " s, load change " << o.ramp << " s");
    const auto loci = segmentShearSeries(synthesizeShearTest({c.truth}, o, 2000 + k));
    ASSERT_EQ(loci.size(), 1u);
    ASSERT_EQ(loci[0].points.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      const double sigma = c.truth.shearFractions[i] * c.truth.sigmaPre;
      // (σ of a short shear holds some of the overshoot)
      EXPECT_NEAR(loci[0].points[i].sigma, sigma, 0.05 * sigma) << i;
      EXPECT_NEAR(loci[0].points[i].tauPeak, c.truth.tauPeakAt(sigma), 0.03 * c.truth.tauPeakAt(sigma)) << i;
    }
    EXPECT_NEAR(loci[0].preshear.tau, c.truth.tauPre, 0.03 * c.truth.tauPre);
    EXPECT_NEAR(evaluateLocus(loci[0]).locus.slope, c.truth.slope, 0.06);
  }
}
