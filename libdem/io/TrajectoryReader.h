// SPDX-License-Identifier: Apache-2.0
#pragma once
// Reads back the particle positions of a trajectory this engine wrote (Trajectory.h's layout):
// what a time-averaged picture of the run needs, frame by frame, without the velocities.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "libdem/core/Vec3.h"

namespace powdertwin::dem {

struct TrajectoryPositions {
  std::string parameters;          // the run's parameters as the writer stored them (the CLI: JSON)
  std::vector<double> radius;      // per particle (id order)
  std::vector<double> time;        // per frame
  std::vector<std::vector<Vec3>> position;  // per frame, per particle
};

// Throws FileFormatError naming the file for anything that is not such a trajectory.
TrajectoryPositions readTrajectoryPositions(const std::filesystem::path& file);

}  // namespace powdertwin::dem
