// SPDX-License-Identifier: Apache-2.0
// Calibration's method on conditions whose response is known in closed form (the optimiser and
// its uncertainty are checked here; the twin-made and LIGGGHTS-made drum data are in
// tests/reference and tools/bench), and the config's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "libanalysis/calibration/Calibration.h"
#include "libanalysis/calibration/CalibrationConfig.h"
#include "libanalysis/calibration/DrumFeatures.h"
#include "libanalysis/calibration/QuadraticModel.h"
#include "libanalysis/calibration/SurfaceMinimiser.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/params/ParameterNames.h"
#include "tests/support/TestFolder.h"

using namespace powdertwin;
using namespace powdertwin::calibration;
namespace fs = std::filesystem;

namespace {

// Observations that depend on two parameters in a known way, with deterministic "noise" that
// depends on the parameters (as a seeded DEM run's does).
class AnalyticCondition : public Condition {
 public:
  AnalyticCondition(std::function<std::vector<double>(double, double)> f, std::vector<double> measured, double noise)
      : f_(std::move(f)) {
    for (std::size_t k = 0; k < measured.size(); ++k)
      obs_.push_back({"o" + std::to_string(k), "centroid", measured[k], noise, false});
  }
  std::string label() const override { return "analytic"; }
  std::string kind() const override { return "drum"; }
  const std::vector<Observation>& observations() const override { return obs_; }
  nlohmann::json simulationSetup() const override { return {{"analytic", setupTag}}; }
  Simulated simulate(const params::ParameterSet& s, int, const std::atomic<bool>*) const override {
    ++calls;
    const double a = s.particleParticle.rollingFriction, b = s.particleParticle.cohesionEnergyDensity;
    Simulated out;
    out.values = f_(a, b);
    if (unmeasurableLast) out.values.back() = std::nan("");
    std::mt19937_64 rng(static_cast<std::uint64_t>(std::llround(a * 1e6 + b * 1e3)));
    std::normal_distribution<double> jitter(0.0, obs_.front().noise * 0.5);
    for (double& v : out.values) v += jitter(rng);
    out.noise.assign(out.values.size(), obs_.front().noise * 0.5);
    return out;
  }
  mutable std::atomic<int> calls{0};
  int setupTag = 0;               // stands for the twin's set-up (spin-up, scene...)
  bool unmeasurableLast = false;  // the twin could not measure the last value (NaN)

 private:
  std::function<std::vector<double>(double, double)> f_;
  std::vector<Observation> obs_;
};

CalibrationProblem problemWith(std::shared_ptr<const Condition> c, std::vector<FreeParameter> free, int budget) {
  CalibrationProblem p;
  p.start = params::plainModel();
  p.conditions = {std::move(c)};
  p.free = std::move(free);
  p.budget = budget;
  return p;
}

}  // namespace

TEST(QuadraticModel, RecoversAParabolaAndItsGradient) {
  std::vector<std::vector<double>> u;
  std::vector<double> y;
  for (double a : {0.0, 0.3, 0.6, 1.0})
    for (double b : {0.0, 0.5, 1.0}) {
      u.push_back({a, b});
      y.push_back(1.0 + 2.0 * a - b + 3.0 * a * a + 0.5 * b * b + 0.7 * a * b);
    }
  const QuadraticModel m = QuadraticModel::fit(u, y, std::vector<double>(u.size(), 1.0));
  EXPECT_EQ(m.terms(), 6);
  EXPECT_NEAR(m.value({0.2, 0.4}), 1.0 + 0.4 - 0.4 + 0.12 + 0.08 + 0.056, 1e-10);
  const auto g = m.gradient({0.2, 0.4});
  EXPECT_NEAR(g[0], 2.0 + 6.0 * 0.2 + 0.7 * 0.4, 1e-9);
  EXPECT_NEAR(g[1], -1.0 + 0.4 + 0.7 * 0.2, 1e-9);
  EXPECT_EQ(QuadraticModel::termsFor(2, 3), 3);  // too few points: linear only
}

