// SPDX-License-Identifier: Apache-2.0
// The drum twin end to end: a parameter set in, frames of the virtual camera out, read by the
// same analysis as lab footage (in memory and through a video file).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "libanalysis/common/InputError.h"
#include "libanalysis/drum/DrumAnalysis.h"
#include "libanalysis/drum/VideoFileWriter.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libanalysis/twin/DrumTwin.h"
#include "tests/support/TestFolder.h"

using namespace powdertwin;
namespace fs = std::filesystem;

namespace {

twin::DrumConditions shortRun() {
  twin::DrumConditions c;
  c.length = 0.004;  // about 650 particles
  c.rpm = 60;
  c.settleTime = 0.1;
  c.spinUp = 0.25;
  c.record = 0.2;
  c.fps = 25;
  return c;
}

}  // namespace

TEST(DrumTwin, ParameterSetReachesTheEnginePerPair) {
  params::ParameterSet s = params::plainModel();
  s.particleParticle.rollingFriction = 0.2;
  s.wall = {0.4, 0.05, 0.01, 0.0, dem::RollingModel::CDT, 30.0};
  s.endWalls.staticFriction = s.endWalls.dynamicFriction = 0.02;
  s.drag.alphaCG = 80;
  s.drag.frame = params::AirFrame::Drum;
  s.particles.sizes = {{0.0018, 0.5}, {0.0022, 0.5}};
  twin::DrumConditions c = shortRun();
  c.length = 0.008;
  const dem::DrumParameters p = twin::drumParameters(s, c);
  EXPECT_EQ(p.particle.rollingFriction, 0.2);
  EXPECT_EQ(p.cylinder.staticFriction, 0.05);
  EXPECT_EQ(p.cylinder.dynamicFriction, 0.01);
  EXPECT_EQ(p.cylinder.cohesionEnergyDensity, 30.0);
  EXPECT_EQ(p.endWalls.staticFriction, 0.02);
  EXPECT_EQ(p.drag.alphaCG, 80);
  EXPECT_TRUE(p.airTurnsWithDrum);
  ASSERT_EQ(p.sizeClasses.size(), 2u);
  EXPECT_EQ(p.length, 0.008);
  // Equal mass fractions: more small spheres than large ones, in the ratio of their volumes.
  dem::DrumScene scene = dem::buildDrum(p);
  std::size_t small = 0;
  for (const auto& q : scene.sim.particles().positionRadius) small += q.w() < 0.001 ? 1 : 0;
  const double ratio = static_cast<double>(small) / static_cast<double>(scene.sim.particleCount() - small);
  EXPECT_NEAR(ratio, std::pow(2.2 / 1.8, 3), 0.05);
}

