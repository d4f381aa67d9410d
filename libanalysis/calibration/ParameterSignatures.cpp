// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/ParameterSignatures.h"

namespace powdertwin::calibration {

namespace {

const ParameterSignature kSignatures[] = {
    {"drag_alpha", "grows with the drum speed", "nothing",
     "air entrained into the bed (eq. 21-22): grows with the drum speed, lifts and expands the bed, moves the "
     "centroid most at high speed"},
    {"rolling_friction", "shifts the angle at every speed and steepens the S-shape", "raises the locus' slope",
     "resistance to rolling: steepens the angle at every speed and the S-shape of the surface; raises a shear locus"},
    {"cohesion_energy_density", "raises the angle most at low speed and brings avalanches", "raises tau_c",
     "cohesion (SJKR): raises the angle most at low speed and brings avalanches; raises tau_c of a shear locus"},
    {"static_friction", "steepens the bed at every speed", "raises the locus' slope",
     "particle-particle friction: steepens the bed at every speed; raises a shear locus' slope"},
    {"dynamic_friction", "steepens the flowing layer at every speed", "raises the steady shear stress",
     "sliding friction once a contact slides: steepens the flowing layer at every speed"},
    {"wall_friction", "lets the bed slip on the shell at low values", "changes the shear cell's wall share",
     "particle-wall friction: how far the shell carries the bed before it slips; matters most at low speed"},
    {"end_wall_friction", "matters most in a short drum", "nothing",
     "friction on the drum's end plates: matters most in a short drum"},
    {"restitution", "matters most when the bed cataracts (high speed)", "little",
     "restitution: matters most when the bed cataracts (high speed)"},
};

}  // namespace

const ParameterSignature* signatureOf(const std::string& parameter) {
  for (const auto& s : kSignatures)
    if (parameter == s.parameter) return &s;
  return nullptr;
}

}  // namespace powdertwin::calibration
