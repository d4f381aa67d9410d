// SPDX-License-Identifier: Apache-2.0
// The closed loop on data made by an independent engine: the bundled drum sets (LIGGGHTS runs
// rendered as lab footage by a renderer that is not the twin's camera, data/drum/README.md).
// On a set with an effect the starting model lacks the diagnosis must name it and cut the error
// to a third or less; on the control it must name none; both hold for a second pouring seed of
// the same sets (lab-a-s49979693, lab-c-s49979693). The expectations are stated here, not read
// from the data. CI runs the twin at reduced length (0.7 s spin-up, 0.6 s recorded);
// the full-length figures for every set are in docs/diagnosis.md (tools/bench/diagnosis_bench.sh).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "libanalysis/calibration/CalibrationConfig.h"
#include "libanalysis/diagnosis/Diagnosis.h"

using namespace powdertwin;
namespace fs = std::filesystem;

namespace {

diagnosis::DiagnosisResult diagnoseSet(const std::string& set) {
  const fs::path config = fs::path(POWDERTWIN_SOURCE_DIR) / "data" / "drum" / ("lab-" + set + ".json");
  calibration::CalibrationConfig c = calibration::readCalibrationConfig(config, false);
  // Reduced length in CI: 0.7 s of spin-up (the bed flows steadily after a quarter turn at
  // 44 rpm) and 0.6 s recorded, of the videos' 1.0 s and 1.6 s.
  c.drum.spinUp = 0.7;
  c.drum.record = 0.6;
  const calibration::CalibrationProblem problem = calibration::problemOf(c);
  diagnosis::DiagnosisOptions options;
  options.parallel = 2;
  options.log = [&set](const std::string& s) { std::printf("[lab-%s] %s\n", set.c_str(), s.c_str()); };
  const diagnosis::DiagnosisResult r = diagnosis::diagnose(problem, options);
  std::printf("[lab-%s] effect %s, error %.2f -> %.2f %% of R, %d simulations in %.0f s\n", set.c_str(),
              r.effect.c_str(), r.errorBefore, r.errorAfter, r.simulations, r.wallSeconds);
  return r;
}

}  // namespace

namespace {

// The effect named, the error cut to a third or less, and its one parameter fitted between lo and
// hi (around the value the LIGGGHTS runs were made with, data/drum/README.md's last section).
void expectEffectFound(const std::string& set, const char* effect, const char* parameter, double lo, double hi) {
  const diagnosis::DiagnosisResult r = diagnoseSet(set);
  EXPECT_EQ(r.effect, effect) << r.verdict;
  EXPECT_LE(r.errorAfter, r.errorBefore / 3.0);
  EXPECT_GT(r.errorBefore, 2.0);  // the effect moves the bed clearly beyond the noise
  ASSERT_FALSE(r.candidates.empty());
  const auto& best = r.candidates.front();
  ASSERT_EQ(best.estimates.size(), 1u);
  EXPECT_EQ(best.estimates[0].name, parameter);
  EXPECT_GT(best.estimates[0].value, lo);
  EXPECT_LT(best.estimates[0].value, hi);
}

void expectRollingResistanceFound(const std::string& set) {
  expectEffectFound(set, "rolling_resistance", "rolling_friction", 0.1, 0.3);
}

void expectNoEffect(const std::string& set) {
  const diagnosis::DiagnosisResult r = diagnoseSet(set);
  EXPECT_EQ(r.effect, "none") << r.verdict;
  EXPECT_LT(r.errorAfter, 2.0);
}

}  // namespace

TEST(DiagnosisOnBundledSets, NamesTheMissingEffectAndCutsTheError) { expectRollingResistanceFound("a"); }

TEST(DiagnosisOnBundledSets, NamesNoEffectOnTheControl) { expectNoEffect("c"); }

TEST(DiagnosisOnBundledSets, NamesAirDragOnTheSetWithDrag) { expectEffectFound("b", "air_drag", "drag_alpha", 150.0, 250.0); }

// The same sets poured with another seed: the outcome is the physics', not one bed's.
TEST(DiagnosisOnBundledSets, NamesTheMissingEffectOnAnotherSeed) { expectRollingResistanceFound("a-s49979693"); }

TEST(DiagnosisOnBundledSets, NamesNoEffectOnTheControlOfAnotherSeed) { expectNoEffect("c-s49979693"); }