TEST(DrumTwin, ConditionsReadFromTheSceneSection) {
  params::ParameterSet s = params::plainModel();
  s.scenes["drum"] = {{"radius", "30 mm"}, {"rpm", 98}, {"spin_up", "1 s"}, {"fill", 0.4}};
  const twin::DrumConditions c = twin::drumConditions(s);
  EXPECT_DOUBLE_EQ(c.radius, 0.03);
  EXPECT_EQ(c.rpm, 98);
  EXPECT_EQ(c.spinUp, 1.0);
  EXPECT_EQ(c.fill, 0.4);
  const twin::DrumConditions back = twin::drumConditions(twin::withDrumConditions(s, c));
  EXPECT_EQ(back.radius, c.radius);
  EXPECT_EQ(back.record, c.record);
  s.scenes["drum"] = {{"radius", 0.03}};
  EXPECT_THROW(twin::drumConditions(s), InputError);  // no unit
  s.scenes["drum"] = {{"speed", 98}};
  try {
    twin::drumConditions(s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scenes.drum.speed"), std::string::npos) << e.what();
  }
}

TEST(DrumTwin, FramesOfTheVirtualCameraReadLikeLabFootage) {
  const fs::path dir = powdertwin::testing::testFolder();
  const drum::DrumCamera camera = twin::defaultTwinCamera();
  drum::VideoFileWriter video(dir / "twin.mp4", 25, camera.image, camera.colour);
  twin::DrumTwinHooks hooks;
  long seen = 0;
  hooks.onFrame = [&](const cv::Mat& frame, long index) {
    EXPECT_EQ(index, seen++);
    video.write(frame);
  };
  std::vector<double> states;
  hooks.stateInterval = 0.05;
  hooks.onState = [&](const dem::Snapshot& s) { states.push_back(s.time); };
  const twin::DrumTwinResult r = twin::runDrumTwin(params::plainModel(), shortRun(), camera, hooks);
  video.finish();
  EXPECT_EQ(r.frames, 6);  // 0, 0.04, ..., 0.2 s of the recorded part
  EXPECT_EQ(seen, 6);
  EXPECT_EQ(states.size(), 5u);  // every 0.05 s, both ends
  EXPECT_NEAR(states.back() - states.front(), 0.2, 1e-9);
  EXPECT_GT(r.particles, 500u);
  const drum::DrumAnalysis& a = r.analysis;
  EXPECT_EQ(a.frames, 6);
  EXPECT_GT(a.fillFraction, 0.4);
  EXPECT_LT(a.fillFraction, 0.75);
  EXPECT_LT(a.centroidR.x, -0.05);  // turning clockwise in the picture, the bed climbs on the left
  EXPECT_GT(a.angleDeg, 15.0);

  // The same frames through H.264 and the file reader: the same bed within a pixel.
  drum::DrumAnalysisOptions options;
  options.drum = camera.drum();
  const drum::DrumAnalysis fromFile = drum::analyzeDrum((dir / "twin.mp4").string(), options);
  EXPECT_EQ(fromFile.frames, 6);
  EXPECT_NEAR(fromFile.centroidPx.x, a.centroidPx.x, 1.0);
  EXPECT_NEAR(fromFile.centroidPx.y, a.centroidPx.y, 1.0);
  EXPECT_NEAR(fromFile.angleDeg, a.angleDeg, 1.5);
}

TEST(DrumTwin, MatchedCameraTakesTheLabGeometryAndPolarity) {
  drum::DrumAnalysis lab;
  lab.imageSize = {640, 480};
  lab.drum = {321.0, 242.5, 200.0};
  lab.darkBed = false;
  const drum::DrumCamera c = twin::matchedCamera(lab, 0.027);
  EXPECT_EQ(c.image, cv::Size(640, 480));
  EXPECT_EQ(c.centrePx, cv::Point2d(321.0, 242.5));
  EXPECT_EQ(c.drumRadiusPx, 200.0);
  EXPECT_GT(c.powderLevel, c.emptyLevel);  // a light bed, as the lab's
}

TEST(DrumTwin, RefusesWhatCannotRun) {
  twin::DrumConditions c = shortRun();
  c.timeStep = 1e-3;  // far beyond the Rayleigh limit
  EXPECT_THROW(twin::runDrumTwin(params::plainModel(), c, twin::defaultTwinCamera()), std::invalid_argument);
  c = shortRun();
  c.fps = 0;
  EXPECT_THROW(twin::runDrumTwin(params::plainModel(), c, twin::defaultTwinCamera()), std::invalid_argument);
}

// A bed handed in (as the LIGGGHTS cross-check does with LIGGGHTS' settled bed) replaces the
// settling: the run counts only its rotation steps, and the bed it turns is the one handed in.
TEST(DrumTwin, ASettledBedHandedInReplacesTheSettling) {
  twin::DrumConditions c = shortRun();
  c.spinUp = 0.05;
  c.record = 0.04;
  const params::ParameterSet set = params::plainModel();
  dem::DrumScene own = dem::buildDrum(twin::drumParameters(set, c));
  dem::settleDrum(own);
  const dem::Snapshot bed = own.sim.snapshot();

  twin::DrumTwinHooks hooks;
  int handedIn = 0;
  hooks.settled = [&](dem::DrumScene& scene) {
    ++handedIn;
    for (std::size_t i = 0; i < bed.position.size(); ++i)
      scene.sim.setParticleState(static_cast<std::int64_t>(i), bed.position[i], bed.velocity[i], bed.angularVelocity[i]);
  };
  const twin::DrumTwinResult given = twin::runDrumTwin(set, c, twin::defaultTwinCamera(), hooks);
  const twin::DrumTwinResult settled = twin::runDrumTwin(set, c, twin::defaultTwinCamera());
  EXPECT_EQ(handedIn, 1);
  EXPECT_EQ(given.steps, std::llround(c.spinUp / c.timeStep) + std::llround(c.record / c.timeStep));
  EXPECT_GT(settled.steps, given.steps);  // it settled as well
  // The same bed (only the engine's particle order differs): the same slope after 0.09 s.
  EXPECT_NEAR(given.analysis.angleDeg, settled.analysis.angleDeg, 1.0);
  EXPECT_NEAR(given.analysis.centroidR.x, settled.analysis.centroidR.x, 0.01);
  EXPECT_NEAR(given.analysis.centroidR.y, settled.analysis.centroidR.y, 0.01);
}
