// SPDX-License-Identifier: Apache-2.0
#pragma once
// One small problem run by LIGGGHTS 3.8 (tests/reference/liggghts/spheres_wall.in) and by the DEM
// core alike: a few spheres against one wall (a plane or a triangle mesh, possibly turning), with
// the same contact law (Hertz-Mindlin with history, optional rolling resistance and SJKR
// cohesion), the same initial state and time step; both record the spheres every few steps.
#include <filesystem>
#include <string>
#include <vector>

#include "libdem/core/Material.h"
#include "tests/reference/LiggghtsRun.h"

namespace powdertwin::reference {

struct SpheresWallCase {
  std::string name;                 // names the run's folder
  std::vector<DataSphere> spheres;  // type 1
  bool mesh = false;                // false: the plane z = zwall
  double zwall = 0.0;
  dem::TriangleMesh wallMesh;
  double period = 0.0;              // mesh turning about +z through the origin (s per turn), 0 = still
  double young = 5e6, poisson = 0.3, restitution = 0.5, friction = 0.5;
  double rollingFriction = 0.0;
  dem::RollingModel rolling = dem::RollingModel::None;
  double cohesion = 0.0;            // J/m^3, 0 = off
  double gravity = 0.0;             // along z, signed
  double timeStep = 2e-6;
  long steps = 1000, every = 100;
};

// Frames 0, every, 2 every, ..., steps.
std::vector<DumpFrame> runInLiggghts(const SpheresWallCase& c);
std::vector<DumpFrame> runInEngine(const SpheresWallCase& c);

// Largest differences over all frames and spheres (frame counts must agree).
struct Deviation {
  double position = 0.0, velocity = 0.0, spin = 0.0;
};
Deviation largestDeviation(const std::vector<DumpFrame>& a, const std::vector<DumpFrame>& b);

}  // namespace powdertwin::reference
