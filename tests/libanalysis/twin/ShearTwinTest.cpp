// SPDX-License-Identifier: Apache-2.0
// The ring shear cell twin end to end: a parameter set and the tester's protocol in, a series
// out that the measurement's evaluation reads (in memory and through an RST-01 export).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "libanalysis/common/InputError.h"
#include "libanalysis/common/JsonFields.h"
#include "libanalysis/shear/ShearEvaluation.h"
#include "libanalysis/shear/ShearExportReader.h"
#include "libanalysis/shear/ShearExportWriter.h"
#include "libanalysis/twin/ShearTwin.h"
#include "libdem/core/Errors.h"
#include "tests/libanalysis/twin/SmallShearCell.h"

using namespace powdertwin;

namespace {

using twintest::smallCell;

params::ParameterSet material(double mu) {
  params::ParameterSet set = params::plainModel();
  set.name = "twin test";
  set.particleParticle.staticFriction = set.particleParticle.dynamicFriction = mu;
  set.wall.staticFriction = set.wall.dynamicFriction = 0.5;
  return set;
}

double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()); }

struct TwinRun {
  twin::ShearTwinResult result;
  std::vector<shear::EvaluatedLocus> loci;
};

const TwinRun& smallRun() {
  static const TwinRun run = [] {
    TwinRun r;
    r.result = twin::runShearTwin(material(0.6), smallCell());
    shear::ShearExport ex;
    ex.file = "twin";
    ex.metadata = r.result.series.metadata;
    ex.series = r.result.series;
    r.loci = shear::evaluateShearExport(ex);
    return r;
  }();
  return run;
}

}  // namespace

TEST(ShearTwin, SetupReadsAndWritesItsSceneSection) {
  twin::ShearCellSetup s = smallCell();
  s.fractions = {0.3, 0.5, 0.7};
  const auto j = twin::toJson(s);
  const twin::ShearCellSetup back = twin::shearCellSetupFromJson(JsonFields(j, "test", "scenes.shear_cell"));
  EXPECT_DOUBLE_EQ(back.innerRadius, s.innerRadius);
  EXPECT_DOUBLE_EQ(back.sigmaPre, s.sigmaPre);
  EXPECT_EQ(back.fractions, s.fractions);
  EXPECT_EQ(back.particles, s.particles);
  EXPECT_EQ(back.floorBars, 8);
  nlohmann::json bad = j;
  bad["sigma_pre"] = "4000";  // no unit
  EXPECT_THROW(twin::shearCellSetupFromJson(JsonFields(bad, "test", "scenes.shear_cell")), InputError);
  bad = j;
  bad["fraction"] = {0.5};  // a typo of "fractions"
  EXPECT_THROW(twin::shearCellSetupFromJson(JsonFields(bad, "test", "scenes.shear_cell")), InputError);
  bad = j;
  bad["fractions"] = {0.5, 1.2};
  EXPECT_THROW(twin::shearCellSetupFromJson(JsonFields(bad, "test", "scenes.shear_cell")), InputError);
}

TEST(ShearTwin, BadSetupsAreRefusedBeforeAnyStep) {
  twin::ShearCellSetup s = smallCell();
  s.outerRadius = 0.009;
  EXPECT_THROW(twin::runShearTwin(material(0.6), s), dem::ParameterError);
  s = smallCell();
  s.particles = 100000;  // does not fit below the walls
  EXPECT_THROW(twin::runShearTwin(material(0.6), s), dem::ParameterError);
  s = smallCell();
  s.timeStep = 2e-4;  // beyond the stability limit
  EXPECT_THROW(twin::runShearTwin(material(0.6), s), dem::ParameterError);
}

TEST(ShearTwin, AServoThatCannotReachItsLoadStopsTheRunSayingSo) {
  twin::ShearCellSetup s = smallCell();
  s.consolidation = 0.002;  // the lid cannot come down onto the bed in 2 ms
  try {
    twin::runShearTwin(material(0.6), s);
    FAIL() << "a lid that never reached its load went on to shear";
  } catch (const dem::ParameterError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("did not reach its load"), std::string::npos) << what;
    EXPECT_NE(what.find("of the 3000 Pa pre-shear stress"), std::string::npos) << what;
    EXPECT_NE(what.find("consolidation"), std::string::npos) << what;
  }
}

