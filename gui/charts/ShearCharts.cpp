// SPDX-License-Identifier: Apache-2.0
#include "gui/charts/ShearCharts.h"

#include <QChart>
#include <QFont>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <QScatterSeries>
#include <QString>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

#include "gui/charts/ChartStyle.h"

namespace powdertwin::charts {

namespace {

constexpr double kKPa = 1e-3;
constexpr double kDeg = 180.0 / M_PI;

// Okabe–Ito colours (safe for colour-blind readers).
const QColor kBlue(0, 114, 178), kOrange(213, 94, 0), kGreen(0, 158, 115), kPurple(204, 121, 167),
    kYellow(230, 159, 0), kGrey(110, 110, 110), kBlack(0, 0, 0);

QChart* newChart(const QString& title) {
  auto* chart = new QChart;
  chart->setTitle(title);
  QFont f = chart->titleFont();
  f.setPointSizeF(12);
  f.setBold(true);
  chart->setTitleFont(f);
  chart->setBackgroundBrush(Qt::white);
  chart->setMargins(QMargins(8, 8, 8, 8));
  chart->setAnimationOptions(QChart::NoAnimation);
  chart->legend()->setAlignment(Qt::AlignBottom);
  QFont lf = chart->legend()->font();
  lf.setPointSizeF(9.5);
  chart->legend()->setFont(lf);
  return chart;
}

QValueAxis* axis(QChart* chart, Qt::Alignment side, const QString& title) {
  auto* a = new QValueAxis;
  a->setTitleText(title);
  QFont f = a->titleFont();
  f.setPointSizeF(10.5);
  f.setBold(false);
  a->setTitleFont(f);
  a->setGridLineColor(QColor(228, 228, 228));
  a->setLinePenColor(QColor(80, 80, 80));
  a->setLabelFormat("%.3g");
  chart->addAxis(a, side);
  return a;
}

QLineSeries* line(QChart* chart, const QString& name, const QColor& colour, double width, Qt::PenStyle style,
                  QValueAxis* x, QValueAxis* y) {
  auto* s = new QLineSeries;
  s->setName(name);
  QPen pen(colour);
  pen.setWidthF(width);
  pen.setStyle(style);
  s->setPen(pen);
  chart->addSeries(s);
  s->attachAxis(x);
  s->attachAxis(y);
  return s;
}

QScatterSeries* marks(QChart* chart, const QString& name, const QColor& colour, QScatterSeries::MarkerShape shape,
                      double size, QValueAxis* x, QValueAxis* y, bool hollow = false) {
  auto* s = new QScatterSeries;
  s->setName(name);
  s->setMarkerShape(shape);
  s->setMarkerSize(size);
  s->setColor(hollow ? Qt::white : colour);
  s->setBorderColor(hollow ? colour : colour.darker(130));
  QPen pen(hollow ? colour : colour.darker(130));
  pen.setWidthF(hollow ? 2.0 : 1.0);
  s->setPen(pen);
  chart->addSeries(s);
  s->attachAxis(x);
  s->attachAxis(y);
  return s;
}

void range(QValueAxis* a, double lo, double hi, double pad = 0.04) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi <= lo) {
    lo = 0;
    hi = 1;
  }
  const double m = (hi - lo) * pad;
  a->setRange(lo - m, hi + m);
  a->applyNiceNumbers();
}

// Upper half of a Mohr circle (τ ≥ 0), as a polyline.
void addCircle(QLineSeries* s, double centre, double radius) {
  constexpr int n = 180;
  for (int i = 0; i <= n; ++i) {
    const double a = M_PI * i / n;
    s->append((centre + radius * std::cos(a)) * kKPa, radius * std::sin(a) * kKPa);
  }
}

QString kPaText(double pa) { return QString::number(pa * kKPa, 'f', 2) + QStringLiteral(" kPa"); }

}  // namespace

