// SPDX-License-Identifier: Apache-2.0
#pragma once
// The ring shear cell twin as an engine deck (EngineDeck.h). LIGGGHTS: the twin's cell (trough of
// floor, side walls and floor bars as one turning mesh, the barred lid as a servo-driven mesh
// `mesh/surface/stress/servo`). LAMMPS, which has no moving triangle-mesh walls for granular
// particles: floor and side walls as rotating region walls, the floor bars as overlapping
// spheres turned with them (fix move), the lid (plate and bars) as a rigid body of spheres free
// along z only, loaded by a dead weight with a drag that caps its speed as the servo does
// (the caveats say so). Both: its particles where the twin places them before they fall
// (particles.data), the materials, and the tester's protocol with the twin's criteria (settle,
// consolidate until the lid rests at the load, pre-shear until two windows agree, reverse until
// relieved, lower the load and wait until it holds, shear until the peak is passed, reload,
// a last pre-shear). The deck records every sample interval to shear_raw.txt: step, time, the
// lid's force and torque, its height, the phase code (0 other, 1 pre-shear, 2 shear) and the
// cycle; readEngineShearRecord (EngineShearRecord.h) turns that into the instrument's series.
#include <filesystem>

#include "libanalysis/export/EngineDeck.h"
#include "libanalysis/twin/ShearTwin.h"

namespace powdertwin::exchange {

// The file the deck records into.
inline constexpr const char* kShearRecordFile = "shear_raw.txt";

ExportedDeck exportShearCellDeck(Engine engine, const params::ParameterSet& set, const twin::ShearCellSetup& s,
                                 const std::filesystem::path& folder);

}  // namespace powdertwin::exchange
