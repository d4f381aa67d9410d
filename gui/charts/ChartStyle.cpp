// SPDX-License-Identifier: Apache-2.0
#include "gui/charts/ChartStyle.h"

#include <QChart>
#include <QFont>
#include <QFontMetricsF>
#include <QGraphicsLayout>
#include <QLegend>
#include <QLegendMarker>
#include <QMargins>
#include <QPen>
#include <QVariant>
#include <QValueAxis>

#include <algorithm>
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

void setTitleWithDetails(QChart& chart, const QString& title, const QStringList& details) {
  chart.setProperty("titleText", title);
  chart.setProperty("titleDetails", details);
  chart.setTitle(details.isEmpty() ? title
                                   : title + QStringLiteral("<br><span style='font-weight:normal'>") +
                                         details.join(QStringLiteral(", ")) + QStringLiteral("</span>"));
}

namespace {
void fitLegend(QChart& chart, const QSizeF& size, const QMargins& base);
bool fitAxisTitles(QChart& chart);
}  // namespace

void fitToSize(QChart& chart, const QSizeF& size) {
  // The chart's own margins, before any legend rows were added below them.
  if (!chart.property("baseMargins").isValid()) chart.setProperty("baseMargins", QVariant::fromValue(chart.margins()));
  const QMargins base = chart.property("baseMargins").value<QMargins>();
  const double room = size.width() - base.left() - base.right() - 24.0;
  if (room <= 0) return;
  const QStringList details = chart.property("titleDetails").toStringList();
  if (!details.isEmpty()) {
    QFont plain = chart.titleFont();
    plain.setBold(false);
    const QFontMetricsF fm(plain);
    QStringList lines;
    QString current;
    for (const QString& item : details) {
      const QString joined = current.isEmpty() ? item : current + QStringLiteral(", ") + item;
      if (!current.isEmpty() && fm.horizontalAdvance(joined + QStringLiteral(",")) > room) {
        lines << current + QStringLiteral(",");
        current = item;
      } else {
        current = joined;
      }
    }
    lines << current;
    // Centred as a block of lines: a rich-text title aligns its lines to the left otherwise.
    chart.setTitle(QStringLiteral("<center>") + chart.property("titleText").toString() +
                   QStringLiteral("<br><span style='font-weight:normal'>") + lines.join(QStringLiteral("<br>")) +
                   QStringLiteral("</span></center>"));
  }
  fitLegend(chart, size, base);
  // Lay out now: a chart that is not rebuilt after a resize would keep its old layout until
  // something else moved it. Then the axis titles, against the plot area that layout gave.
  const auto layOut = [&chart] {
    if (QGraphicsLayout* layout = chart.layout()) {
      layout->invalidate();
      layout->activate();
    }
  };
  layOut();
  if (fitAxisTitles(chart)) layOut();
}

namespace {

void fitLegend(QChart& chart, const QSizeF& size, const QMargins& base) {
  QLegend* legend = chart.legend();
  if (!legend || !legend->isVisible()) return;
  // Rows of entries (marker, gap, label, space to the next), filled left to right.
  const QFontMetricsF fm(legend->font());
  const double entryHeight = std::max(fm.height(), 12.0) + 8.0;
  const double legendWidth = size.width() - base.left() - base.right() - 12.0;
  int rows = 1;
  double x = 0.0;
  for (QLegendMarker* m : legend->markers()) {
    if (!m->isVisible()) continue;
    const double w = fm.height() + 14.0 + fm.horizontalAdvance(m->label());
    if (x > 0.0 && x + w > legendWidth) {
      ++rows;
      x = 0.0;
    }
    x += w;
  }
  if (rows == 1) {
    // One row fits: the legend takes its place in the chart's layout.
    if (!legend->isAttachedToChart()) legend->attachToChart();
    chart.setMargins(base);
    legend->setAlignment(Qt::AlignBottom);
  } else {
    // More rows: a detached legend wraps its entries; the chart keeps a strip free for it below.
    const double strip = rows * entryHeight + 6.0;
    legend->detachFromChart();
    legend->setAlignment(Qt::AlignTop);  // detached, rows fill from the strip's top in the entries' order
    legend->setBackgroundVisible(false);
    // The strip starts a gap below the axis title; the rows' estimate errs on the generous side.
    const double gap = 12.0;
    chart.setMargins(QMargins(base.left(), base.top(), base.right(), base.bottom() + static_cast<int>(std::ceil(strip + gap))));
    legend->setGeometry(QRectF(base.left() + 6.0, size.height() - base.bottom() - strip, legendWidth, strip));
    legend->update();
  }
}

QString shortAxisTitle(const QString& title) {
  // "Shear stress τ [kPa]" -> "τ [kPa]": from the word before the unit on.
  const QStringList words = title.split(QLatin1Char(' '), Qt::SkipEmptyParts);
  for (int k = 1; k < words.size(); ++k)
    if (words[k].startsWith(QLatin1Char('[')) || words[k].startsWith(QLatin1Char('(')))
      return QStringList(words.mid(k - 1)).join(QLatin1Char(' '));
  return title;
}

bool fitAxisTitles(QChart& chart) {
  const QRectF plot = chart.plotArea();
  if (plot.isEmpty()) return false;
  bool changed = false;
  for (QAbstractAxis* axis : chart.axes()) {
    if (!axis->isTitleVisible() || axis->titleText().isEmpty()) continue;
    // The full title is kept on the axis; a short one stands in while the full one does not fit.
    if (!axis->property("fullTitle").isValid()) axis->setProperty("fullTitle", axis->titleText());
    const QString full = axis->property("fullTitle").toString();
    const double room = axis->orientation() == Qt::Vertical ? plot.height() : plot.width();
    // A chart may name the short form itself ("Centroid [R]" for "Centroid [drum radii]").
    const QString brief = axis->property("shortTitle").isValid() ? axis->property("shortTitle").toString() : shortAxisTitle(full);
    const QString wanted = QFontMetricsF(axis->titleFont()).horizontalAdvance(full) + 8.0 > room ? brief : full;
    if (wanted != axis->titleText()) {
      axis->setTitleText(wanted);
      changed = true;
    }
  }
  return changed;
}

}  // namespace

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
