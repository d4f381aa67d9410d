// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/diagnosis/EffectLibrary.h"

namespace powdertwin::diagnosis {

const std::vector<Effect>& effectLibrary() {
  static const std::vector<Effect> effects{
      {"air_drag", "drag_alpha", 0.0, 300.0,
       "air entrained into the bed (eq. 21-22): grows with the drum speed, lifts and expands the bed, moves the "
       "centroid most at high speed"},
      {"rolling_resistance", "rolling_friction", 0.0, 0.5,
       "resistance to rolling: steepens the angle at every speed and the S-shape of the surface; raises a shear locus"},
      {"wall_friction", "wall_friction", 0.05, 1.0,
       "particle-wall friction: how far the shell carries the bed before it slips; matters most at low speed"},
      {"cohesion", "cohesion_energy_density", 0.0, 30000.0,
       "cohesion (SJKR): raises the angle most at low speed and brings avalanches; raises tau_c of a shear locus"},
  };
  return effects;
}

const Effect* findEffect(const std::string& name) {
  for (const auto& e : effectLibrary())
    if (e.name == name) return &e;
  return nullptr;
}

}  // namespace powdertwin::diagnosis
