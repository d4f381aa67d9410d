// SPDX-License-Identifier: Apache-2.0
#pragma once
// The record an exported shear cell deck writes (ShearCellDeck.h, shear_raw.txt): one row per
// sample, "# step time Fx Fy Fz Tx Ty Tz zlid phase cycle" (columns found by name), read into
// the series the instrument records, so that it passes through the same segmentation and locus
// evaluation as a measurement and the embedded twin: sigma = Fz / area, tau = Tz / arm
// (arm = 2 pi (ro^3 - ri^3) / 3), lid height = zlid, phase 1 pre-shear, 2 shear to failure.
// A malformed row, a missing column or a file without rows throws InputError with file and line.
#include <filesystem>
#include <istream>
#include <string>

#include "libanalysis/shear/ShearSeries.h"

namespace powdertwin::exchange {

shear::ShearSeries readEngineShearRecord(const std::filesystem::path& file, double area, double arm);
// The same from text in memory; `source` names it in errors.
shear::ShearSeries parseEngineShearRecord(const std::string& text, const std::string& source, double area, double arm);

}  // namespace powdertwin::exchange
