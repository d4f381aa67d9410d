// SPDX-License-Identifier: Apache-2.0
#pragma once
// The trajectory a `sim` command writes (--out RUN.h5): frames go to a temporary file that
// replaces RUN.h5 only when the run has finished (an interrupted run leaves the old file or
// none), then RUN.xdmf is written beside it for ParaView. One piece for every twin's command.
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "libdem/io/Trajectory.h"

namespace powdertwin::cli {

// Runs `simulate` with a state sink: every snapshot handed to it becomes a frame of `out`
// (described by `info`). Returns the frame times. The XDMF names `particles` particles.
std::vector<double> recordTrajectory(const std::filesystem::path& out, const dem::TrajectoryInfo& info,
                                     const std::function<void(const std::function<void(const dem::Snapshot&)>& sink)>& simulate,
                                     const std::function<std::size_t()>& particles);

// RUN.xdmf beside RUN.h5.
std::filesystem::path xdmfPath(const std::filesystem::path& out);

}  // namespace powdertwin::cli
