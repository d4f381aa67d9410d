// SPDX-License-Identifier: Apache-2.0
#pragma once
// The twin run against a measured test (`powdertwin sim shear --match`, the Compare view's
// "Run twin…"): the measured export's loads set into the cell's protocol, and the measured
// series its curve is compared with. One function, so the CLI and the GUI run the same twin.
#include <filesystem>

#include "libanalysis/shear/ShearSeries.h"
#include "libanalysis/twin/ShearTwin.h"

namespace powdertwin::twin {

// Reads the measured RST-01 export `file`, sets the loads of its first locus into setup
// (matchMeasuredLoads: the set pre-shear stress, each shear as a fraction of it) and returns the
// series of that locus (firstLocusSeries), which compareShearCurves takes as the measurement.
// Throws InputError naming the file when it holds typed points instead of a series, or when its
// first locus has no pre-shear or no shear point.
shear::ShearSeries matchMeasuredExport(const std::filesystem::path& file, ShearCellSetup& setup);

}  // namespace powdertwin::twin