QChart* shearSeriesChart(const shear::ShearSeries& series, const std::vector<shear::ShearPoints>& loci,
                         const QString& title) {
  QChart* chart = newChart(title);
  QValueAxis* x = axis(chart, Qt::AlignBottom, QStringLiteral("Time t [s]"));
  x->setLabelFormat("%.0f");
  QValueAxis* y = axis(chart, Qt::AlignLeft, QStringLiteral("Stress [kPa]"));
  auto* normal = line(chart, QStringLiteral("Normal stress σ"), kGrey, 1.4, Qt::SolidLine, x, y);
  auto* shearLine = line(chart, QStringLiteral("Shear stress τ"), kBlue, 1.6, Qt::SolidLine, x, y);
  double top = 0;
  // Thin long series so a chart of hours of data stays light (at most ~4000 points per line).
  const std::size_t step = std::max<std::size_t>(1, series.size() / 4000);
  QList<QPointF> pn, ps;
  for (std::size_t i = 0; i < series.size(); i += step) {
    pn.append(QPointF(series.time[i], series.normalStress[i] * kKPa));
    ps.append(QPointF(series.time[i], series.shearStress[i] * kKPa));
    top = std::max({top, series.normalStress[i], series.shearStress[i]});
  }
  normal->replace(pn);
  shearLine->replace(ps);
  auto* pre = marks(chart, QStringLiteral("Pre-shear (steady state)"), kGreen, QScatterSeries::MarkerShapeRectangle, 10, x, y);
  auto* peak = marks(chart, QStringLiteral("Peak (incipient flow)"), kOrange, QScatterSeries::MarkerShapeTriangle, 12, x, y);
  auto* steady = marks(chart, QStringLiteral("Steady after peak"), kPurple, QScatterSeries::MarkerShapeCircle, 9, x, y, true);
  for (const auto& l : loci) {
    for (std::size_t k = 0; k < l.preshears.size(); ++k)
      if (k < l.preshearTimes.size() && l.preshearTimes[k] > 0) pre->append(l.preshearTimes[k], l.preshears[k].tau * kKPa);
    for (const auto& p : l.points) {
      if (p.timePeak > 0) peak->append(p.timePeak, p.tauPeak * kKPa);
      if (p.hasSteady && p.timeSteady > 0) steady->append(p.timeSteady, p.tauSteady * kKPa);
    }
  }
  range(x, series.time.empty() ? 0 : series.time.front(), series.time.empty() ? 1 : series.time.back(), 0.0);
  range(y, 0, top * kKPa * 1.05, 0.0);
  return chart;
}

QChart* shearComparisonChart(const shear::ShearCurveComparison& c, const QString& title) {
  QChart* chart = newChart(title);
  if (std::isfinite(c.r2))
    setTitleWithDetails(*chart, title,
                        {QStringLiteral("R² = %1 over %2 samples").arg(c.r2, 0, 'f', 3).arg(c.samples),
                         QStringLiteral("%1 paired phases").arg(c.phases.size()),
                         QStringLiteral("rms %1").arg(kPaText(c.rmsDifference))});
  QValueAxis* x = axis(chart, Qt::AlignBottom, QStringLiteral("Time t [s] (measured)"));
  x->setLabelFormat("%.0f");
  QValueAxis* y = axis(chart, Qt::AlignLeft, QStringLiteral("Shear stress τ [kPa]"));
  // One line per phase, so that the load changes between them are not drawn as if measured.
  double top = 0;
  for (std::size_t k = 0; k < c.phases.size(); ++k) {
    auto* measured = line(chart, QStringLiteral("Experiment"), QColor(170, 170, 170), 4.0, Qt::SolidLine, x, y);
    auto* simulated = line(chart, QStringLiteral("Simulation"), kBlack, 1.6, Qt::SolidLine, x, y);
    if (k > 0) {
      for (auto* s : {measured, simulated}) chart->legend()->markers(s).front()->setVisible(false);
    }
    QList<QPointF> pm, ps;
    const std::size_t end = c.phases[k].first + c.phases[k].samples;
    for (std::size_t i = c.phases[k].first; i < end && i < c.time.size(); ++i) {
      pm.append(QPointF(c.time[i], c.tauMeasured[i] * kKPa));
      ps.append(QPointF(c.time[i], c.tauSimulated[i] * kKPa));
      top = std::max({top, c.tauMeasured[i], c.tauSimulated[i]});
    }
    measured->replace(pm);
    simulated->replace(ps);
  }
  range(x, c.time.empty() ? 0 : c.time.front(), c.time.empty() ? 1 : c.time.back(), 0.0);
  range(y, 0, top * kKPa * 1.05, 0.0);
  return chart;
}

