// SPDX-License-Identifier: Apache-2.0
#include "gui/charts/ShearRepeatCharts.h"

#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <QScatterSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "gui/charts/ChartStyle.h"

namespace powdertwin::charts {
namespace {

constexpr double kKpa = 1e-3;

double orZero(double v) { return std::isfinite(v) ? v : 0.0; }

struct Axes {
  QValueAxis* x;
  QValueAxis* y;
};

void attach(QChart& chart, QAbstractSeries* series, const Axes& axes, bool inLegend = true) {
  chart.addSeries(series);
  series->attachAxis(axes.x);
  series->attachAxis(axes.y);
  if (!inLegend)
    for (QLegendMarker* m : chart.legend()->markers(series)) m->setVisible(false);
}

// A ± bar as its own short line (Qt Charts has no error-bar series), with end caps.
void addErrorBar(QChart& chart, const Axes& axes, QPointF from, QPointF to, QColor colour, bool vertical,
                 double cap) {
  auto* bar = new QLineSeries;
  QPen pen(colour);
  pen.setWidthF(1.2);
  bar->setPen(pen);
  bar->append(from);
  bar->append(to);
  attach(chart, bar, axes, false);
  for (QPointF end : {from, to}) {
    auto* c = new QLineSeries;
    c->setPen(pen);
    if (vertical) {
      c->append(end.x() - cap, end.y());
      c->append(end.x() + cap, end.y());
    } else {
      c->append(end.x(), end.y() - cap);
      c->append(end.x(), end.y() + cap);
    }
    attach(chart, c, axes, false);
  }
}

QScatterSeries* markerSeries(const QString& name, QColor colour, bool filled,
                             QScatterSeries::MarkerShape shape = QScatterSeries::MarkerShapeCircle) {
  auto* s = new QScatterSeries;
  s->setName(name);
  s->setMarkerShape(shape);
  s->setMarkerSize(10);
  s->setColor(filled ? colour : QColor(Qt::white));
  s->setBorderColor(colour);
  QPen pen(colour);
  pen.setWidthF(1.8);
  s->setPen(pen);
  return s;
}

std::vector<std::string> samplesOf(const std::vector<shear::RepeatSummary>& repeats) {
  std::vector<std::string> samples;
  for (const auto& r : repeats)
    if (std::find(samples.begin(), samples.end(), r.sample) == samples.end()) samples.push_back(r.sample);
  return samples;
}

QString sampleName(const std::string& s) { return s.empty() ? QStringLiteral("(unnamed sample)") : QString::fromStdString(s); }

}  // namespace

QChart* flowFunctionChart(const std::vector<shear::RepeatSummary>& repeats) {
  auto* chart = new QChart;
  styleChart(*chart, QStringLiteral("Flow function (mean ± std over repeats)"));
  Axes axes{addValueAxis(*chart, Qt::AlignBottom, QStringLiteral("Consolidation stress σ₁ [kPa]")),
            addValueAxis(*chart, Qt::AlignLeft, QStringLiteral("Unconfined yield strength σc [kPa]"))};
  double xMax = 0, yMax = 0;
  for (const auto& r : repeats) {
    xMax = std::max(xMax, orZero(r.sigma1.mean + orZero(r.sigma1.std)) * kKpa);
    yMax = std::max(yMax, orZero(r.sigmaC.mean + orZero(r.sigmaC.std)) * kKpa);
  }
  if (xMax <= 0) xMax = 1;
  if (yMax <= 0) yMax = 1;
  xMax *= 1.08;
  yMax *= 1.15;
  // Jenike's boundaries σc = σ1 / ffc, clipped to the plot.
  bool first = true;
  for (double ffc : {1.0, 2.0, 4.0, 10.0}) {
    auto* guide = new QLineSeries;
    guide->setName(QStringLiteral("ffc = 1, 2, 4, 10"));
    QPen pen(QColor(170, 170, 170));
    pen.setStyle(Qt::DashLine);
    pen.setWidthF(1.0);
    guide->setPen(pen);
    const double xEnd = std::min(xMax, yMax * ffc);
    guide->append(0, 0);
    guide->append(xEnd, xEnd / ffc);
    attach(*chart, guide, axes, first);
    first = false;
  }
  const auto samples = samplesOf(repeats);
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const QColor colour = paletteColour(static_cast<int>(s));
    auto* line = new QLineSeries;
    QPen pen(colour);
    pen.setWidthF(1.2);
    line->setPen(pen);
    auto* points = markerSeries(sampleName(samples[s]), colour, true);
    for (const auto& r : repeats) {
      if (r.sample != samples[s] || !std::isfinite(r.sigma1.mean) || !std::isfinite(r.sigmaC.mean)) continue;
      const QPointF p(r.sigma1.mean * kKpa, r.sigmaC.mean * kKpa);
      points->append(p);
      line->append(p);
      const double sx = orZero(r.sigma1.std) * kKpa, sy = orZero(r.sigmaC.std) * kKpa;
      if (sy > 0) addErrorBar(*chart, axes, {p.x(), p.y() - sy}, {p.x(), p.y() + sy}, colour, true, xMax * 0.006);
      if (sx > 0) addErrorBar(*chart, axes, {p.x() - sx, p.y()}, {p.x() + sx, p.y()}, colour, false, yMax * 0.01);
    }
    attach(*chart, line, axes, false);
    attach(*chart, points, axes);
  }
  axes.x->setRange(0, xMax);
  axes.y->setRange(0, yMax);
  axes.x->applyNiceNumbers();
  axes.y->applyNiceNumbers();
  return chart;
}

