#pragma once
// The look shared by the application's charts (and their PNG/SVG exports): white plot area,
// light grid, axis titles with units, one colour per quantity.
#include <QColor>
#include <QString>

class QChart;
class QValueAxis;
class QXYSeries;

namespace powdertwin::charts {

// Colour-blind-safe palette (Okabe–Ito), in the order series are added.
QColor paletteColour(int index);

// Title, white background, legend at the bottom.
void styleChart(QChart& chart, const QString& title);

// A value axis with its title ("Time [s]") and a light grid, attached to chart and series.
QValueAxis* addValueAxis(QChart& chart, Qt::Alignment side, const QString& title);

// Pads [lo, hi] by a fraction so curves never touch the frame; NaN-safe.
void setPaddedRange(QValueAxis& axis, double lo, double hi, double pad = 0.05);

}  // namespace powdertwin::charts
