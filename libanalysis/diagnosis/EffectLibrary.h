// SPDX-License-Identifier: Apache-2.0
#pragma once
// The effects a diagnosis can add to a model: each one parameter of the parameter set that is
// switched off (or at a default) in a starting model, with the range it is calibrated over and
// the signature by which it shows across conditions (what a lab engineer would look for).
#include <string>
#include <vector>

namespace powdertwin::diagnosis {

struct Effect {
  std::string name;       // "air_drag" (the JSON's `effect`)
  std::string parameter;  // "drag_alpha" (a name of params/ParameterNames.h)
  double lower = 0.0, upper = 0.0;
  std::string signature;  // how it changes the drum across speeds and the shear locus
                          // (calibration/ParameterSignatures, the one table of signatures)
};

// air_drag, rolling_resistance, wall_friction, cohesion.
const std::vector<Effect>& effectLibrary();
const Effect* findEffect(const std::string& name);

}  // namespace powdertwin::diagnosis
