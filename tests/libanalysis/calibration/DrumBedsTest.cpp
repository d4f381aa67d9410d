// SPDX-License-Identifier: Apache-2.0
// The beds a calibration's drum simulations start from (DrumBeds.h), on the GranuDrum's bundled
// photographs with a small bed (400 spheres of 4 mm, short runs): one settled bed for every
// speed, a steady bed per speed that later candidates and a held-out speed start from, kept in
// a folder where a resumed calibration finds them and gives the numbers the first run gave; and
// a run from a bed at rest whose recording drifts turning that recording into spin-up.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>

#include "libanalysis/calibration/Condition.h"
#include "libanalysis/params/ParameterNames.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libanalysis/twin/Instrument.h"

using namespace powdertwin;
using namespace powdertwin::calibration;
namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(POWDERTWIN_SOURCE_DIR) / "data" / "granudrum";
constexpr double kDt = 3.5e-5;  // s, 18 % of the 4 mm spheres' Rayleigh time

struct TempFolder {
  fs::path path;
  TempFolder() {
    std::string pattern = (fs::temp_directory_path() / "powdertwin-drum-beds-test-XXXXXX").string();
    path = mkdtemp(pattern.data());
  }
  ~TempFolder() {
    if (::testing::Test::HasFailure())
      std::fprintf(stderr, "the test's files are kept in %s\n", path.c_str());
    else
      fs::remove_all(path);
  }
};

params::ParameterSet smallSet(double mu) {
  params::ParameterSet s = params::readParameterSet(kData / "mcc-start.json");
  s.particles.sizes = {{0.004, 1.0}};
  return params::withParameters(s, {{"static_friction", mu}, {"dynamic_friction", mu}, {"wall_friction", mu},
                                    {"wall_dynamic_friction", mu}});
}

twin::DrumConditions smallDrum() {
  twin::DrumConditions c = twin::withInstrument({}, twin::instrument("granudrum"));
  c.particles = 400;
  c.spinUp = 0.3;
  c.record = 0.05;
  c.fps = 100;
  c.timeStep = kDt;
  c.settleTime = 0.2;
  return c;
}

std::shared_ptr<DrumCondition> photograph(int rpm, const std::shared_ptr<DrumBeds>& beds, std::vector<double> from = {}) {
  return std::make_shared<DrumCondition>(kData / ("gd_nature_" + std::to_string(rpm) + "rpm_averaged.bmp"), rpm,
                                         smallDrum(), exchange::Backend{}, 0.1, beds, std::move(from));
}

int files(const fs::path& dir, const std::string& prefix) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename().string().rfind(prefix, 0) == 0;
  return n;
}

}  // namespace

