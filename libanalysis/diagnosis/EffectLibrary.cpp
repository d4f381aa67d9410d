// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/diagnosis/EffectLibrary.h"

#include "libanalysis/calibration/ParameterSignatures.h"

namespace powdertwin::diagnosis {

namespace {

Effect effect(const char* name, const char* parameter, double lower, double upper) {
  const calibration::ParameterSignature* s = calibration::signatureOf(parameter);
  return {name, parameter, lower, upper, s ? s->description : ""};
}

}  // namespace

const std::vector<Effect>& effectLibrary() {
  static const std::vector<Effect> effects{
      effect("air_drag", "drag_alpha", 0.0, 300.0),
      effect("rolling_resistance", "rolling_friction", 0.0, 0.5),
      effect("wall_friction", "wall_friction", 0.05, 1.0),
      effect("cohesion", "cohesion_energy_density", 0.0, 30000.0),
  };
  return effects;
}

const Effect* findEffect(const std::string& name) {
  for (const auto& e : effectLibrary())
    if (e.name == name) return &e;
  return nullptr;
}

}  // namespace powdertwin::diagnosis
