// SPDX-License-Identifier: Apache-2.0
// The drum scene: contact properties per pair and the air frame reach the engine.
#include <gtest/gtest.h>

#include "libdem/core/Errors.h"
#include "libdem/scenes/DrumScene.h"

using namespace powdertwin::dem;

TEST(DrumScene, EveryPairHasItsOwnProperties) {
  DrumParameters p;
  p.length = 0.004;
  p.particle = {0.45, 0.6, 0.55, 0.1, RollingModel::EPSD2, 300.0};
  p.cylinder = {0.5, 0.05, 0.01, 0.0, RollingModel::EPSD2, 30.0};
  p.endWalls = {0.6, 0.02, 0.02, 0.0, RollingModel::CDT, 0.0};
  DrumScene scene = buildDrum(p);
  const MaterialTable& t = scene.sim.materials();
  const int particle = 0;
  const int cyl = scene.sim.wall(scene.cylinder).material;
  const int end = scene.sim.wall(scene.frontWall).material;
  EXPECT_EQ(t.pair(particle, particle).dynamicFriction, 0.55);
  EXPECT_EQ(t.pair(particle, particle).cohesionEnergyDensity, 300.0);
  EXPECT_EQ(t.pair(particle, cyl).staticFriction, 0.05);
  EXPECT_EQ(t.pair(particle, cyl).dynamicFriction, 0.01);
  EXPECT_EQ(t.pair(particle, cyl).cohesionEnergyDensity, 30.0);
  EXPECT_EQ(t.pair(particle, end).restitution, 0.6);
  EXPECT_EQ(scene.sim.wall(scene.backWall).material, end);
}

TEST(DrumScene, AirTurnsWithTheDrumOnlyWhenAsked) {
  DrumParameters p;
  p.length = 0.004;
  p.drag.alphaCG = 90;
  DrumScene lab = buildDrum(p);
  startRotation(lab, 60);
  EXPECT_EQ(lab.sim.settings().drag.airAngularVelocity.norm(), 0.0);
  p.airTurnsWithDrum = true;
  DrumScene turning = buildDrum(p);
  startRotation(turning, 60);
  EXPECT_NEAR(turning.sim.settings().drag.airAngularVelocity.y(), 2.0 * 3.14159265358979 * 60 / 60, 1e-12);
  EXPECT_EQ(turning.sim.settings().drag.airAngularVelocity,
            turning.sim.wall(turning.cylinder).motion.angularVelocity);
}

TEST(DrumScene, SizeClassesMustAddUp) {
  DrumParameters p;
  p.sizeClasses = {{0.002, 0.5}, {0.0025, 0.4}};
  EXPECT_THROW(validate(p), ParameterError);
  p.sizeClasses = {{0.002, 0.5}, {0.0025, 0.5}};
  EXPECT_NO_THROW(validate(p));
  EXPECT_GT(drumMeanParticleVolume(p), 3.14159 / 6 * 8e-9);
}
