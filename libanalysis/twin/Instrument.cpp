// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/twin/Instrument.h"

#include <stdexcept>

namespace powdertwin::twin {

namespace {

Instrument paperDrum() {
  Instrument i;
  i.name = "paper-drum";
  i.title = "the paper's rotating drum (R 27 mm)";
  i.radius = 0.027;
  i.length = 0.012;
  i.camera.drumRadiusM = i.radius;  // 400 x 400 px, r 170 px: DrumCamera's defaults
  i.comparison.radiusSquaredFraction = 1.0;  // the whole drum
  return i;
}

// The GranuDrum and its photographs (data/granudrum/README.md): 406 x 406 px spanning the
// 84 mm inner diameter (0.2069 mm/px), centred on the drum; powder dark (19-40), the empty drum
// light (247), a thin dark wall ring at the picture's edge, white outside.
Instrument granuDrum() {
  Instrument i;
  i.name = "granudrum";
  i.title = "GranuTools GranuDrum (R 42 mm)";
  i.radius = 0.042;
  i.length = 0.020;
  i.endWallsTurn = true;
  i.clockwise = true;
  i.photographs = true;
  drum::DrumCamera& c = i.camera;
  c.image = {406, 406};
  c.centrePx = {202.5, 202.5};
  c.drumRadiusM = i.radius;
  c.drumRadiusPx = 203.0;
  c.rimWidthPx = 2.0;
  c.emptyLevel = 247;
  c.powderLevel = 25;
  c.wallLevel = 95;
  c.outsideLevel = 254;
  i.comparison = {0.6, 7, 30.0, 10.0};
  return i;
}

}  // namespace

const std::vector<Instrument>& instruments() {
  static const std::vector<Instrument> table{paperDrum(), granuDrum()};
  return table;
}

const Instrument* findInstrument(std::string_view name) {
  for (const Instrument& i : instruments())
    if (i.name == name) return &i;
  return nullptr;
}

const Instrument& instrument(std::string_view name) {
  if (const Instrument* i = findInstrument(name)) return *i;
  throw std::invalid_argument("unknown instrument '" + std::string(name) + "' (known: " + instrumentNames() + ")");
}

const Instrument& defaultInstrument() { return instruments().front(); }

std::string instrumentNames() {
  std::string out;
  for (const Instrument& i : instruments()) out += (out.empty() ? "" : ", ") + i.name;
  return out;
}

nlohmann::json toJson(const Instrument& i) {
  const drum::DrumCamera& c = i.camera;
  return {{"name", i.name},
          {"title", i.title},
          {"radius_m", i.radius},
          {"length_m", i.length},
          {"end_walls_turn", i.endWallsTurn},
          {"clockwise", i.clockwise},
          {"pictures", i.photographs ? "time-averaged photographs" : "videos"},
          {"camera",
           {{"width", c.image.width}, {"height", c.image.height}, {"cx", c.centrePx.x}, {"cy", c.centrePx.y},
            {"r", c.drumRadiusPx}, {"mm_per_px", 1e3 * c.drumRadiusM / c.drumRadiusPx}}},
          {"comparison",
           {{"radius_squared_fraction", i.comparison.radiusSquaredFraction},
            {"closing_px", i.comparison.closingPx},
            {"photo_threshold", i.comparison.photoThreshold},
            {"residence_threshold", i.comparison.residenceThreshold}}}};
}

}  // namespace powdertwin::twin
