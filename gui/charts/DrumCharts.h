// SPDX-License-Identifier: Apache-2.0
#pragma once
// Charts of one drum recording (the GUI's Drum view; the CLI may render them offscreen):
// the bed centroid and the dynamic / flowing angle over time. x is time in s when the frame
// rate is known, else the frame number.
#include "libanalysis/drum/DrumAnalysis.h"

class QChart;

namespace powdertwin::charts {

// Centroid relative to the drum centre in drum radii (x right, y down, as the image).
QChart* drumCentroidChart(const drum::DrumAnalysis& analysis);

// Dynamic angle (angle window) and flowing angle (central chord), degrees, with the time mean.
QChart* drumAngleChart(const drum::DrumAnalysis& analysis);

// Experiment against simulation (the Compare view's drum page): the centroid x and y in drum
// radii (left axis) and the dynamic angle in degrees (right axis) over time, experiment light
// gray and broad, simulation black, as the paper's Figures 8-10; x dashed, y dotted, the angle
// solid. Either may be null (only the other is drawn).
QChart* drumComparisonChart(const drum::DrumAnalysis* experiment, const drum::DrumAnalysis* simulation);

}  // namespace powdertwin::charts
