// SPDX-License-Identifier: Apache-2.0
#pragma once
// A trajectory the twin wrote (`sim drum --out RUN.h5`), filmed afterwards by any camera: its
// frames rendered and analysed as the twin's own recording is, and its residence picture (the
// particles' discs counted per pixel), e.g. at the geometry of a photograph it is compared with.
#include <filesystem>
#include <optional>

#include <opencv2/core.hpp>

#include "libanalysis/drum/DrumAnalysis.h"
#include "libanalysis/drum/DrumCamera.h"
#include "libanalysis/twin/DrumTwin.h"

namespace powdertwin::twin {

struct TrajectoryFilm {
  DrumConditions conditions;     // the run's, as its trajectory recorded them (defaults when it did not)
  drum::DrumAnalysis analysis;   // of the rendered frames, drum circle as the camera placed it
  cv::Mat residence;             // CV_8U 0-255, the camera's picture size
  long frames = 0;
};

// True for a name the twin's trajectories carry (.h5, .hdf5).
bool isTrajectoryFile(const std::filesystem::path& file);

// Throws InputError naming the file when it is not a readable trajectory.
TrajectoryFilm filmTrajectory(const std::filesystem::path& file, const drum::DrumCamera& camera);

}  // namespace powdertwin::twin
