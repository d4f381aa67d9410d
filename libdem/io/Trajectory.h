// SPDX-License-Identifier: Apache-2.0
#pragma once
// HDF5 trajectories of a DEM run and the XDMF file that lets ParaView open them.
//
// Layout of RUN.h5:
//   /                 attributes program, version, seed, time_step, parameters (text)
//   /particles/id, /particles/radius            [N]        (particle-id order)
//   /frames/NNNNNN/   attributes time [s], step; datasets position, velocity,
//                     angular_velocity [N x 3] (m, m/s, rad/s)
//   /walls/time [F], /walls/force, /walls/torque [F x W x 3]; attribute names (W lines)
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "libdem/sim/Simulation.h"

namespace powdertwin::dem {

struct TrajectoryInfo {
  std::string parameters;  // the run's parameters as text (the CLI writes JSON)
  std::uint64_t seed = 0;
  double timeStep = 0.0;
  std::vector<std::string> wallNames;
};

class TrajectoryWriter {
 public:
  // Creates (truncates) path. Frames are appended with writeFrame; close() finishes the file.
  TrajectoryWriter(const std::filesystem::path& path, const TrajectoryInfo& info, const Snapshot& first);
  ~TrajectoryWriter();
  TrajectoryWriter(const TrajectoryWriter&) = delete;
  TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;

  void writeFrame(const Snapshot& s);
  void close();
  std::size_t frames() const { return times_.size(); }
  const std::vector<double>& frameTimes() const { return times_; }

 private:
  long long file_ = -1;  // hid_t
  std::size_t particles_ = 0;
  std::size_t walls_ = 0;
  std::vector<double> times_;
  std::vector<double> wallForce_, wallTorque_;
};

// The header of a trajectory of sim: the run's parameters (text), its seed, time step and walls.
TrajectoryInfo trajectoryInfo(const Simulation& sim, std::string parameters, std::uint64_t seed);

// Writes sim's present state as a frame, then runs `steps` steps, writing a frame after every
// frameSteps of them and after the last. control.progress sees the steps done out of `steps`.
// A cancelled run returns at once; the frames written so far stay in the writer.
RunResult recordTrajectory(Simulation& sim, TrajectoryWriter& writer, std::int64_t steps, std::int64_t frameSteps,
                           const RunControl& control);

// XDMF 3 text for frames 0..frameTimes.size()-1 of h5Name (a path relative to the XDMF file).
std::string trajectoryXdmf(const std::string& h5Name, std::size_t particles, const std::vector<double>& frameTimes);

}  // namespace powdertwin::dem
