// SPDX-License-Identifier: Apache-2.0
#pragma once
// The names by which calibration, diagnosis and the command line address single values of a
// parameter set ("rolling_friction", "wall_friction", ...). Particle-particle values carry the
// plain name; particle-wall values a "wall_" prefix, end plates "end_wall_".
//
// Friction pairs: setting only a static coefficient moves the dynamic one with it (their ratio
// kept, so mu_s >= mu_d holds and a LIGGGHTS-like mu_s = mu_d stays so); "wall_friction" and
// "end_wall_friction" are the static coefficients of those pairs.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "libanalysis/params/ParameterSet.h"

namespace powdertwin::params {

struct ParameterInfo {
  const char* name;
  const char* meaning;
  const char* unit;     // SI unit, "" for dimensionless
  double lower, upper;  // the physically meaningful range (bounds of a search must lie in it)
};

const std::vector<ParameterInfo>& parameterCatalogue();
// Nothing when the name is unknown.
const ParameterInfo* findParameter(std::string_view name);
// "static_friction, dynamic_friction, ..." for messages.
std::string parameterNameList();

// The drum's particle count ("particles"): a scene setting rather than a material value, kept in
// the set's drum section (scenes.drum.particles), so that a calibration can leave it free.
inline constexpr std::string_view kParticleCount = "particles";

double getParameter(const ParameterSet& set, std::string_view name);
// Sets the values together (so a static and a dynamic coefficient given at once are both
// taken as given). Throws dem::ParameterError for an unknown name.
ParameterSet withParameters(ParameterSet set, const std::vector<std::pair<std::string, double>>& values);

}  // namespace powdertwin::params
