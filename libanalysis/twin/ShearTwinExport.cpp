// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/twin/ShearTwinExport.h"

#include "libdem/io/AtomicFile.h"

namespace powdertwin::twin {

shear::ExportStyle shearTwinExportStyle() {
  shear::ExportStyle style = shear::englishTabStyle();
  style.name = "powdertwin shear cell twin";
  style.lidHeight = true;
  style.phaseColumn = true;
  style.shearArea = true;
  return style;
}

void writeShearTwinExport(const std::filesystem::path& file, const shear::ShearSeries& series) {
  writeTextAtomically(file, shear::writeShearSeries(series, shearTwinExportStyle()));
}

}  // namespace powdertwin::twin