TEST(Calibration, OneParameterRecoveredWithinItsIntervalInFewSimulations) {
  // Two observations rising with mu_r (as the centroid and the angle do), truth mu_r = 0.27.
  const auto f = [](double a, double) { return std::vector<double>{0.2 * a + 0.1 * a * a, 30.0 + 20.0 * a}; };
  const auto truth = f(0.27, 0.0);
  auto c = std::make_shared<AnalyticCondition>(f, truth, 0.01);
  CalibrationOptions o;
  o.parallel = 2;
  const CalibrationResult r = calibrate(problemWith(c, {{"rolling_friction", 0.0, 0.6}}, 12), o);
  ASSERT_EQ(r.estimates.size(), 1u);
  const auto& e = r.estimates[0];
  EXPECT_LE(r.simulations, 12);
  EXPECT_LE(e.low, 0.27);
  EXPECT_GE(e.high, 0.27);
  EXPECT_NEAR(e.value, 0.27, 0.03);
  EXPECT_LT(e.high - e.low, 0.1);  // informative, not the whole range
  EXPECT_LT(r.objective, r.startObjective);
  EXPECT_DOUBLE_EQ(r.parameters.particleParticle.rollingFriction, e.value);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
}

TEST(Calibration, TwoParametersTheMeasurementsCannotTellApartAreFlagged) {
  // Both observations see only mu_r + k/1000: any pair on that line fits.
  const auto f = [](double a, double b) {
    const double s = a + b / 1000.0;
    return std::vector<double>{0.3 * s, 25.0 + 30.0 * s};
  };
  auto c = std::make_shared<AnalyticCondition>(f, f(0.2, 100.0), 0.01);
  CalibrationOptions o;
  o.parallel = 2;
  const CalibrationResult r =
      calibrate(problemWith(c, {{"rolling_friction", 0.0, 0.6}, {"cohesion_energy_density", 0.0, 600.0}}, 30), o);
  ASSERT_EQ(r.correlation.size(), 2u);
  EXPECT_LT(r.correlation[0][1], -0.9);  // raising one and lowering the other fits equally well
  bool flagged = false;
  for (const auto& w : r.warnings)
    flagged = flagged || (w.find("cannot be told apart") != std::string::npos &&
                          w.find("rolling_friction") != std::string::npos &&
                          w.find("drum video at another speed") != std::string::npos);
  EXPECT_TRUE(flagged) << (r.warnings.empty() ? "no warning" : r.warnings.front());
  EXPECT_LE(r.simulations, 30);
}

TEST(Calibration, ResumesFromItsHistoryWithoutSimulatingAgain) {
  const fs::path dir = powdertwin::testing::testFolder();
  const auto f = [](double a, double) { return std::vector<double>{0.2 * a, 30.0 + 20.0 * a}; };
  auto c = std::make_shared<AnalyticCondition>(f, f(0.4, 0.0), 0.01);
  CalibrationOptions o;
  o.parallel = 1;
  o.history = dir / "history.jsonl";
  const CalibrationResult first = calibrate(problemWith(c, {{"rolling_friction", 0.0, 0.6}}, 10), o);
  const int calls = c->calls;
  // A kill leaves a cut last line: the trials before it stand.
  { std::ofstream(o.history, std::ios::app) << "{\"index\": 99, \"x\": [0."; }
  const CalibrationResult again = calibrate(problemWith(c, {{"rolling_friction", 0.0, 0.6}}, 10), o);
  EXPECT_EQ(c->calls, calls);  // every trial came from the history
  EXPECT_EQ(again.resumed, static_cast<int>(first.trials.size()));
  EXPECT_EQ(again.simulations, 0);
  EXPECT_DOUBLE_EQ(again.estimates[0].value, first.estimates[0].value);
  // The cut line is gone, so trials appended later start on a line of their own.
  std::ifstream in(o.history);
  int lines = 0, trials = 0;
  for (std::string line; std::getline(in, line); ++lines) {
    nlohmann::json j;
    EXPECT_NO_THROW(j = nlohmann::json::parse(line)) << "line " << lines + 1 << ": " << line;
    trials += j.contains("index") ? 1 : 0;
  }
  EXPECT_EQ(trials, static_cast<int>(first.trials.size()));
  EXPECT_EQ(lines, 1 + 2 * trials);  // the header, then per trial its simulation and the trial
}

