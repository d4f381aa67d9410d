// SPDX-License-Identifier: Apache-2.0
// Shear tests as calibration conditions: what a ring shear export contributes (tau_pre and the
// peaks, and the whole curve's misfit, with their noise), the config's "shear" section, and the twin simulating the measured
// condition (its own export read back as a measurement lands within the noise of itself).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "libanalysis/calibration/Calibration.h"
#include "libanalysis/calibration/CalibrationConfig.h"
#include "libanalysis/shear/ShearExportWriter.h"
#include "tests/libanalysis/twin/SmallShearCell.h"
#include "tests/support/TestFolder.h"

using namespace powdertwin;
using namespace powdertwin::calibration;
namespace fs = std::filesystem;

namespace {
const fs::path kExport = fs::path(POWDERTWIN_SOURCE_DIR) / "data/shear/nmc622-old_04kPa_r1.txt";

// The small cell of the twin's tests, on a shorter protocol still.
twin::ShearCellSetup smallCell() {
  twin::ShearCellSetup s = twintest::smallCell();
  s.preshearMax = 0.8;
  s.shearMax = 0.5;
  return s;
}
}  // namespace

TEST(ShearCondition, AnExportGivesTauPreAndEveryPeakWithTheirNoise) {
  const ShearCondition c(kExport, twin::ShearCellSetup{});
  const auto& obs = c.observations();
  ASSERT_GE(obs.size(), 4u);
  EXPECT_EQ(obs[0].name, "tau_pre");
  EXPECT_EQ(obs[1].name, "tau_peak_1");
  for (std::size_t k = 0; k + 1 < obs.size(); ++k) {
    EXPECT_EQ(obs[k].group, "shear");
    EXPECT_GT(obs[k].measured, 0.0);
    EXPECT_GE(obs[k].noise, 0.03 * obs[k].measured - 1e-9);
  }
  // The whole curve: a distance whose noise is what a repeat of the test would show, a few per
  // cent of the curve's spread.
  const Observation& curve = obs.back();
  EXPECT_EQ(curve.name, "curve_misfit");
  EXPECT_EQ(curve.group, "shear_curve");
  EXPECT_TRUE(curve.distance);
  EXPECT_GT(curve.noise, 0.01);
  EXPECT_LT(curve.noise, 0.5);
  // The twin runs at the measurement's loads.
  EXPECT_NEAR(c.setup().sigmaPre, 4000.0, 400.0);
  ASSERT_EQ(c.setup().fractions.size(), obs.size() - 2);
  for (std::size_t k = 1; k < c.setup().fractions.size(); ++k) EXPECT_GT(c.setup().fractions[k], c.setup().fractions[k - 1]);
  EXPECT_EQ(c.kind(), "shear");
}

TEST(ShearCondition, TheConfigsShearSectionMakesShearConditions) {
  const fs::path dir = powdertwin::testing::testFolder();
  const fs::path config = dir / "calibrate.json";
  std::ofstream(config) << R"({"shear": {"exports": [")" << kExport.string()
                        << R"("], "cell": {"particles": 1500, "wall_height": "0.02 m"}},
                            "free": {"static_friction": [0.3, 0.9]}, "budget": 8, "weights": {"shear_curve": 2}})";
  const CalibrationConfig cfg = readCalibrationConfig(config, true);
  EXPECT_EQ(cfg.shearCell.particles, 1500);
  EXPECT_DOUBLE_EQ(cfg.weights.at("shear_curve"), 2.0);
  EXPECT_DOUBLE_EQ(cfg.weights.at("shear"), 1.0);
  const CalibrationProblem p = problemOf(cfg);
  ASSERT_EQ(p.conditions.size(), 1u);
  EXPECT_EQ(p.conditions[0]->kind(), "shear");
  const auto* s = dynamic_cast<const ShearCondition*>(p.conditions[0].get());
  ASSERT_NE(s, nullptr);
  EXPECT_DOUBLE_EQ(s->setup().wallHeight, 0.02);
}

TEST(ShearCondition, TheTwinReproducesItsOwnMeasurementWithinTheNoise) {
  params::ParameterSet set = params::plainModel();
  set.wall.staticFriction = set.wall.dynamicFriction = 0.5;
  const twin::ShearTwinResult measured = twin::runShearTwin(set, smallCell());
  const fs::path file = powdertwin::testing::testFolder() / "twin.txt";
  shear::ExportStyle style = shear::englishTabStyle();
  style.lidHeight = style.phaseColumn = style.shearArea = true;
  std::ofstream(file) << shear::writeShearSeries(measured.series, style);
  const ShearCondition c(file, smallCell());
  ASSERT_EQ(c.observations().size(), 4u);
  EXPECT_DOUBLE_EQ(c.setup().sigmaPre, 3000.0) << "the twin is set to the load the measurement was set to";
  const Simulated sim = c.simulate(set, 2, nullptr);
  ASSERT_EQ(sim.values.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    const Observation& o = c.observations()[k];
    ASSERT_TRUE(std::isfinite(sim.values[k])) << o.name;
    EXPECT_LT(std::abs(sim.values[k] - o.measured), 2.0 * o.noise) << o.name << ": " << sim.values[k] << " vs " << o.measured;
  }
  std::printf("curve: R^2 %.3f, misfit %.3f (noise %.3f)\n", sim.detail["curve"]["r2"].get<double>(), sim.values[3],
              c.observations()[3].noise);
  // A twin of a much less frictional powder is far from the measurement over the whole curve
  // (a small cell's curve is noisy: its own repeat misfits by about one noise unit).
  params::ParameterSet other = set;
  other.particleParticle.staticFriction = other.particleParticle.dynamicFriction = 0.1;
  const Simulated off = c.simulate(other, 2, nullptr);
  EXPECT_GT(off.values[3], sim.values[3] + 2.0 * c.observations()[3].noise)
      << "misfit " << off.values[3] << " with particle friction 0.1";
}

TEST(ShearCondition, AVariantComparesTheCurvesShapeOrPoursAnotherBed) {
  const ShearCondition c(kExport, twin::ShearCellSetup{});
  EXPECT_TRUE(c.variantKey().empty());
  const auto names = c.shapeObservations();
  ASSERT_EQ(names.back(), "peak_steady_ratio");
  ConditionVariant v;
  v.observations = names;
  const auto shape = c.variant(v);
  ASSERT_EQ(shape->observations().size(), names.size());
  for (const auto& o : shape->observations())
    if (o.group == "shear_shape") {
      EXPECT_TRUE(std::isfinite(o.measured)) << o.name;
      EXPECT_GT(o.noise, 0.0) << o.name;
    }
  EXPECT_FALSE(shape->variantKey().empty());  // another cache key, the same label
  EXPECT_EQ(shape->label(), c.label());
  ConditionVariant seed;
  seed.seed = c.seed() + 1;
  const auto other = c.variant(seed);
  EXPECT_EQ(other->seed(), c.seed() + 1);
  EXPECT_NE(calibration::simulationKey(params::plainModel(), *other), calibration::simulationKey(params::plainModel(), c));
  ConditionVariant bad;
  bad.observations = {"no_such"};
  EXPECT_THROW(c.variant(bad), std::invalid_argument);
}
