#pragma once
// Renders a chart to a file without a screen: PNG (raster, at a chosen pixel size) or SVG
// (vector). The CLI and the GUI's "Export plot" both come through here.
#include <QString>
#include <QSize>

class QChart;

namespace powdertwin::charts {

// The format follows the file's extension (.png or .svg); anything else throws
// std::invalid_argument naming the extension. Written atomically.
void exportChart(QChart& chart, const QString& path, QSize size = QSize(1000, 700));

}  // namespace powdertwin::charts