TEST(Calibration, HistoryOfAnotherSetUpIsNotTakenAndUnmeasuredValuesReadBack) {
  const fs::path dir = powdertwin::testing::testFolder();
  const auto f = [](double a, double) { return std::vector<double>{0.2 * a, 30.0 + 20.0 * a, 1.0}; };
  auto c = std::make_shared<AnalyticCondition>(f, f(0.4, 0.0), 0.01);
  c->unmeasurableLast = true;
  CalibrationOptions o;
  o.parallel = 1;
  o.history = dir / "history.jsonl";
  const CalibrationResult first = calibrate(problemWith(c, {{"rolling_friction", 0.0, 0.6}}, 8), o);
  // NaN was written as null and comes back as NaN, not as an error.
  const CalibrationResult same = calibrate(problemWith(c, {{"rolling_friction", 0.0, 0.6}}, 8), o);
  EXPECT_EQ(same.simulations, 0);
  ASSERT_FALSE(same.trials.empty());
  EXPECT_TRUE(std::isnan(same.trials.front().values[0].back()));
  // Another set-up of the twin (say a longer spin-up): the old trials do not apply.
  c->setupTag = 1;
  const int before = c->calls;
  const CalibrationResult other = calibrate(problemWith(c, {{"rolling_friction", 0.0, 0.6}}, 8), o);
  EXPECT_EQ(other.resumed, 0);
  EXPECT_EQ(c->calls - before, other.simulations);
  EXPECT_GT(other.simulations, 0);
}

TEST(DrumFeatures, BlockStandardErrorSeesCorrelatedNoise) {
  // A slow oscillation: neighbouring frames agree, so the plain standard error is too small.
  std::vector<double> v;
  for (int k = 0; k < 100; ++k) v.push_back(std::sin(k * 2.0 * M_PI / 50.0));
  const double block = blockStandardError(v, 5);
  double m = 0, s = 0;
  for (double x : v) m += x;
  m /= 100;
  for (double x : v) s += (x - m) * (x - m);
  const double naive = std::sqrt(s / 99 / 100);
  EXPECT_GT(block, naive);
}

TEST(CalibrationConfig, ErrorsNameTheKey) {
  const fs::path dir = powdertwin::testing::testFolder();
  const auto errorOf = [&](const std::string& text) {
    std::ofstream(dir / "c.json") << text;
    try {
      readCalibrationConfig(dir / "c.json", true);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::ofstream(dir / "v.mp4") << "x";
  EXPECT_NE(errorOf(R"({"free": {"rolling_friction": [0, 0.6]}})").find("give measurements"), std::string::npos);
  EXPECT_NE(errorOf(R"({"drum": {"videos": [{"file": "v.mp4"}]}, "free": {"rolling_friction": [0, 0.6]}})").find("drum.videos[0].rpm"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"drum": {"videos": [{"file": "nope.mp4", "rpm": 44}]}, "free": {"rolling_friction": [0, 0.6]}})").find("no such file"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"drum": {"videos": [{"file": "v.mp4", "rpm": 44}]}, "free": {"rolling": [0, 0.6]}})").find("'free.rolling': unknown parameter"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"drum": {"videos": [{"file": "v.mp4", "rpm": 44}]}, "free": {"rolling_friction": [0.6, 0]}})").find("lower bound"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"drum": {"videos": [{"file": "v.mp4", "rpm": 44}]}})").find("'free'"), std::string::npos);
  EXPECT_NE(errorOf(R"({"drum": {"videos": [{"file": "v.mp4", "rpm": 44}]}, "free": {"drag_alpha": [0, 200]}, "budgett": 3})").find("unknown key 'budgett'"),
            std::string::npos);
  // A name the system cannot even look up is a missing file too, not a crash of the reader.
  const std::string overlong(300, 'v');
  EXPECT_NE(errorOf(R"({"drum": {"videos": [{"file": ")" + overlong + R"(.mp4", "rpm": 44}]}, "free": {"drag_alpha": [0, 200]}})")
                .find("drum.videos[0].file': no such file"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"drum": {"videos": [{"file": "v.mp4", "rpm": 44}]}, "free": {"drag_alpha": [0, 200]}, "fixed": {"restitution": 1.5}})")
                .find("'fixed.restitution': 1.500000 lies outside"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"drum": {"videos": [{"file": "v.mp4", "rpm": 44}]}, "free": {"drag_alpha": [0, 200]}, "parallel": 4294967297})")
                .find("'parallel'"),
            std::string::npos);
}

