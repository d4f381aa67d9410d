// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/params/ParameterSetJson.h"

#include <cmath>
#include <optional>

#include "libanalysis/common/InputError.h"
#include "libanalysis/common/JsonFields.h"
#include "libdem/core/Errors.h"
#include "libdem/io/AtomicFile.h"

namespace powdertwin::params {

using nlohmann::json;
using units::Dimension;
using units::formatQuantity;

const char* rollingModelName(dem::RollingModel m) {
  switch (m) {
    case dem::RollingModel::CDT: return "cdt";
    case dem::RollingModel::EPSD2: return "epsd2";
    case dem::RollingModel::None: return "none";
  }
  return "none";
}

namespace {

ContactParameters readPair(JsonFields f, const ContactParameters& fallback) {
  ContactParameters c = fallback;
  c.restitution = f.number("restitution", c.restitution);
  c.staticFriction = f.number("static_friction", c.staticFriction);
  // A dynamic coefficient left out equals the static one (one friction coefficient, as LIGGGHTS).
  c.dynamicFriction = f.number("dynamic_friction", f.has("static_friction") ? c.staticFriction : c.dynamicFriction);
  c.rollingFriction = f.number("rolling_friction", c.rollingFriction);
  const int model = f.choice("rolling_model", {"epsd2", "cdt"}, c.rolling == dem::RollingModel::CDT ? 1 : 0);
  c.rolling = model == 1 ? dem::RollingModel::CDT : dem::RollingModel::EPSD2;
  c.cohesionEnergyDensity = f.quantity("cohesion_energy_density", Dimension::EnergyDensity, c.cohesionEnergyDensity);
  f.finish();
  return c;
}

void readParticles(JsonFields f, ParticleParameters& p) {
  if (const json* sizes = f.raw("size_distribution")) {
    if (!sizes->is_array() || sizes->empty())
      f.fail("size_distribution", "expected a list of {\"diameter\": \"2 mm\", \"mass_fraction\": 1}");
    p.sizes.clear();
    // Each class gives its mass_fraction or its number_fraction, every class the same kind; the
    // other kind is derived (a sizer counts particles, a sieve weighs them).
    std::optional<bool> byNumber;
    std::vector<double> numbers;
    const double even = 1.0 / static_cast<double>(sizes->size());
    for (std::size_t k = 0; k < sizes->size(); ++k) {
      JsonFields c((*sizes)[k], f.source(), f.keyPath("size_distribution") + "[" + std::to_string(k) + "]");
      SizeClass s;
      s.diameter = c.quantity("diameter", Dimension::Length, NAN);
      if (!std::isfinite(s.diameter)) c.fail("diameter", "every size class needs its diameter, such as \"2 mm\"");
      const bool mass = c.has("mass_fraction"), number = c.has("number_fraction");
      if (mass && number)
        c.fail("number_fraction", "give mass_fraction or number_fraction, not both (the other is derived)");
      if ((mass || number) && byNumber && *byNumber != number)
        c.fail(number ? "number_fraction" : "mass_fraction",
               std::string("the classes before give ") + (*byNumber ? "number_fraction" : "mass_fraction") +
                   "; every class gives the same kind");
      if (mass || number) byNumber = number;
      const char* key = number ? "number_fraction" : "mass_fraction";
      const double v = c.number(key, sizes->size() == 1 ? 1.0 : even);
      if (number && !(v > 0.0)) c.fail(key, "the number fraction must be positive");
      c.finish();
      s.massFraction = v;
      numbers.push_back(v);
      p.sizes.push_back(s);
    }
    p.fractionsByNumber = byNumber.value_or(false);
    if (p.fractionsByNumber) {
      double total = 0.0;
      for (double n : numbers) total += n;
      if (std::fabs(total - 1.0) > 1e-6)
        f.fail("size_distribution", "the number fractions must add up to 1 (they add up to " + std::to_string(total) + ")");
      std::vector<double> d;
      for (const SizeClass& s : p.sizes) d.push_back(s.diameter);
      const std::vector<double> m = massFractionsFromNumbers(d, numbers);
      for (std::size_t k = 0; k < p.sizes.size(); ++k) p.sizes[k].massFraction = m[k];
    }
  }
  p.coarseGrainingFactor = f.number("coarse_graining_factor", p.coarseGrainingFactor);
  p.density = f.quantity("density", Dimension::Density, p.density);
  p.youngsModulus = f.quantity("youngs_modulus", Dimension::Pressure, p.youngsModulus);
  p.poissonRatio = f.number("poisson_ratio", p.poissonRatio);
  f.finish();
}

}  // namespace

ParameterSet parameterSetFromJson(const json& j, const std::string& source, std::vector<std::string>* warnings) {
  JsonFields top(j, source);
  const std::string format = top.string("format", kFormatName);
  if (format != kFormatName) top.fail("format", std::string("expected \"") + kFormatName + "\"");
  const std::uint64_t version = top.unsignedInteger("version", kFormatVersion);
  if (version != kFormatVersion)
    top.fail("version", "this program reads version " + std::to_string(kFormatVersion) + " of the format, not " +
                            std::to_string(version));
  ParameterSet s = plainModel();
  s.name = top.string("name", "");
  if (auto p = top.object("particles")) readParticles(std::move(*p), s.particles);
  if (auto c = top.object("contacts")) {
    if (auto pp = c->object("particle_particle")) s.particleParticle = readPair(std::move(*pp), s.particleParticle);
    if (auto pw = c->object("particle_wall")) s.wall = readPair(std::move(*pw), s.wall);
    if (auto pe = c->object("particle_end_walls")) s.endWalls = readPair(std::move(*pe), s.endWalls);
    c->finish();
  }
  if (auto d = top.object("air_drag")) {
    s.drag.alphaCG = d->number("alpha_cg", s.drag.alphaCG);
    s.drag.frame = d->choice("air_frame", {"lab", "drum"}, 0) == 1 ? AirFrame::Drum : AirFrame::Lab;
    s.drag.airDensity = d->quantity("air_density", Dimension::Density, s.drag.airDensity);
    s.drag.airViscosity = d->quantity("air_viscosity", Dimension::Viscosity, s.drag.airViscosity);
    d->finish();
  }
  if (const json* scenes = top.raw("scenes")) {
    if (!scenes->is_object()) top.fail("scenes", "expected an object of scene sections ({\"drum\": {...}})");
    for (auto it = scenes->begin(); it != scenes->end(); ++it)
      if (it.key() != "drum" && it.key() != "shear_cell")
        throw InputError(source, "unknown key 'scenes." + it.key() + "' (scenes are \"drum\" and \"shear_cell\")");
    s.scenes = *scenes;
  }
  if (auto p = top.object("provenance")) {
    s.provenance.measurements = p->strings("measurements");
    s.provenance.objective = p->string("objective", "");
    s.provenance.program = p->string("program", "");
    if (p->has("seed")) s.provenance.seed = p->unsignedInteger("seed", 0);
    s.provenance.date = p->string("date", "");
    s.provenance.note = p->string("note", "");
    p->finish();
  }
  top.finish();
  try {
    const auto w = validate(s);
    if (warnings) warnings->insert(warnings->end(), w.begin(), w.end());
  } catch (const dem::ParameterError& e) {
    throw InputError(source, e.what());
  }
  return s;
}

ParameterSet readParameterSet(const std::filesystem::path& file, std::vector<std::string>* warnings) {
  return parameterSetFromJson(readJsonFile(file), file.string(), warnings);
}

json toJson(const ContactParameters& c) {
  return {{"restitution", c.restitution},
          {"static_friction", c.staticFriction},
          {"dynamic_friction", c.dynamicFriction},
          {"rolling_friction", c.rollingFriction},
          {"rolling_model", c.rolling == dem::RollingModel::CDT ? "cdt" : "epsd2"},
          {"cohesion_energy_density", formatQuantity(c.cohesionEnergyDensity, Dimension::EnergyDensity)}};
}

json toJson(const ParameterSet& s) {
  json sizes = json::array();
  const std::vector<double> numbers = numberFractions(s.particles);
  for (std::size_t k = 0; k < s.particles.sizes.size(); ++k) {
    const SizeClass& c = s.particles.sizes[k];
    sizes.push_back({{"diameter", formatQuantity(c.diameter, Dimension::Length)}});
    if (s.particles.fractionsByNumber)
      sizes.back()["number_fraction"] = numbers[k];
    else
      sizes.back()["mass_fraction"] = c.massFraction;
  }
  json j;
  j["format"] = kFormatName;
  j["version"] = kFormatVersion;
  j["name"] = s.name;
  j["particles"] = {{"size_distribution", sizes},
                    {"coarse_graining_factor", s.particles.coarseGrainingFactor},
                    {"density", formatQuantity(s.particles.density, Dimension::Density)},
                    {"youngs_modulus", formatQuantity(s.particles.youngsModulus, Dimension::Pressure)},
                    {"poisson_ratio", s.particles.poissonRatio}};
  j["contacts"] = {{"particle_particle", toJson(s.particleParticle)},
                   {"particle_wall", toJson(s.wall)},
                   {"particle_end_walls", toJson(s.endWalls)}};
  j["air_drag"] = {{"alpha_cg", s.drag.alphaCG},
                   {"air_frame", s.drag.frame == AirFrame::Drum ? "drum" : "lab"},
                   {"air_density", formatQuantity(s.drag.airDensity, Dimension::Density)},
                   {"air_viscosity", formatQuantity(s.drag.airViscosity, Dimension::Viscosity)}};
  if (!s.scenes.empty()) j["scenes"] = s.scenes;
  json prov = {{"measurements", s.provenance.measurements},
               {"objective", s.provenance.objective},
               {"program", s.provenance.program},
               {"date", s.provenance.date}};
  if (s.provenance.seed) prov["seed"] = *s.provenance.seed;
  if (!s.provenance.note.empty()) prov["note"] = s.provenance.note;
  j["provenance"] = prov;
  return j;
}

void writeParameterSet(const std::filesystem::path& file, const ParameterSet& set) {
  writeTextAtomically(file, toJson(set).dump(2) + "\n");
}

}  // namespace powdertwin::params
