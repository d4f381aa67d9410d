// SPDX-License-Identifier: Apache-2.0
#pragma once
// The JSON form of a parameter set, read and written in this one place. Dimensional values
// carry their unit ("4700 kg/m^3", or {"value": 4700, "unit": "kg/m^3"}); dimensionless
// values are plain numbers. Keys left out take the plain model's value; unknown keys are
// refused. The layout (docs/parameters.md):
//   {"format": "powdertwin-parameter-set", "version": 1, "name": "...",
//    "particles": {"size_distribution": [{"diameter": "2 mm", "mass_fraction": 1}],
//                  (or "number_fraction" in every class: the mass fractions follow at one density)
//                  "coarse_graining_factor": 200, "density": "4700 kg/m^3",
//                  "youngs_modulus": "5 MPa", "poisson_ratio": 0.3},
//    "contacts": {"particle_particle": {...}, "particle_wall": {...}, "particle_end_walls": {...}},
//        each {"restitution", "static_friction", "dynamic_friction", "rolling_friction",
//              "rolling_model": "epsd2"|"cdt", "cohesion_energy_density": "362 J/m^3"}
//    "air_drag": {"alpha_cg": 90, "air_frame": "lab"|"drum", "air_density", "air_viscosity"},
//    "scenes": {"drum": {...}, "shear_cell": {...}},
//    "provenance": {"measurements": [...], "objective", "program", "seed", "date", "note"}}
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "libanalysis/params/ParameterSet.h"

namespace powdertwin::params {

inline constexpr const char* kFormatName = "powdertwin-parameter-set";
inline constexpr int kFormatVersion = 1;

// Throws InputError naming `source` and the key for every malformed or invalid value; the
// validation warnings (validate()) are appended to `warnings` when given.
ParameterSet parameterSetFromJson(const nlohmann::json& j, const std::string& source,
                                  std::vector<std::string>* warnings = nullptr);
ParameterSet readParameterSet(const std::filesystem::path& file, std::vector<std::string>* warnings = nullptr);

// Every value written, with its unit, so the file documents the whole model.
nlohmann::json toJson(const ParameterSet& set);
// Atomic (temporary file, then rename).
void writeParameterSet(const std::filesystem::path& file, const ParameterSet& set);

// A contact pair alone, as the "contacts" entries hold it.
nlohmann::json toJson(const ContactParameters& c);

const char* rollingModelName(dem::RollingModel m);

}  // namespace powdertwin::params
