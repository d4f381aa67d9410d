// SPDX-License-Identifier: Apache-2.0
#pragma once
// The twin's RST-01 export (`sim shear --export`, `sim import --export`, the Compare view's twin
// run): the instrument's English tab style with the lid height, the phase labels and the shear
// area the twin knows, read back by `shear analyze` and `shear compare` like a measurement.
#include <filesystem>

#include "libanalysis/shear/ShearExportWriter.h"
#include "libanalysis/shear/ShearSeries.h"

namespace powdertwin::twin {

shear::ExportStyle shearTwinExportStyle();

// Writes series in that style to file atomically (a temporary beside it, renamed when whole).
void writeShearTwinExport(const std::filesystem::path& file, const shear::ShearSeries& series);

}  // namespace powdertwin::twin
