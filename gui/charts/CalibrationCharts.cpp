// SPDX-License-Identifier: Apache-2.0
#include "gui/charts/CalibrationCharts.h"

#include <QChart>
#include <QLogValueAxis>
#include <QPen>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

#include "gui/charts/ChartStyle.h"

namespace powdertwin::charts {

QChart* convergenceChart(const std::vector<double>& objectives) {
  auto* chart = new QChart;
  styleChart(*chart, QStringLiteral("Calibration: objective per trial"));
  auto* trials = new QScatterSeries;
  trials->setName(QStringLiteral("trial"));
  trials->setMarkerSize(8);
  trials->setColor(paletteColour(0));
  auto* best = new QLineSeries;
  best->setName(QStringLiteral("best so far"));
  QPen pen(paletteColour(1));
  pen.setWidthF(2.0);
  best->setPen(pen);
  double lo = INFINITY, hi = 0.0, running = INFINITY;
  for (std::size_t k = 0; k < objectives.size(); ++k) {
    const double j = objectives[k];
    if (!std::isfinite(j)) continue;
    const double v = std::max(j, 1e-3);  // a log axis cannot show 0
    trials->append(static_cast<double>(k + 1), v);
    running = std::min(running, v);
    best->append(static_cast<double>(k + 1), running);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  chart->addSeries(trials);
  chart->addSeries(best);
  auto* x = addValueAxis(*chart, Qt::AlignBottom, QStringLiteral("Trial"));
  x->setLabelFormat(QStringLiteral("%d"));
  const double trialsShown = std::max<double>(2.0, static_cast<double>(objectives.size()));
  x->setRange(0.5, trialsShown + 0.5);
  // Ticks on whole trials only (a %d label on a tick at 1.75 would read "2" twice): every
  // trial, or every 2nd, 5th, 10th ... so that about ten are labelled.
  double step = 1.0;
  for (const double s : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0})
    if (trialsShown / s <= 10.0) {
      step = s;
      break;
    }
  x->setTickType(QValueAxis::TicksDynamic);
  x->setTickAnchor(step > 1.0 ? 0.0 : 1.0);
  x->setTickInterval(step);
  auto* y = new QLogValueAxis;
  y->setTitleText(QStringLiteral("Objective (noise units²)"));
  y->setLabelFormat(QStringLiteral("%g"));
  y->setBase(10);
  chart->addAxis(y, Qt::AlignLeft);
  for (auto* s : std::initializer_list<QXYSeries*>{trials, best}) {
    s->attachAxis(x);
    s->attachAxis(y);
  }
  // Whole decades, so that the axis has at least two labels, with the minor lines between them.
  if (std::isfinite(lo))
    y->setRange(std::pow(10.0, std::floor(std::log10(lo / 1.5))), std::pow(10.0, std::ceil(std::log10(hi * 1.5))));
  y->setMinorTickCount(8);
  return chart;
}

}  // namespace powdertwin::charts
