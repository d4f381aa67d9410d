// SPDX-License-Identifier: Apache-2.0
// The loop adds no bias of its own on footage it did not draw: the bundled control lab-i (the
// plain model's LIGGGHTS runs drawn by tools/recipes/drum/render_drum_dump.py, written apart from
// the twin's camera: a dark glossy bed on a back light with vignetting, a 4 px dark rim, blur and
// noise, another image size and drum position) is measured and the starting model, the
// parameters LIGGGHTS ran with, is simulated at every speed as `powdertwin diagnose` does. Its
// objective must lie within the noise band N + 2 sqrt(2N) and no feature of any speed beyond
// three noise units. Reduced length in CI (0.7 s spin-up, 0.6 s recorded, as the diagnosis
// tests); the full-length figures, and those of lab-j, are in docs/diagnosis.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <string>
#include <vector>

#include "libanalysis/calibration/Calibration.h"
#include "libanalysis/calibration/CalibrationConfig.h"

using namespace powdertwin;
namespace fs = std::filesystem;

namespace {

void expectStartModelWithinTheNoise(const std::string& set) {
  const fs::path config = fs::path(POWDERTWIN_SOURCE_DIR) / "data" / "drum" / ("lab-" + set + ".json");
  calibration::CalibrationConfig c = calibration::readCalibrationConfig(config, false);
  c.drum.spinUp = 0.7;
  c.drum.record = 0.6;
  calibration::CalibrationProblem problem = calibration::problemOf(c);
  problem.free.clear();
  const params::ParameterSet start = calibration::candidateSet(problem, {});
  // Two simulations at a time, one engine thread each.
  std::vector<std::future<calibration::Simulated>> runs;
  std::vector<calibration::Simulated> simulated(problem.conditions.size());
  for (std::size_t k = 0; k < problem.conditions.size(); k += 2) {
    runs.clear();
    for (std::size_t j = k; j < std::min(k + 2, problem.conditions.size()); ++j)
      runs.push_back(std::async(std::launch::async, [&, j] { return problem.conditions[j]->simulate(start, 1, nullptr); }));
    for (std::size_t j = 0; j < runs.size(); ++j) simulated[k + j] = runs[j].get();
  }
  std::vector<std::vector<double>> values, noise;
  int observations = 0;
  for (std::size_t k = 0; k < problem.conditions.size(); ++k) {
    const auto& obs = problem.conditions[k]->observations();
    ASSERT_EQ(simulated[k].values.size(), obs.size()) << problem.conditions[k]->label();
    values.push_back(simulated[k].values);
    noise.push_back(simulated[k].noise);
    observations += static_cast<int>(obs.size());
    for (std::size_t o = 0; o < obs.size(); ++o) {
      const double v = simulated[k].values[o];
      const double z = obs[o].distance ? v / obs[o].noise
                                       : (v - obs[o].measured) / std::hypot(obs[o].noise, simulated[k].noise[o]);
      std::printf("[lab-%s] %-24s %-14s measured %9.5f simulated %9.5f z %+6.2f\n", set.c_str(),
                  problem.conditions[k]->label().c_str(), obs[o].name.c_str(), obs[o].measured, v, z);
      EXPECT_LT(std::abs(z), 3.0) << problem.conditions[k]->label() << " " << obs[o].name;
    }
  }
  const double objective = calibration::objectiveOf(problem, values, noise, nullptr);
  const double band = observations + 2.0 * std::sqrt(2.0 * observations);
  std::printf("[lab-%s] starting model: objective %.2f for %d observations, noise band %.1f\n", set.c_str(), objective,
              observations, band);
  EXPECT_LE(objective, band);
}

}  // namespace

TEST(StartModelOnIndependentControls, DarkGlossyBedWithVignetting) { expectStartModelWithinTheNoise("i"); }

