// SPDX-License-Identifier: Apache-2.0
#pragma once
// The calibration's report page, DIR/report.html, beside the files it shows: the calibrated
// values with their intervals, the warnings, and per speed (fitted and held out) the image
// difference, the centroid shift and the angle difference with the overlay of photograph and
// simulation (DIR/overlay_<rpm>rpm.png, written with it).
#include <filesystem>
#include <string>
#include <vector>

#include "libanalysis/calibration/Calibration.h"
#include "libanalysis/calibration/Validation.h"

namespace powdertwin::calibration {

// Writes the overlays and the page atomically; returns the page's path.
std::filesystem::path writeCalibrationReport(const std::filesystem::path& folder, const std::string& title,
                                             const CalibrationResult& result, const std::vector<ConditionCheck>& speeds);

}  // namespace powdertwin::calibration