TEST(ShearTwin, ServoHoldsTheLoadAndPreshearsReachSteadyFlow) {
  const TwinRun& run = smallRun();
  const auto& series = run.result.series;
  ASSERT_GT(series.size(), 100u);
  ASSERT_EQ(run.result.preshears.size(), 3u);  // before each shear and a last one
  for (const auto& p : run.result.preshears) {
    EXPECT_TRUE(p.steady) << "pre-shear ending at " << p.end << " s drifted " << p.drift;
    // A bed of frictional spheres (mu 0.6) flows at tau / sigma of roughly 0.35-0.7.
    EXPECT_GT(p.tau / 3000.0, 0.3);
    EXPECT_LT(p.tau / 3000.0, 0.8);
  }
  // While pre-shearing, the servo holds sigma_pre on average within 3 %.
  std::vector<double> sigma;
  for (std::size_t i = 0; i < series.size(); ++i)
    if (series.phase[i] == shear::ShearPhase::PreShear && series.time[i] > run.result.preshears[0].start + 0.2)
      sigma.push_back(series.normalStress[i]);
  ASSERT_FALSE(sigma.empty());
  EXPECT_NEAR(mean(sigma), 3000.0, 90.0);
}

TEST(ShearTwin, TheMeasurementsEvaluationFindsEveryShearPoint) {
  const TwinRun& run = smallRun();
  ASSERT_EQ(run.loci.size(), 1u);
  const auto& r = run.loci[0].result;
  ASSERT_EQ(r.points.points.size(), 2u);
  EXPECT_NEAR(r.points.points[0].sigma, 1200.0, 120.0);
  EXPECT_NEAR(r.points.points[1].sigma, 2400.0, 240.0);
  // Incipient flow needs more shear stress under more load, and less than the pre-shear's.
  EXPECT_LT(r.points.points[0].tauPeak, r.points.points[1].tauPeak);
  EXPECT_LT(r.points.points[1].tauPeak, 1.1 * r.points.preshear.tau);
  // A locus of frictional spheres: slope between 0.3 and 0.9, no more than a little cohesion
  // (the plain model has none; an intercept of 15 % of tau_pre is within a DEM cell's scatter).
  EXPECT_GT(r.locus.slope, 0.3);
  EXPECT_LT(r.locus.slope, 0.9);
  EXPECT_LT(std::fabs(r.tauC), 0.15 * r.points.preshear.tau);
}

TEST(ShearTwin, ExportReadsBackToTheSamePoints) {
  const TwinRun& run = smallRun();
  shear::ExportStyle style = shear::englishTabStyle();
  style.lidHeight = true;
  style.phaseColumn = true;
  style.shearArea = true;
  const std::string text = shear::writeShearSeries(run.result.series, style);
  const shear::ShearExport ex = shear::parseShearExport(text, "twin.txt");
  ASSERT_EQ(ex.series.size(), run.result.series.size());
  const auto loci = shear::evaluateShearExport(ex);
  ASSERT_EQ(loci.size(), 1u);
  ASSERT_EQ(loci[0].result.points.points.size(), run.loci[0].result.points.points.size());
  for (std::size_t k = 0; k < loci[0].result.points.points.size(); ++k) {
    EXPECT_NEAR(loci[0].result.points.points[k].sigma, run.loci[0].result.points.points[k].sigma, 1.0);
    EXPECT_NEAR(loci[0].result.points.points[k].tauPeak, run.loci[0].result.points.points[k].tauPeak, 1.0);
  }
  EXPECT_NEAR(ex.metadata.shearArea.value_or(0.0), run.result.series.metadata.shearArea.value_or(-1.0), 1e-7);
}

TEST(ShearTwin, MoreFrictionGivesAHigherPreshearStress) {
  twin::ShearCellSetup s = smallCell();
  s.fractions = {0.6};
  s.preshearMax = 0.8;
  s.shearMax = 0.3;
  const auto slick = twin::runShearTwin(material(0.1), s);
  ASSERT_FALSE(slick.preshears.empty());
  // Mean over the first pre-shear's last window, compared with the mu = 0.6 run's.
  EXPECT_LT(slick.preshears[0].tau, 0.8 * smallRun().result.preshears[0].tau);
}
