// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/twin/ShearTwinMatch.h"

#include <stdexcept>
#include <string>

#include "libanalysis/common/InputError.h"
#include "libanalysis/shear/ShearCurveComparison.h"
#include "libanalysis/shear/ShearEvaluation.h"
#include "libanalysis/shear/ShearExportReader.h"

namespace powdertwin::twin {

shear::ShearSeries matchMeasuredExport(const std::filesystem::path& file, ShearCellSetup& setup) {
  const shear::ShearExport ex = shear::readShearExport(file);
  if (ex.kind != shear::ShearExport::Kind::TimeSeries)
    throw InputError(file.string(), "holds evaluated points, not a time series: matching the twin needs the series");
  const std::vector<shear::EvaluatedLocus> loci = shear::evaluateShearExport(ex);
  if (loci.empty()) throw InputError(file.string(), "no yield locus to match the twin to");
  try {
    matchMeasuredLoads(setup, ex.metadata, loci.front().result.points);
  } catch (const std::invalid_argument& e) {
    throw InputError(file.string(), std::string("first locus: ") + e.what());
  }
  return shear::firstLocusSeries(ex.series);
}

}  // namespace powdertwin::twin