TEST(Calibration, ANoiseModelAddsItsNoiseAndWhitensCorrelatedResiduals) {
  const auto f = [](double a, double) { return std::vector<double>{0.2 * a, 30.0 + 20.0 * a}; };
  auto c = std::make_shared<AnalyticCondition>(f, std::vector<double>{0.0, 30.0}, 0.3);
  CalibrationProblem p = problemWith(c, {{"rolling_friction", 0.0, 0.6}}, 6);
  const std::vector<std::vector<double>> values{{0.6, 30.8}}, none;
  EXPECT_NEAR(objectiveOf(p, values, none, nullptr), (0.36 + 0.64) / 0.09, 1e-9);
  // Extra noise 0.4 in quadrature (total 0.5) and a correlation 0.5 between the two: J is the
  // Mahalanobis distance d^T R^-1 d of d = (1.2, 1.6).
  Eigen::MatrixXd R(2, 2);
  R << 1.0, 0.5, 0.5, 1.0;
  p.noise = {ConditionNoise({0.4, 0.4}, R)};
  const double d0 = 1.2, d1 = 1.6;
  EXPECT_NEAR(objectiveOf(p, values, none, nullptr), (d0 * d0 - 2 * 0.5 * d0 * d1 + d1 * d1) / (1 - 0.25), 1e-9);
  EXPECT_THROW(ConditionNoise({0.1}, R), std::invalid_argument);  // one observation, a 2 x 2 correlation
}

TEST(Calibration, AJointFitStartsFromTheTrialsOfTheFitItExtends) {
  // The first fit frees mu_r only; the second adds k, starting from the first's trials: it
  // simulates only along k and still finds both.
  const auto f = [](double a, double b) { return std::vector<double>{0.3 * a + b / 2000.0, 25.0 + 30.0 * a, b / 100.0}; };
  auto c = std::make_shared<AnalyticCondition>(f, f(0.2, 300.0), 0.01);
  CalibrationOptions o;
  o.parallel = 2;
  const CalibrationProblem first = problemWith(c, {{"rolling_friction", 0.0, 0.6}}, 8);
  const CalibrationResult one = calibrate(first, o);
  CalibrationProblem second = problemWith(c, {{"rolling_friction", 0.0, 0.6}, {"cohesion_energy_density", 0.0, 600.0}}, 12);
  o.prior = embedTrials(one, first, second);
  EXPECT_EQ(o.prior.size(), one.trials.size());  // every earlier set is one of the joint fit's (k = 0)
  const int before = c->calls;
  const CalibrationResult both = calibrate(second, o);
  EXPECT_EQ(c->calls - before, both.simulations);
  EXPECT_LE(both.simulations, 12);
  EXPECT_EQ(both.trials.front().source, "prior");
  EXPECT_NEAR(both.estimates[1].value, 300.0, 40.0);
  EXPECT_NEAR(both.estimates[0].value, 0.2, 0.03);
  // The surface of the joint fit's trials on the condition gives the same estimate again.
  const auto x = surfaceOptimum(second, both.trials);
  EXPECT_NEAR(x[1], both.estimates[1].value, 40.0);
  // Trials of another set-up do not carry over.
  auto other = std::make_shared<AnalyticCondition>(f, f(0.2, 300.0), 0.01);
  other->setupTag = 1;
  EXPECT_TRUE(embedTrials(one, first, problemWith(other, second.free, 12)).empty());
}
