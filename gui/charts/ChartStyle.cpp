#include "gui/charts/ChartStyle.h"

#include <QChart>
#include <QFont>
#include <QLegend>
#include <QPen>
#include <QValueAxis>

#include <array>
#include <cmath>

namespace powdertwin::charts {

QColor paletteColour(int index) {
  static const std::array<QColor, 7> colours = {QColor(0, 114, 178),  QColor(213, 94, 0),  QColor(0, 158, 115),
                                                QColor(204, 121, 167), QColor(230, 159, 0), QColor(86, 180, 233),
                                                QColor(0, 0, 0)};
  return colours[static_cast<std::size_t>(index) % colours.size()];
}

void styleChart(QChart& chart, const QString& title) {
  chart.setTitle(title);
  QFont font = chart.titleFont();
  font.setPointSizeF(11.5);
  font.setBold(true);
  chart.setTitleFont(font);
  chart.setBackgroundBrush(Qt::white);
  chart.setPlotAreaBackgroundVisible(false);
  chart.setMargins(QMargins(6, 6, 6, 6));
  chart.legend()->setAlignment(Qt::AlignBottom);
  chart.setAnimationOptions(QChart::NoAnimation);
}

QValueAxis* addValueAxis(QChart& chart, Qt::Alignment side, const QString& title) {
  auto* axis = new QValueAxis;
  axis->setTitleText(title);
  axis->setGridLineColor(QColor(225, 225, 225));
  axis->setMinorGridLineVisible(false);
  axis->setLabelFormat("%.4g");
  QPen line(QColor(90, 90, 90));
  line.setWidthF(1.0);
  axis->setLinePen(line);
  chart.addAxis(axis, side);
  return axis;
}

void setPaddedRange(QValueAxis& axis, double lo, double hi, double pad) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = 0;
    hi = 1;
  }
  if (hi - lo < 1e-12) {
    const double half = std::max(std::abs(lo) * 0.05, 1e-9);
    lo -= half;
    hi += half;
  }
  const double margin = (hi - lo) * pad;
  axis.setRange(lo - margin, hi + margin);
  axis.applyNiceNumbers();
}

}  // namespace powdertwin::charts
