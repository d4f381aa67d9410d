// SPDX-License-Identifier: Apache-2.0
#pragma once
// The look shared by the application's charts (and their PNG/SVG exports): white plot area,
// light grid, axis titles with units, one colour per quantity.
#include <QColor>
#include <QSizeF>
#include <QString>
#include <QStringList>

class QChart;
class QValueAxis;
class QXYSeries;

namespace powdertwin::charts {

// Colour-blind-safe palette (Okabe–Ito), in the order series are added.
QColor paletteColour(int index);

// Title, white background, legend at the bottom.
void styleChart(QChart& chart, const QString& title);

// A title with a line of details below it in normal weight ("σ1 = 7.80 kPa, σ2 = ..."): the
// details are kept apart (chart properties) so that fitToSize can wrap them between items.
void setTitleWithDetails(QChart& chart, const QString& title, const QStringList& details);

// Lays the chart's text out for its size on screen or in an export: the title's details wrapped
// into as many lines as they need, the legend's entries into as many rows below the plot, and an
// axis title that is longer than its axis shortened to its symbol and unit ("τ [kPa]", or the
// axis' "shortTitle" property when the chart names one), so that no label is cut short.
void fitToSize(QChart& chart, const QSizeF& size);

// A value axis with its title ("Time [s]") and a light grid, attached to chart and series.
QValueAxis* addValueAxis(QChart& chart, Qt::Alignment side, const QString& title);

// Pads [lo, hi] by a fraction so curves never touch the frame; NaN-safe.
void setPaddedRange(QValueAxis& axis, double lo, double hi, double pad = 0.05);

}  // namespace powdertwin::charts
