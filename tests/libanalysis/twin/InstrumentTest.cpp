// SPDX-License-Identifier: Apache-2.0
// The instrument table: the presets as the instruments are, chosen by name, overridden by what is
// given after them.
#include <gtest/gtest.h>

#include "libanalysis/common/InputError.h"
#include "libanalysis/twin/DrumTwin.h"
#include "libanalysis/twin/Instrument.h"

using namespace powdertwin;

TEST(Instrument, TheGranuDrumPreset) {
  const twin::Instrument& g = twin::instrument("granudrum");
  EXPECT_DOUBLE_EQ(g.radius, 0.042);
  EXPECT_DOUBLE_EQ(g.length, 0.020);
  EXPECT_TRUE(g.endWallsTurn);
  EXPECT_TRUE(g.clockwise);
  EXPECT_TRUE(g.photographs);
  EXPECT_EQ(g.camera.image, cv::Size(406, 406));
  EXPECT_NEAR(1e3 * g.camera.drumRadiusM / g.camera.drumRadiusPx, 0.2069, 5e-5);  // mm per px
  EXPECT_DOUBLE_EQ(g.comparison.radiusSquaredFraction, 0.6);
  EXPECT_EQ(g.comparison.closingPx, 7);
  EXPECT_DOUBLE_EQ(g.comparison.photoThreshold, 30);
  EXPECT_DOUBLE_EQ(g.comparison.residenceThreshold, 10);
}

TEST(Instrument, ThePaperDrumIsTodaysDefault) {
  const twin::Instrument& p = twin::defaultInstrument();
  EXPECT_EQ(p.name, "paper-drum");
  const twin::DrumConditions c;
  EXPECT_EQ(c.instrument, p.name);
  EXPECT_DOUBLE_EQ(c.radius, p.radius);
  EXPECT_DOUBLE_EQ(c.length, p.length);
  EXPECT_EQ(twin::conditionsCamera(c).image, twin::defaultTwinCamera().image);
  EXPECT_DOUBLE_EQ(twin::conditionsCamera(c).drumRadiusPx, twin::defaultTwinCamera().drumRadiusPx);
  EXPECT_DOUBLE_EQ(p.comparison.radiusSquaredFraction, 1.0);
}

TEST(Instrument, ChosenByNameAndOverriddenAfter) {
  EXPECT_EQ(twin::findInstrument("lab-z"), nullptr);
  try {
    twin::instrument("lab-z");
    FAIL() << "an unknown instrument was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("paper-drum, granudrum"), std::string::npos) << e.what();
  }
  // A scene section: the preset first, the section's own keys over it.
  const nlohmann::json section = {{"instrument", "granudrum"}, {"length", "10 mm"}, {"particles", 5000}};
  const twin::DrumConditions c = twin::drumConditionsFromJson(JsonFields(section, "t.json", "scenes.drum"));
  EXPECT_EQ(c.instrument, "granudrum");
  EXPECT_DOUBLE_EQ(c.radius, 0.042);
  EXPECT_DOUBLE_EQ(c.length, 0.010);
  EXPECT_EQ(c.particles, 5000);
  // Written and read back the same.
  const twin::DrumConditions back = twin::drumConditionsFromJson(JsonFields(twin::toJson(c), "t.json"));
  EXPECT_EQ(twin::toJson(back), twin::toJson(c));
  // The engine's drum follows: an exact count, the end walls turning.
  const dem::DrumParameters p = twin::drumParameters(params::plainModel(), c);
  EXPECT_EQ(dem::drumParticleCount(p), 5000);
  EXPECT_TRUE(p.endWallsTurn);
  // The camera: the GranuDrum's, its metres per pixel those of the radius.
  EXPECT_EQ(twin::conditionsCamera(c).image, cv::Size(406, 406));
  try {
    twin::drumConditionsFromJson(JsonFields(nlohmann::json{{"instrument", "lab-z"}}, "t.json", "scenes.drum"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scenes.drum.instrument"), std::string::npos) << e.what();
  }
}
