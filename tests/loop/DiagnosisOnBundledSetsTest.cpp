// SPDX-License-Identifier: Apache-2.0
// The closed loop on data made by an independent engine: the bundled sets (LIGGGHTS runs of the
// drum rendered as lab footage by a renderer that is not the twin's camera; data/drum/README.md).
// What each set holds is stated here, not read from the data:
//   lab-a, lab-a-s49979693  one effect: rolling resistance (two pouring seeds)
//   lab-b                   one effect: air drag
//   lab-c, lab-c-s49979693  the control: the plain model the twin starts from
//   lab-d                   two effects at once: air drag and rolling resistance
//   lab-e                   the plain model with about 10 % more powder than the config says
//   lab-f                   an effect the library lacks (a wide size distribution)
// A set with effects must have them named (two joined with "+"), the error cut to a third or
// less; the control none; the fill set must not be blamed on cohesion or rolling resistance;
// the set outside the library must give "unexplained" or name nothing. Every three-speed drum
// diagnosis reports its held-out error. The drum twin runs at reduced length (0.7 s spin-up,
// 0.6 s recorded); CI runs only the control, the rest carry the ctest label `long`.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "libanalysis/calibration/CalibrationConfig.h"
#include "libanalysis/diagnosis/Diagnosis.h"
#include "libanalysis/params/ParameterNames.h"

using namespace powdertwin;
namespace fs = std::filesystem;

namespace {

struct Run {
  std::string set;
  double startFriction = 0.0;  // 0: the config's start
};

diagnosis::DiagnosisResult diagnoseSet(const Run& run) {
  const fs::path config = fs::path(POWDERTWIN_SOURCE_DIR) / "data" / "drum" / ("lab-" + run.set + ".json");
  calibration::CalibrationConfig c = calibration::readCalibrationConfig(config, false);
  // Reduced length: 0.7 s of spin-up (the bed flows steadily after a quarter turn at 44 rpm)
  // and 0.6 s recorded, of the videos' 1.0 s and 1.6 s.
  c.drum.spinUp = 0.7;
  c.drum.record = 0.6;
  if (run.startFriction > 0.0) c.start = params::withParameters(c.start, {{"static_friction", run.startFriction}});
  const calibration::CalibrationProblem problem = calibration::problemOf(c);
  diagnosis::DiagnosisOptions options;
  options.parallel = 2;
  options.log = [&run](const std::string& s) { std::printf("[lab-%s] %s\n", run.set.c_str(), s.c_str()); };
  const diagnosis::DiagnosisResult r = diagnosis::diagnose(problem, options);
  std::printf("[lab-%s] effect %s (%s), error %.2f -> %.2f %% of R (held out %.2f), %d simulations in %.0f s\n",
              run.set.c_str(), r.effect.c_str(), r.verdict.c_str(), r.errorBefore, r.errorAfter, r.errorHeldOut,
              r.simulations, r.wallSeconds);
  return r;
}

const diagnosis::CandidateScore* chosen(const diagnosis::DiagnosisResult& r) {
  for (const auto& c : r.candidates)
    if (c.effect == r.effect) return &c;
  return nullptr;
}

double estimateOf(const diagnosis::CandidateScore& c, const std::string& parameter) {
  for (const auto& e : c.estimates)
    if (e.name == parameter) return e.value;
  return NAN;
}

// The effect(s) named, the error cut to a third or less, held out too within reach, and each
// effect's parameter fitted near the value the LIGGGHTS runs were made with (given per test).
void expectEffects(const Run& run, const std::string& effect,
                   const std::vector<std::tuple<const char*, double, double>>& parameters) {
  const diagnosis::DiagnosisResult r = diagnoseSet(run);
  ASSERT_EQ(r.effect, effect) << r.verdict;
  EXPECT_GT(r.errorBefore, 2.0);  // the effect moves the bed clearly beyond the noise
  EXPECT_LE(r.errorAfter, r.errorBefore / 3.0);
  ASSERT_TRUE(std::isfinite(r.errorHeldOut));
  EXPECT_LE(r.errorHeldOut, r.errorBefore / 2.0);  // a condition left out is predicted by the others
  const auto* c = chosen(r);
  ASSERT_NE(c, nullptr);
  for (const auto& [parameter, lo, hi] : parameters) {
    const double v = estimateOf(*c, parameter);
    EXPECT_GT(v, lo) << parameter;
    EXPECT_LT(v, hi) << parameter;
  }
}

void expectNoEffect(const Run& run) {
  const diagnosis::DiagnosisResult r = diagnoseSet(run);
  EXPECT_EQ(r.effect, "none") << r.verdict;
  EXPECT_LT(r.errorAfter, 2.0);
  EXPECT_TRUE(std::isfinite(r.errorHeldOut));
}

}  // namespace

TEST(DiagnosisOnBundledSets, NamesTheMissingEffectAndCutsTheError) {
  expectEffects({"a"}, "rolling_resistance", {{"rolling_friction", 0.1, 0.3}});
}

TEST(DiagnosisOnBundledSets, NamesNoEffectOnTheControl) { expectNoEffect({"c"}); }

TEST(DiagnosisOnBundledSets, NamesAirDragOnTheSetWithDrag) {
  expectEffects({"b"}, "air_drag", {{"drag_alpha", 150.0, 250.0}});
}

// The same sets poured with another seed: the outcome is the physics', not one bed's.
TEST(DiagnosisOnBundledSets, NamesTheMissingEffectOnAnotherSeed) {
  expectEffects({"a-s49979693"}, "rolling_resistance", {{"rolling_friction", 0.1, 0.3}});
}

TEST(DiagnosisOnBundledSets, NamesNoEffectOnTheControlOfAnotherSeed) { expectNoEffect({"c-s49979693"}); }

TEST(DiagnosisOnBundledSets, NamesBothEffectsOnTheSetWithTwo) {
  expectEffects({"d"}, "air_drag+rolling_resistance", {{"drag_alpha", 100.0, 300.0}, {"rolling_friction", 0.07, 0.25}});
}

// More powder than the config says: the bed's area is the particle count's doing.
TEST(DiagnosisOnBundledSets, BlamesNeitherCohesionNorRollingForAFillOff) {
  const diagnosis::DiagnosisResult r = diagnoseSet({"e"});
  EXPECT_TRUE(r.effect == "fill" || r.effect == "none") << r.effect << ": " << r.verdict;
  EXPECT_EQ(r.effect.find("cohesion"), std::string::npos);
  EXPECT_EQ(r.effect.find("rolling"), std::string::npos);
}

// An effect the library lacks: a wide size distribution instead of the model's 2 mm spheres.
TEST(DiagnosisOnBundledSets, NamesNothingWronglyOutsideTheLibrary) {
  const diagnosis::DiagnosisResult r = diagnoseSet({"f"});
  EXPECT_TRUE(r.effect == "unexplained" || r.effect == "none") << r.effect << ": " << r.verdict;
  if (r.effect == "unexplained") {
    EXPECT_FALSE(r.bestPartial.empty());
  }
}

// A start friction 20 % off the generator's 0.6: the verdicts stay right.
TEST(DiagnosisOnBundledSets, KeepsTheVerdictFromAStartFrictionOff) {
  expectEffects({"a", 0.48}, "rolling_resistance", {{"rolling_friction", 0.1, 0.3}});
}
TEST(DiagnosisOnBundledSets, KeepsTheControlFromAStartFrictionOff) { expectNoEffect({"c", 0.72}); }
