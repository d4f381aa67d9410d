// SPDX-License-Identifier: Apache-2.0
#pragma once
// Text dumps of LIGGGHTS and LAMMPS runs (dump custom: "ITEM: TIMESTEP", "ITEM: NUMBER OF
// ATOMS", "ITEM: BOX BOUNDS", "ITEM: ATOMS <columns>"), read back so that another engine's run
// passes through the same virtual camera and drum analysis as the embedded twin's. Columns are
// found by name (id, type, x, y, z, radius; vx, vy, vz and omegax, omegay, omegaz when present),
// in any order. A file whose name ends in .gz is read through zlib.
// Every problem throws InputError naming the file, the line and what was expected.
#include <cstdint>
#include <ostream>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "libdem/sim/Simulation.h"

namespace powdertwin::exchange {

struct DumpAtom {
  std::int64_t id = 0;
  int type = 0;
  double x = 0, y = 0, z = 0, radius = 0;
  double vx = 0, vy = 0, vz = 0;
  double wx = 0, wy = 0, wz = 0;  // angular velocity
};

struct DumpSnapshot {
  std::int64_t step = 0;
  double box[3][2] = {{0, 0}, {0, 0}, {0, 0}};
  bool hasVelocity = false;
  bool hasAngularVelocity = false;
  std::vector<DumpAtom> atoms;  // in file order
};

// Calls onSnapshot for every snapshot in file order (one snapshot in memory at a time); returns
// how many there were. Throws InputError on a malformed or truncated dump, or one without any
// snapshot.
std::size_t readEngineDump(const std::filesystem::path& file, const std::function<void(const DumpSnapshot&)>& onSnapshot);
// The same from text in memory; `source` names it in errors.
std::size_t parseEngineDump(const std::string& text, const std::string& source,
                            const std::function<void(const DumpSnapshot&)>& onSnapshot);

// Writes one state as a dump snapshot (id type x y z vx vy vz radius omegax omegay omegaz, ids
// from 1, type 1) at its step, in the box lo..hi: the embedded engine's runs in the format the
// engines and their viewers read.
void writeEngineDumpSnapshot(std::ostream& out, const dem::Snapshot& state, const dem::Vec3& lo, const dem::Vec3& hi);

}  // namespace powdertwin::exchange
