// SPDX-License-Identifier: Apache-2.0
#pragma once
// Runs the reference engine LIGGGHTS (Debian package `liggghts`) on a deck of ours inside a
// test, and reads its dump files back, so the DEM core can be compared on the same problem.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "libdem/walls/TriangleMesh.h"

namespace powdertwin::reference {

struct DumpAtom {
  long id = 0;
  int type = 0;
  double x = 0, y = 0, z = 0;
  double vx = 0, vy = 0, vz = 0;
  double wx = 0, wy = 0, wz = 0;  // angular velocity (omegax ...), 0 when not dumped
  double radius = 0;
};

struct DumpFrame {
  long step = 0;
  std::vector<DumpAtom> atoms;  // sorted by id
};

// The path of the liggghts executable, or empty when it is not installed.
std::filesystem::path liggghtsExecutable();

// Writes cyl.stl (inner cylinder, axis along y from 0 to length, `facets` around, inward normals)
// and plate.stl (a square in the plane y = 0 reaching just past the radius) into folder.
void writeDrumMeshes(const std::filesystem::path& folder, double radius, double length, int facets);

// A sphere of a LIGGGHTS data file (atom_style granular): type, diameter, density, position,
// velocity and angular velocity.
struct DataSphere {
  int type = 1;
  double radius = 0.001, density = 4700.0;
  dem::Vec3 x = dem::Vec3::Zero(), v = dem::Vec3::Zero(), w = dem::Vec3::Zero();
};

// Writes a data file (read_data) with the spheres in a box [-half, half]^3 and `types` atom types.
void writeSphereData(const std::filesystem::path& file, const std::vector<DataSphere>& spheres, int types,
                     double half);

// Runs `liggghts -in deck` in folder with the given -var values (exchange::runEngine); throws
// std::runtime_error with the tail of the log when it fails.
void runLiggghts(const std::filesystem::path& folder, const std::filesystem::path& deck,
                 const std::map<std::string, std::string>& vars);

// Writes a frame as a LIGGGHTS data file (atom style granular, atoms of type 1, 3 atom types,
// velocities and spins) in a box that holds the drum of this radius and length with room to
// spare, so that a deck can start from it with read_data.
void writeDataFile(const std::filesystem::path& file, const DumpFrame& frame, double radius, double length,
                   double density);

// Reads every frame of a LIGGGHTS/LAMMPS custom dump (exchange::readEngineDump), atoms sorted by
// id; the columns are found by name (id type x y z vx vy vz radius, optionally omegax omegay
// omegaz), in any order.
std::vector<DumpFrame> readDump(const std::filesystem::path& file);

}  // namespace powdertwin::reference
