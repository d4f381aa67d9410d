// SPDX-License-Identifier: Apache-2.0
#pragma once
// The drum instruments the twin knows, as data: one entry per instrument in one table, chosen by
// name (`--instrument NAME`, "instrument" in a calibration config or a drum scene section). An
// entry holds what the instrument is (its drum, how the drum turns), how its camera sees it, and
// how its pictures are compared with a simulation. A lab with another drum adds an entry here,
// not code elsewhere.
//
//   paper-drum  the drum of the paper the project grew from: R 27 mm, 12 mm deep (the reference
//               decks' slice), a 400 px video camera; compared over the whole drum. The default.
//   granudrum   the GranuTools GranuDrum: R 42 mm, 20 mm deep, end caps turning with the mantle,
//               clockwise as photographed; time-averaged 406 px photographs spanning the inner
//               diameter; compared by the publishers' image difference inside r^2 < 0.6 R^2.
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "libanalysis/drum/DrumCamera.h"
#include "libanalysis/drum/ImageDifference.h"

namespace powdertwin::twin {

struct Instrument {
  std::string name;         // the key: "paper-drum", "granudrum"
  std::string title;        // "GranuTools GranuDrum"
  double radius = 0.0;      // m, inner radius of the mantle
  double length = 0.0;      // m, inner depth between the end caps
  bool endWallsTurn = true; // the end caps turn with the mantle (else they stand still)
  bool clockwise = true;    // the drum turns clockwise in its camera's picture for rpm > 0
  bool photographs = false; // its pictures are time-averaged photographs (one image), not videos
  drum::DrumCamera camera;  // its camera: picture size, the drum's circle in it, gray levels
  // How its pictures are compared with a simulation's residence picture (the image difference,
  // drum/ImageDifference.h): the mask r^2 < f R^2, the closing, the two thresholds.
  drum::ImageDifferenceSettings comparison;
};

// Every instrument, the default (paper-drum) first.
const std::vector<Instrument>& instruments();
// The instrument of that name, or nullptr.
const Instrument* findInstrument(std::string_view name);
// The instrument of that name; throws std::invalid_argument naming the known ones.
const Instrument& instrument(std::string_view name);
const Instrument& defaultInstrument();
// "paper-drum, granudrum"
std::string instrumentNames();

nlohmann::json toJson(const Instrument& instrument);

}  // namespace powdertwin::twin
