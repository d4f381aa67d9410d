// SPDX-License-Identifier: Apache-2.0
#pragma once
// The material flags every command that runs or exports a twin shares (--params P.json, then
// --static-friction, --wall-friction, ...): a flag given on the command line overrides the
// parameter file, which overrides the plain model. One table, so `sim drum`, `sim shear` and
// `export` spell and apply them alike.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "libanalysis/params/ParameterSet.h"

namespace powdertwin::cli {

struct ParameterFlags {
  std::string paramsFile;
  std::vector<double> diameters;  // equal mass fractions
  double density = 0, youngsModulus = 0, poissonRatio = 0;
  double restitution = 0, staticFriction = 0, dynamicFriction = 0;
  double wallFriction = 0, wallDynamicFriction = 0, endWallFriction = 0;
  double rollingFriction = 0, cohesion = 0, wallCohesion = 0;
  std::string rollingModel;
  double dragAlpha = 0;
  std::string airFrame;
  const CLI::App* app = nullptr;
  std::vector<std::string> drumOnly;  // the names of the flags only a drum has (end walls, air drag)
};

// The names of the options `add` registers on cmd, in order.
template <class Add>
std::vector<std::string> optionsAddedBy(CLI::App& cmd, Add&& add) {
  const std::size_t before = cmd.get_options().size();
  add();
  std::vector<std::string> names;
  const auto all = cmd.get_options();
  for (std::size_t k = before; k < all.size(); ++k) names.push_back(all[k]->get_name());
  return names;
}

// Registers the flags on cmd; `drum` adds the end-wall and air-drag flags the shear cell lacks.
std::shared_ptr<ParameterFlags> addParameterFlags(CLI::App& cmd, bool drum);

// The plain model, the file over it, the given flags over that. Warnings of the validation
// (e.g. a modulus LIGGGHTS would refuse) are printed on stderr. Throws InputError.
params::ParameterSet resolveParameters(const ParameterFlags& flags);

}  // namespace powdertwin::cli
