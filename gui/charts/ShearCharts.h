// SPDX-License-Identifier: Apache-2.0
#pragma once
// Charts of one shear test, the same for the GUI's shear view and the CLI's `shear plot`:
// the recorded series with the points the segmentation found, and the σ–τ diagram with the
// yield locus and both Mohr circles. The caller owns the returned chart.
#include <vector>

#include "libanalysis/shear/LocusEvaluation.h"
#include "libanalysis/shear/ShearCurveComparison.h"
#include "libanalysis/shear/ShearPoints.h"
#include "libanalysis/shear/ShearSeries.h"

class QChart;
class QString;

namespace powdertwin::charts {

// Shear and normal stress [kPa] over time [s]; marks each pre-shear's steady point, each
// peak (incipient flow) and each steady value after a peak.
QChart* shearSeriesChart(const shear::ShearSeries& series, const std::vector<shear::ShearPoints>& loci,
                         const QString& title);

// σ–τ diagram [kPa]: shear points, pre-shear point, the yield locus from −σt to its tangent
// point, the steady-state circle (σ1, σ2), the unconfined yield circle (σc) and the effective
// yield locus (φe). Marked for equal axis scales so circles stay round.
QChart* yieldLocusChart(const shear::LocusEvaluation& evaluation, const QString& title);

// Two yield loci on one σ–τ diagram [kPa], each with its shear points, pre-shear point and
// steady-state circle: the measured one light grey, the simulated one black (as the overlays).
// Equal axis scales.
QChart* yieldLociChart(const shear::LocusEvaluation& measured, const shear::LocusEvaluation& simulated,
                       const QString& title);

// A measured and a simulated test overlaid on the measured time axis [s]: the measured τ light
// grey and broad, the simulated τ black (the simulated samples mapped phase by phase), R² in the
// title.
QChart* shearComparisonChart(const shear::ShearCurveComparison& comparison, const QString& title);

}  // namespace powdertwin::charts