TEST(DrumBeds, SettledOnceSteadyPerSpeedHeldOutFromTheNearestAndResumed) {
  TempFolder dir;
  const fs::path folder = dir.path / "beds";
  Simulated again;
  {
    auto beds = std::make_shared<DrumBeds>(folder, 1);
    beds->setOwner("calibration A");
    const auto at15 = photograph(15, beds), at45 = photograph(45, beds);
    const auto at30 = photograph(30, beds, {15, 45});
    // The first simulation at each speed: from the one settled bed, the whole spin-up.
    const Simulated first15 = at15->simulate(smallSet(0.6), 1, nullptr);
    EXPECT_EQ(first15.detail["started_from"], "settled bed");
    EXPECT_EQ(first15.detail["steady_bed"], "made");
    EXPECT_EQ(first15.detail["steps"]["settling"], 0);  // settled by the store, not by the run
    EXPECT_EQ(first15.detail["steps"]["spin_up"], std::llround(0.3 / kDt));
    const double settled = beds->settlingParticleSteps();
    EXPECT_GT(settled, 0.0);
    const Simulated first45 = at45->simulate(smallSet(0.6), 1, nullptr);
    EXPECT_EQ(first45.detail["started_from"], "settled bed");
    EXPECT_DOUBLE_EQ(beds->settlingParticleSteps(), settled);  // not settled again
    EXPECT_EQ(files(folder, "settled-"), 1);
    EXPECT_EQ(files(folder, "steady-15rpm-"), 1);
    EXPECT_EQ(files(folder, "steady-45rpm-"), 1);
    // A later candidate at 15 rpm: from that speed's steady bed, a short spin-up.
    again = at15->simulate(smallSet(0.4), 1, nullptr);
    EXPECT_EQ(again.detail["started_from"], "steady bed");
    EXPECT_EQ(again.detail["steady_bed"], "reused");
    EXPECT_GE(again.detail["steps"]["spin_up"].get<long>(), std::llround(0.1 / kDt));
    // A held-out speed: from the nearest fitted speed's steady bed by speed ratio (45/30 < 30/15).
    const Simulated held = at30->simulate(smallSet(0.4), 1, nullptr);
    EXPECT_EQ(held.detail["started_from"], "steady bed at 45 rpm");
    ASSERT_EQ(held.values.size(), at30->observations().size());
    for (double v : held.values) EXPECT_TRUE(std::isfinite(v));
  }
  // A resumed calibration: the beds in the folder, the same numbers as before.
  {
    auto beds = std::make_shared<DrumBeds>(folder, 1);
    beds->setOwner("calibration A");
    const Simulated resumed = photograph(15, beds)->simulate(smallSet(0.4), 1, nullptr);
    EXPECT_EQ(resumed.detail["started_from"], "steady bed");
    EXPECT_EQ(resumed.values, again.values);
    EXPECT_DOUBLE_EQ(beds->settlingParticleSteps(), 0.0);
  }
  // Another calibration in the same folder does not take them.
  {
    auto beds = std::make_shared<DrumBeds>(folder, 1);
    beds->setOwner("calibration B");
    const Simulated other = photograph(15, beds)->simulate(smallSet(0.4), 1, nullptr);
    EXPECT_EQ(other.detail["started_from"], "settled bed");
    EXPECT_GT(beds->settlingParticleSteps(), 0.0);
  }
}

// A bed at rest put straight into the recording at 45 rpm: its surface is still rising, the
// recording drifts and becomes spin-up, until the bed is steady or the whole spin-up is spent.
TEST(DrumBeds, ADriftingRecordingTurnsIntoSpinUp) {
  TempFolder dir;
  const params::ParameterSet set = smallSet(0.6);
  twin::DrumConditions c = smallDrum();
  c.rpm = 45;
  c.spinUp = 0.4;
  c.record = 0.05;
  DrumBeds beds(dir.path, 1);
  const fs::path settled = beds.settled(set, c, nullptr);
  const auto run = [&](bool untilSteady) {
    twin::DrumTwinHooks hooks;
    hooks.resume = [&](dem::DrumScene& scene) {
      scene.sim.loadCheckpoint(settled);
      dem::startRotation(scene, 45);
      return twin::DrumRunPoint{"recording", 0};  // no spin-up at all
    };
    hooks.recordUntilSteady = untilSteady;
    return twin::runDrumTwin(set, c, twin::conditionsCamera(c), hooks);
  };
  const twin::DrumTwinResult once = run(false);
  EXPECT_EQ(once.recordings, 1);
  EXPECT_FALSE(once.drift.steady) << drum::toJson(once.drift).dump();
  const twin::DrumTwinResult until = run(true);
  EXPECT_GT(until.recordings, 1);
  EXPECT_EQ(until.spinUpSteps, (until.recordings - 1) * std::llround(c.record / c.timeStep));
  // Never beyond the whole spin-up: the recordings that became spin-up fit into it.
  EXPECT_LE(until.spinUpSteps, std::llround(c.spinUp / c.timeStep));
  EXPECT_TRUE(until.drift.steady || until.spinUpSteps + std::llround(c.record / c.timeStep) > std::llround(c.spinUp / c.timeStep));
}
