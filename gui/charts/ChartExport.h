// SPDX-License-Identifier: Apache-2.0
#pragma once
// Renders a chart to a file without a screen: PNG (raster, at a chosen pixel size) or SVG
// (vector). The CLI and the GUI's "Export plot" both come through here.
#include <QString>
#include <QSize>

#include <vector>

class QChart;

namespace powdertwin::charts {

// The format follows the file's extension (.png or .svg); anything else throws
// std::invalid_argument naming the extension. Written atomically.
void exportChart(QChart& chart, const QString& path, QSize size = QSize(1000, 700));

// Several charts side by side in one figure (a report panel), each `size` large.
void exportCharts(const std::vector<QChart*>& charts, const QString& path, QSize size = QSize(900, 700));

// A chart whose "equalAspect" property is true gets its y-axis range widened (or its x-axis
// range, when that is the smaller change) so one unit on both axes is equally long, e.g. for
// Mohr circles. Call after the chart has its final size; exportChart does.
void applyEqualAspect(QChart& chart);

}  // namespace powdertwin::charts
