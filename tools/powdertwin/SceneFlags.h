// SPDX-License-Identifier: Apache-2.0
#pragma once
// The scene flags of the twins (drum geometry and run, shear cell geometry and protocol), one
// table for the commands that run a twin or export it (`sim drum`, `sim shear`, `export`), so
// they spell and apply them alike: the parameter set's scene section first, then the flags given.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "libanalysis/params/ParameterSet.h"
#include "libanalysis/twin/DrumTwin.h"
#include "libanalysis/twin/ShearTwin.h"

namespace powdertwin::cli {

struct SceneFlags {
  twin::DrumConditions drum;
  twin::ShearCellSetup shear;
  // Flags both scenes have (--dt, --force-dt, --seed), bound once.
  double timeStep = 0.0;
  bool forceTimeStep = false;
  std::uint64_t seed = 0;
  std::string instrument;  // --instrument NAME (drum)
  const CLI::App* app = nullptr;
  std::vector<std::string> drumOnly, shearOnly;  // the names of each scene's own flags
};

enum class SceneFlagSet { Drum, Shear, Both };

std::shared_ptr<SceneFlags> addSceneFlags(CLI::App& cmd, SceneFlagSet which);

// The drum conditions: `base` under the set's drum section, then the --instrument preset, then
// the flags given (which override the preset).
twin::DrumConditions resolveDrumConditions(const params::ParameterSet& set, const SceneFlags& f,
                                           const twin::DrumConditions& base);
// The shear cell set-up: the set's shear_cell section, then the flags given.
twin::ShearCellSetup resolveShearSetup(const params::ParameterSet& set, const SceneFlags& f);

}  // namespace powdertwin::cli