QChart* yieldLocusChart(const shear::LocusEvaluation& e, const QString& title) {
  QChart* chart = newChart(title);
  if (e.valid())
    setTitleWithDetails(*chart, title,
                        {QStringLiteral("σ1 = %1").arg(kPaText(e.sigma1)), QStringLiteral("σ2 = %1").arg(kPaText(e.sigma2)),
                         QStringLiteral("σc = %1").arg(kPaText(e.sigmaC)),
                         QStringLiteral("φe = %1°").arg(e.phiE * kDeg, 0, 'f', 1),
                         QStringLiteral("φlin = %1°").arg(e.phiLin * kDeg, 0, 'f', 1),
                         QStringLiteral("τc = %1").arg(kPaText(e.tauC))});
  QValueAxis* x = axis(chart, Qt::AlignBottom, QStringLiteral("Normal stress σ [kPa]"));
  QValueAxis* y = axis(chart, Qt::AlignLeft, QStringLiteral("Shear stress τ [kPa]"));
  const auto& L = e.locus;
  const double sigmaT = L.tensileStrength();
  const double end = e.steadyState ? e.steadyState->tangent.sigma : e.points.preshear.sigma;

  auto* locus = line(chart,
                     QStringLiteral("Yield locus"),
                     kBlue, 2.2, Qt::SolidLine, x, y);
  const double start = std::isfinite(sigmaT) && sigmaT > 0 ? -sigmaT : 0.0;
  locus->append(start * kKPa, L.tauAt(start) * kKPa);
  locus->append(end * kKPa, L.tauAt(end) * kKPa);

  double right = e.points.preshear.sigma;
  if (e.steadyState) {
    const auto& c = *e.steadyState;
    auto* circle = line(chart,
                        QStringLiteral("Steady-state circle"),
                        kOrange, 1.8, Qt::SolidLine, x, y);
    addCircle(circle, c.center, c.radius);
    right = std::max(right, c.sigma1());
    // Effective yield locus: the origin line tangent to the steady-state circle.
    auto* effective = line(chart, QStringLiteral("Effective locus (φe)"), kGrey,
                           1.3, Qt::DashLine, x, y);
    effective->append(0, 0);
    const double tx = c.center * std::cos(e.phiE) * std::cos(e.phiE);
    effective->append(tx * kKPa, tx * std::tan(e.phiE) * kKPa);
  }
  if (e.unconfined.radius > 0) {
    auto* uc = line(chart, QStringLiteral("Unconfined circle (σc)"), kGreen, 1.8,
                    Qt::SolidLine, x, y);
    addCircle(uc, e.unconfined.center, e.unconfined.radius);
  }
  auto* points = marks(chart, QStringLiteral("Peaks"), kBlue, QScatterSeries::MarkerShapeCircle, 10, x, y);
  auto* steady = marks(chart, QStringLiteral("Steady after peak"), kPurple, QScatterSeries::MarkerShapeCircle, 8, x, y, true);
  double top = 0;
  for (const auto& p : e.points.points) {
    points->append(p.sigma * kKPa, p.tauPeak * kKPa);
    if (p.hasSteady) steady->append(p.sigma * kKPa, p.tauSteady * kKPa);
    top = std::max(top, p.tauPeak);
  }
  if (steady->count() == 0) chart->removeSeries(steady), delete steady;
  auto* pre = marks(chart, QStringLiteral("Pre-shear"),
                    kBlack, QScatterSeries::MarkerShapeRectangle, 11, x, y);
  pre->append(e.points.preshear.sigma * kKPa, e.points.preshear.tau * kKPa);
  top = std::max({top, e.points.preshear.tau, e.steadyState ? e.steadyState->radius : 0.0});

  const double left = std::min(0.0, start) - 0.04 * right;
  x->setRange(left * kKPa, right * 1.04 * kKPa);
  y->setRange(0, top * 1.12 * kKPa);
  // Circles must look round: the exporter (and the GUI panel) stretch the τ-axis to the σ-axis scale.
  chart->setProperty("equalAspect", true);
  return chart;
}

QChart* yieldLociChart(const shear::LocusEvaluation& measured, const shear::LocusEvaluation& simulated,
                       const QString& title) {
  QChart* chart = newChart(title);
  QValueAxis* x = axis(chart, Qt::AlignBottom, QStringLiteral("Normal stress σ [kPa]"));
  QValueAxis* y = axis(chart, Qt::AlignLeft, QStringLiteral("Shear stress τ [kPa]"));
  double right = 0, top = 0;
  const QColor grey(150, 150, 150);
  for (const auto* e : {&measured, &simulated}) {
    const bool sim = e == &simulated;
    const QColor colour = sim ? kBlack : grey;
    const QString who = sim ? QStringLiteral("Simulation") : QStringLiteral("Experiment");
    const auto& L = e->locus;
    const double end = e->steadyState ? e->steadyState->tangent.sigma : e->points.preshear.sigma;
    // One legend entry per side (its locus); its circle and points are drawn in the same colour.
    auto* locus = line(chart, who, colour, sim ? 1.8 : 3.0, Qt::SolidLine, x, y);
    locus->append(0, L.tauAt(0) * kKPa);
    locus->append(end * kKPa, L.tauAt(end) * kKPa);
    right = std::max(right, e->points.preshear.sigma);
    if (e->steadyState) {
      auto* circle = line(chart, who + QStringLiteral(" steady-state circle"), colour, sim ? 1.2 : 2.0, Qt::DashLine, x, y);
      addCircle(circle, e->steadyState->center, e->steadyState->radius);
      chart->legend()->markers(circle).front()->setVisible(false);
      right = std::max(right, e->steadyState->sigma1());
      top = std::max(top, e->steadyState->radius);
    }
    auto* points = marks(chart, who + QStringLiteral(" points"), colour, QScatterSeries::MarkerShapeCircle, sim ? 9 : 12, x, y);
    chart->legend()->markers(points).front()->setVisible(false);
    for (const auto& p : e->points.points) {
      points->append(p.sigma * kKPa, p.tauPeak * kKPa);
      top = std::max(top, p.tauPeak);
    }
    points->append(e->points.preshear.sigma * kKPa, e->points.preshear.tau * kKPa);
    top = std::max(top, e->points.preshear.tau);
  }
  x->setRange(-0.04 * right * kKPa, right * 1.04 * kKPa);
  y->setRange(0, top * 1.12 * kKPa);
  chart->setProperty("equalAspect", true);
  return chart;
}

}  // namespace powdertwin::charts
