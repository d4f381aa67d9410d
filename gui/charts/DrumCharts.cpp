// SPDX-License-Identifier: Apache-2.0
#include "gui/charts/DrumCharts.h"

#include <QCategoryAxis>
#include <QChart>
#include <QLegend>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

#include "gui/charts/ChartStyle.h"

namespace powdertwin::charts {
namespace {

struct TimeAxis {
  double scale;  // x per frame
  QString title;
};

TimeAxis timeAxisOf(const drum::DrumAnalysis& a) {
  if (a.fps > 0) return {1.0 / a.fps, QStringLiteral("Time [s]")};
  return {1.0, QStringLiteral("Frame")};
}

QLineSeries* addLine(QChart& chart, const QString& name, int colour, double width = 1.6) {
  auto* series = new QLineSeries;
  series->setName(name);
  QPen pen(paletteColour(colour));
  pen.setWidthF(width);
  series->setPen(pen);
  chart.addSeries(series);
  return series;
}

// One picture (a photograph, a single frame) has no time series: its charts show its one value as
// a point over an axis without times, and say so.
bool singlePicture(const drum::DrumAnalysis& a) { return a.frames <= 1; }

void showAsPicture(QChart& chart, const QString& title, QValueAxis* time, const QList<QLineSeries*>& series) {
  setTitleWithDetails(chart, title, {QStringLiteral("a single picture"), QStringLiteral("no time series")});
  auto* picture = new QCategoryAxis;
  picture->setStartValue(-0.5);
  picture->append(QStringLiteral("the picture"), 0.5);
  picture->setRange(-1.0, 1.0);
  picture->setLabelsPosition(QCategoryAxis::AxisLabelsPositionCenter);
  picture->setGridLineVisible(false);
  chart.addAxis(picture, Qt::AlignBottom);
  for (QLineSeries* s : series) {
    s->detachAxis(time);
    s->attachAxis(picture);
    s->setPointsVisible(true);
    s->setMarkerSize(10.0);
  }
  chart.removeAxis(time);
  delete time;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

}  // namespace

QChart* drumCentroidChart(const drum::DrumAnalysis& a) {
  auto* chart = new QChart;
  styleChart(*chart, QStringLiteral("Bed centroid"));
  const TimeAxis t = timeAxisOf(a);
  auto* x = addLine(*chart, QStringLiteral("x (right)"), 0);
  auto* y = addLine(*chart, QStringLiteral("y (down)"), 1);
  Range values;
  for (const auto& f : a.perFrame) {
    if (!f.moments.valid()) continue;
    const double tt = static_cast<double>(f.index) * t.scale;
    x->append(tt, f.moments.centroidR.x);
    y->append(tt, f.moments.centroidR.y);
    values.add(f.moments.centroidR.x);
    values.add(f.moments.centroidR.y);
  }
  auto* axisX = addValueAxis(*chart, Qt::AlignBottom, t.title);
  auto* axisY = addValueAxis(*chart, Qt::AlignLeft, QStringLiteral("Centroid [drum radii]"));
  axisY->setProperty("shortTitle", QStringLiteral("Centroid [R]"));
  for (auto* s : {x, y}) {
    s->attachAxis(axisX);
    s->attachAxis(axisY);
  }
  setPaddedRange(*axisX, 0, std::max<double>(1.0, static_cast<double>(a.frames - 1)) * t.scale, 0.0);
  setPaddedRange(*axisY, values.lo, values.hi, 0.15);
  if (singlePicture(a)) showAsPicture(*chart, QStringLiteral("Bed centroid"), axisX, {x, y});
  return chart;
}

QChart* drumAngleChart(const drum::DrumAnalysis& a) {
  auto* chart = new QChart;
  styleChart(*chart, QStringLiteral("Dynamic angle of repose"));
  const TimeAxis t = timeAxisOf(a);
  auto* angle = addLine(*chart, QStringLiteral("dynamic angle"), 0);
  auto* flowing = addLine(*chart, QStringLiteral("flowing angle (D/5)"), 2, 1.2);
  auto* mean = addLine(*chart, QStringLiteral("time mean"), 6, 1.0);
  QPen dashed = mean->pen();
  dashed.setStyle(Qt::DashLine);
  mean->setPen(dashed);
  Range values;
  for (const auto& f : a.perFrame) {
    if (!f.surface.valid) continue;
    const double tt = static_cast<double>(f.index) * t.scale;
    if (std::isfinite(f.surface.angleDeg)) angle->append(tt, f.surface.angleDeg);
    if (std::isfinite(f.surface.flowingAngleDeg)) flowing->append(tt, f.surface.flowingAngleDeg);
    values.add(f.surface.angleDeg);
    values.add(f.surface.flowingAngleDeg);
  }
  const double tEnd = std::max<double>(1.0, static_cast<double>(a.frames - 1)) * t.scale;
  if (std::isfinite(a.angleDeg)) {
    mean->append(0, a.angleDeg);
    mean->append(tEnd, a.angleDeg);
  }
  auto* axisX = addValueAxis(*chart, Qt::AlignBottom, t.title);
  auto* axisY = addValueAxis(*chart, Qt::AlignLeft, QStringLiteral("Angle [°]"));
  for (auto* s : {angle, flowing, mean}) {
    s->attachAxis(axisX);
    s->attachAxis(axisY);
  }
  setPaddedRange(*axisX, 0, tEnd, 0.0);
  setPaddedRange(*axisY, values.lo, values.hi, 0.15);
  if (singlePicture(a)) {
    chart->removeSeries(mean);  // the mean of one value is that value
    delete mean;
    showAsPicture(*chart, QStringLiteral("Dynamic angle of repose"), axisX, {angle, flowing});
  }
  return chart;
}

QChart* drumComparisonChart(const drum::DrumAnalysis* experiment, const drum::DrumAnalysis* simulation) {
  auto* chart = new QChart;
  const QString title = QStringLiteral("Centroid and dynamic angle: experiment and simulation");
  styleChart(*chart, title);
  QList<QLineSeries*> all;
  // Each entry drawn as its line (gray or black, dashed, dotted or solid): a square of colour
  // alone cannot tell the three lines of one side apart.
  chart->legend()->setMarkerShape(QLegend::MarkerShapeFromSeries);
  // Time in s when every recording shown knows its frame rate, else frames for all.
  bool seconds = true;
  for (const auto* a : {experiment, simulation})
    if (a && !(a->fps > 0)) seconds = false;
  auto* axisX = addValueAxis(*chart, Qt::AlignBottom, seconds ? QStringLiteral("Time [s]") : QStringLiteral("Frame"));
  auto* axisCentroid = addValueAxis(*chart, Qt::AlignLeft, QStringLiteral("Centroid [drum radii]"));
  axisCentroid->setProperty("shortTitle", QStringLiteral("Centroid [R]"));
  auto* axisAngle = addValueAxis(*chart, Qt::AlignRight, QStringLiteral("Dynamic angle [°]"));
  axisAngle->setGridLineVisible(false);
  Range centroid, angle, time;
  time.add(0.0);
  const auto draw = [&](const drum::DrumAnalysis& a, const QString& who, const QColor& colour, double width) {
    const double scale = seconds ? 1.0 / a.fps : 1.0;
    const auto add = [&](const QString& what, Qt::PenStyle style, QValueAxis* y) {
      auto* series = new QLineSeries;
      series->setName(who + QStringLiteral(" ") + what);
      QPen pen(colour);
      pen.setWidthF(width);
      pen.setStyle(style);
      // Dashes and dots of the same length in pixels on the broad and the thin line (Qt scales
      // them with the width), short enough to show in a legend entry.
      if (style != Qt::SolidLine) {
        pen.setCapStyle(Qt::FlatCap);
        pen.setDashPattern(style == Qt::DashLine ? QList<qreal>{7.0 / width, 4.0 / width} : QList<qreal>{2.0 / width, 3.0 / width});
      }
      series->setPen(pen);
      chart->addSeries(series);
      series->attachAxis(axisX);
      series->attachAxis(y);
      all.append(series);
      return series;
    };
    auto* x = add(QStringLiteral("centroid x"), Qt::DashLine, axisCentroid);
    auto* y = add(QStringLiteral("centroid y"), Qt::DotLine, axisCentroid);
    auto* ang = add(QStringLiteral("dynamic angle"), Qt::SolidLine, axisAngle);
    QList<QPointF> px, py, pa;
    for (const auto& f : a.perFrame) {
      const double t = static_cast<double>(f.index) * scale;
      time.add(t);
      if (f.moments.valid()) {
        px.append(QPointF(t, f.moments.centroidR.x));
        py.append(QPointF(t, f.moments.centroidR.y));
        centroid.add(f.moments.centroidR.x);
        centroid.add(f.moments.centroidR.y);
      }
      if (f.surface.valid && std::isfinite(f.surface.angleDeg)) {
        pa.append(QPointF(t, f.surface.angleDeg));
        angle.add(f.surface.angleDeg);
      }
    }
    x->replace(px);
    y->replace(py);
    ang->replace(pa);
  };
  if (experiment) draw(*experiment, QStringLiteral("experiment"), QColor(170, 170, 170), 4.0);
  if (simulation) draw(*simulation, QStringLiteral("simulation"), QColor(0, 0, 0), 1.6);
  setPaddedRange(*axisX, 0, std::max(time.hi, seconds ? 0.04 : 1.0), 0.0);
  setPaddedRange(*axisCentroid, centroid.lo, centroid.hi, 0.15);
  setPaddedRange(*axisAngle, angle.lo, angle.hi, 0.15);
  // Photographs only (a GranuDrum's against a residence picture): one point each, said so.
  const bool pictures = (experiment || simulation) && (!experiment || singlePicture(*experiment)) &&
                        (!simulation || singlePicture(*simulation));
  if (pictures) showAsPicture(*chart, title, axisX, all);
  return chart;
}

}  // namespace powdertwin::charts