QChart* frictionCoefficientChart(const std::vector<shear::RepeatSummary>& repeats) {
  auto* chart = new QChart;
  styleChart(*chart, QStringLiteral("Friction coefficients (mean ± std over repeats)"));
  Axes axes{addValueAxis(*chart, Qt::AlignBottom, QStringLiteral("Pre-shear normal stress σpre [kPa]")),
            addValueAxis(*chart, Qt::AlignLeft, QStringLiteral("Friction coefficient μ [–]"))};
  double xMax = 0, yLo = std::numeric_limits<double>::infinity(), yHi = -yLo;
  for (const auto& r : repeats) {
    xMax = std::max(xMax, r.nominalPreshear * kKpa);
    for (const auto* m : {&r.staticFriction, &r.dynamicFriction}) {
      if (!std::isfinite(m->mean)) continue;
      yLo = std::min(yLo, m->mean - orZero(m->std));
      yHi = std::max(yHi, m->mean + orZero(m->std));
    }
  }
  if (xMax <= 0) xMax = 1;
  const auto samples = samplesOf(repeats);
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const QColor colour = paletteColour(static_cast<int>(s));
    auto* staticPts = markerSeries(sampleName(samples[s]) + QStringLiteral(" μs"), colour, true);
    auto* dynamicPts = markerSeries(sampleName(samples[s]) + QStringLiteral(" μd"), colour, false,
                                    QScatterSeries::MarkerShapeRectangle);
    for (const auto& r : repeats) {
      if (r.sample != samples[s]) continue;
      const double x = r.nominalPreshear * kKpa;
      for (auto [m, series] : {std::pair{&r.staticFriction, staticPts}, std::pair{&r.dynamicFriction, dynamicPts}}) {
        if (!std::isfinite(m->mean)) continue;
        series->append(x, m->mean);
        if (std::isfinite(m->std) && m->std > 0)
          addErrorBar(*chart, axes, {x, m->mean - m->std}, {x, m->mean + m->std}, colour, true, xMax * 0.01);
      }
    }
    attach(*chart, staticPts, axes);
    attach(*chart, dynamicPts, axes);
  }
  axes.x->setRange(0, xMax * 1.12);
  axes.x->applyNiceNumbers();
  setPaddedRange(*axes.y, yLo, yHi, 0.2);
  return chart;
}

}  // namespace powdertwin::charts
