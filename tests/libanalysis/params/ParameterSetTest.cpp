// SPDX-License-Identifier: Apache-2.0
// The parameter set's one JSON form: units, validation messages that name the key, round trips.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "libanalysis/common/InputError.h"
#include "libanalysis/params/ParameterNames.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "tests/support/TestFolder.h"

using namespace powdertwin;
using nlohmann::json;

namespace {

std::string errorOf(const json& j) {
  try {
    params::parameterSetFromJson(j, "test.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ParameterSet, RoundTripKeepsEveryValue) {
  params::ParameterSet s = params::plainModel();
  s.name = "aged NMC-622, 4 kPa";
  s.particles.sizes = {{0.0018, 0.3}, {0.0022, 0.7}};
  s.particles.youngsModulus = 7.5e6;
  s.particleParticle = {0.45, 0.591, 0.577, 0.12, dem::RollingModel::CDT, 362.0};
  s.wall = {0.5, 0.05, 0.01, 0.0, dem::RollingModel::EPSD2, 30.0};
  s.drag.alphaCG = 90;
  s.drag.frame = params::AirFrame::Drum;
  s.provenance.measurements = {"a.txt", "b.mp4"};
  s.provenance.seed = 7;
  s.scenes["drum"] = {{"rpm", 98}};
  const json j = params::toJson(s);
  const params::ParameterSet r = params::parameterSetFromJson(j, "round-trip");
  EXPECT_EQ(r.name, s.name);
  ASSERT_EQ(r.particles.sizes.size(), 2u);
  EXPECT_EQ(r.particles.sizes[1].diameter, 0.0022);
  EXPECT_EQ(r.particles.sizes[0].massFraction, 0.3);
  EXPECT_EQ(r.particles.youngsModulus, 7.5e6);
  EXPECT_EQ(r.particleParticle.dynamicFriction, 0.577);
  EXPECT_EQ(r.particleParticle.rolling, dem::RollingModel::CDT);
  EXPECT_EQ(r.particleParticle.cohesionEnergyDensity, 362.0);
  EXPECT_EQ(r.wall.dynamicFriction, 0.01);
  EXPECT_EQ(r.wall.cohesionEnergyDensity, 30.0);
  EXPECT_EQ(r.drag.frame, params::AirFrame::Drum);
  EXPECT_EQ(r.provenance.measurements, s.provenance.measurements);
  EXPECT_EQ(*r.provenance.seed, 7u);
  EXPECT_EQ(r.scenes["drum"]["rpm"], 98);
  EXPECT_EQ(params::toJson(r), j);  // and writing it again gives the same text
}

TEST(ParameterSet, UnitsAreConvertedToSi) {
  const json j = {{"particles",
                   {{"youngs_modulus", "5 MPa"},
                    {"density", "4.7 g/cm^3"},
                    {"size_distribution", {{{"diameter", "2 mm"}}}}}},
                  {"contacts", {{"particle_particle", {{"cohesion_energy_density", {{"value", 1.5}, {"unit", "kJ/m^3"}}}}}}}};
  const params::ParameterSet s = params::parameterSetFromJson(j, "units");
  EXPECT_DOUBLE_EQ(s.particles.youngsModulus, 5e6);
  EXPECT_DOUBLE_EQ(s.particles.density, 4700.0);
  EXPECT_DOUBLE_EQ(s.particles.sizes.at(0).diameter, 0.002);
  EXPECT_DOUBLE_EQ(s.particleParticle.cohesionEnergyDensity, 1500.0);
}

TEST(ParameterSet, ErrorsNameTheKeyAndWhatWasExpected) {
  std::string e = errorOf({{"particles", {{"density", 4700}}}});
  EXPECT_NE(e.find("test.json"), std::string::npos) << e;
  EXPECT_NE(e.find("'particles.density'"), std::string::npos) << e;
  EXPECT_NE(e.find("unit is missing"), std::string::npos) << e;

  e = errorOf({{"particles", {{"density", "4700 furlongs"}}}});
  EXPECT_NE(e.find("kg/m^3"), std::string::npos) << e;

  e = errorOf({{"contacts", {{"particle_wall", {{"restitution", 0.0}}}}}});
  EXPECT_NE(e.find("'contacts.particle_wall.restitution'"), std::string::npos) << e;
  EXPECT_NE(e.find("(0, 1]"), std::string::npos) << e;
  EXPECT_NE(errorOf({{"contacts", {{"particle_particle", {{"restitution", 1.2}}}}}}).find("restitution"),
            std::string::npos);

  e = errorOf({{"contacts", {{"particle_particle", {{"static_friction", 0.3}, {"dynamic_friction", 0.5}}}}}});
  EXPECT_NE(e.find("'contacts.particle_particle.dynamic_friction'"), std::string::npos) << e;
  EXPECT_NE(e.find("must not exceed the static"), std::string::npos) << e;

  e = errorOf({{"contacts", {{"particle_particle", {{"static_friction", -0.1}}}}}});
  EXPECT_NE(e.find("static_friction"), std::string::npos) << e;
  EXPECT_NE(e.find(">= 0"), std::string::npos) << e;

  e = errorOf({{"contacts", {{"particle_particel", json::object()}}}});
  EXPECT_NE(e.find("unknown key 'contacts.particle_particel'"), std::string::npos) << e;
  e = errorOf({{"frobnicate", 1}});
  EXPECT_NE(e.find("unknown key 'frobnicate'"), std::string::npos) << e;

  e = errorOf({{"contacts", {{"particle_particle", {{"rolling_model", "epsd3"}}}}}});
  EXPECT_NE(e.find("\"epsd2\", \"cdt\""), std::string::npos) << e;

  e = errorOf({{"particles", {{"size_distribution", {{{"diameter", "1 mm"}, {"mass_fraction", 0.5}}}}}}});
  EXPECT_NE(e.find("add up to 1"), std::string::npos) << e;
}

TEST(ParameterSet, ModulusOutsideWhatLiggghtsAcceptsIsAWarningOnly) {
  std::vector<std::string> warnings;
  const auto s = params::parameterSetFromJson({{"particles", {{"youngs_modulus", "1 MPa"}}}}, "soft", &warnings);
  EXPECT_DOUBLE_EQ(s.particles.youngsModulus, 1e6);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("LIGGGHTS"), std::string::npos);
  warnings.clear();
  params::parameterSetFromJson({{"particles", {{"youngs_modulus", "5 MPa"}}}}, "ok", &warnings);
  EXPECT_TRUE(warnings.empty());
}

TEST(ParameterSet, SyntaxErrorsNameLineAndColumn) {
  const auto dir = powdertwin::testing::testFolder();
  std::ofstream(dir / "bad.json") << "{\n  \"name\": \"x\",,\n}\n";
  try {
    params::readParameterSet(dir / "bad.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2u) << e.what();
    EXPECT_GT(e.column(), 0u);
  }
}

TEST(ParameterNames, StaticFrictionAloneCarriesTheDynamicOneAlong) {
  params::ParameterSet s = params::plainModel();
  s.wall.staticFriction = 0.05;
  s.wall.dynamicFriction = 0.01;
  const auto r = params::withParameters(s, {{"wall_friction", 0.1}, {"rolling_friction", 0.2}});
  EXPECT_DOUBLE_EQ(r.wall.staticFriction, 0.1);
  EXPECT_DOUBLE_EQ(r.wall.dynamicFriction, 0.02);  // the ratio 1:5 kept
  EXPECT_DOUBLE_EQ(r.particleParticle.rollingFriction, 0.2);
  const auto both = params::withParameters(s, {{"static_friction", 0.7}, {"dynamic_friction", 0.4}});
  EXPECT_DOUBLE_EQ(both.particleParticle.staticFriction, 0.7);
  EXPECT_DOUBLE_EQ(both.particleParticle.dynamicFriction, 0.4);
  EXPECT_DOUBLE_EQ(params::getParameter(both, "dynamic_friction"), 0.4);
  EXPECT_THROW(params::withParameters(s, {{"frobnicate", 1}}), std::invalid_argument);
  for (const char* name : {"static_friction", "dynamic_friction", "rolling_friction", "cohesion_energy_density",
                           "restitution", "wall_friction", "end_wall_friction", "drag_alpha"})
    EXPECT_NE(params::findParameter(name), nullptr) << name;
}
