// SPDX-License-Identifier: Apache-2.0
#pragma once
// The rotating-drum twin as an engine deck (EngineDeck.h): the twin's drum (axis along y from 0
// to L, gravity -z, turning about +y), its particles where the twin places them before settling
// (particles.data), the materials per pair, rolling resistance, cohesion and air drag of the
// parameter set; the run: settle with the walls still for settle_time, turn at rpm for spin_up,
// then dump the particles every 1/fps s for `record` s (frames at both ends, as the twin's
// camera). LIGGGHTS turns meshes of the shell and the end plates (surface velocity of surfaces
// of revolution); LAMMPS turns region walls. The deck's step counts are `index` variables
// (nsettle, nspin, nrec, nout), so `-var nrec 200` shortens a run without editing it.
#include <filesystem>

#include "libanalysis/export/EngineDeck.h"
#include "libanalysis/twin/DrumTwin.h"

namespace powdertwin::exchange {

// The simulation box of the drum's decks and dumps: the drum (axis along y from 0 to L) with
// 1.5 mm to spare on every side.
struct DrumBox {
  dem::Vec3 lo, hi;
};
inline DrumBox drumBox(const twin::DrumConditions& c) {
  constexpr double pad = 0.0015;  // m
  return {dem::Vec3(-c.radius - pad, -pad, -c.radius - pad), dem::Vec3(c.radius + pad, c.length + pad, c.radius + pad)};
}

// Writes the deck and what it reads into folder (created). Throws dem::ParameterError for a
// set the twin itself would refuse and InputError when the folder cannot be written.
ExportedDeck exportDrumDeck(Engine engine, const params::ParameterSet& set, const twin::DrumConditions& c,
                            const std::filesystem::path& folder);

}  // namespace powdertwin::exchange
