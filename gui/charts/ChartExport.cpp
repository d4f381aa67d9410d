// SPDX-License-Identifier: Apache-2.0
#include "gui/charts/ChartExport.h"

#include <QChart>
#include <QChartView>
#include <QGraphicsScene>
#include <QFileInfo>
#include <QGraphicsLayout>
#include <QImage>
#include <QPainter>
#include <QSvgGenerator>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "gui/charts/ChartStyle.h"
#include "libdem/io/AtomicFile.h"

namespace powdertwin::charts {

void applyEqualAspect(QChart& chart) {
  if (!chart.property("equalAspect").toBool()) return;
  const auto xs = chart.axes(Qt::Horizontal), ys = chart.axes(Qt::Vertical);
  if (xs.isEmpty() || ys.isEmpty()) return;
  auto* x = qobject_cast<QValueAxis*>(xs.first());
  auto* y = qobject_cast<QValueAxis*>(ys.first());
  const QRectF area = chart.plotArea();
  if (!x || !y || area.width() <= 0 || area.height() <= 0) return;
  const double xSpan = x->max() - x->min(), ySpan = y->max() - y->min();
  const double unitsPerPixelX = xSpan / area.width(), unitsPerPixelY = ySpan / area.height();
  // Widen the axis that is more compressed, never cut data off.
  if (unitsPerPixelX > unitsPerPixelY) {
    y->setRange(y->min(), y->min() + unitsPerPixelX * area.height());
  } else {
    x->setRange(x->min(), x->min() + unitsPerPixelY * area.width());
  }
  // The stretched range ends anywhere: put ticks on round numbers from zero. The shorter axis gets
  // at least three or four (a step of 1, 2, 2.5 or 5 times a power of ten); the longer one a whole
  // multiple of that step, so its grid lines fall on the shorter one's and its labels do not crowd.
  auto niceAtLeast = [](double raw) {
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
      if (m * magnitude >= raw * (1 - 1e-9)) return m * magnitude;
    return 10.0 * magnitude;
  };
  const double xSpan2 = x->max() - x->min(), ySpan2 = y->max() - y->min();
  const bool xShorter = xSpan2 <= ySpan2;
  const double step = niceAtLeast(std::min(xSpan2, ySpan2) / 4.0);
  // The long axis: the first round step (1, 2, 2.5 or 5 times a power of ten) that is a whole
  // multiple of the short one's and leaves at most ten intervals.
  double longStep = step;
  while (std::max(xSpan2, ySpan2) / longStep > 10.0) {
    double next = niceAtLeast(longStep * 1.0001);
    while (std::abs(next / step - std::round(next / step)) > 1e-9) next = niceAtLeast(next * 1.0001);
    longStep = next;
  }
  x->setTickType(QValueAxis::TicksDynamic);
  y->setTickType(QValueAxis::TicksDynamic);
  x->setTickAnchor(0.0);
  y->setTickAnchor(0.0);
  x->setTickInterval(xShorter ? step : longStep);
  y->setTickInterval(xShorter ? longStep : step);
}

namespace {

QString checkedExtension(const QString& path) {
  const QString ext = QFileInfo(path).suffix().toLower();
  if (ext != "png" && ext != "svg") {
    throw std::invalid_argument("plot file '" + path.toStdString() + "': expected the extension .png or .svg, got '." +
                                ext.toStdString() + "'");
  }
  return ext;
}

}  // namespace

void exportCharts(const std::vector<QChart*>& charts, const QString& path, QSize size) {
  const QString ext = checkedExtension(path);
  if (charts.empty()) throw std::invalid_argument("no chart to export");
  // Each chart must belong to a scene to lay itself out; a view gives it one.
  std::vector<std::unique_ptr<QChartView>> views;
  for (QChart* chart : charts) {
    auto view = std::make_unique<QChartView>(chart);
    view->resize(size);
    chart->setPos(0, 0);
    chart->resize(size);
    fitToSize(*chart, QSizeF(size));
    view->scene()->setSceneRect(QRectF(QPointF(0, 0), size));
    view->setRenderHint(QPainter::Antialiasing);
    chart->layout()->activate();
    applyEqualAspect(*chart);
    chart->layout()->activate();
    views.push_back(std::move(view));
  }
  const QSize total(size.width() * static_cast<int>(charts.size()), size.height());
  auto paint = [&](QPainter& painter) {
    painter.setRenderHint(QPainter::Antialiasing);
    for (std::size_t i = 0; i < views.size(); ++i) {
      const QRectF target(QPointF(static_cast<double>(i) * size.width(), 0), size);
      // Render the scene, not the (never shown) widget: its viewport need not match the chart.
      views[i]->scene()->render(&painter, target, QRectF(QPointF(0, 0), size));
    }
  };
  writeAtomically(path.toStdString(), [&](const std::filesystem::path& tmp) {
    const QString tmpPath = QString::fromStdString(tmp.string());
    if (ext == "png") {
      QImage image(total, QImage::Format_ARGB32);
      image.fill(Qt::white);
      QPainter painter(&image);
      paint(painter);
      painter.end();
      if (!image.save(tmpPath, "PNG")) throw std::runtime_error("cannot write PNG '" + tmp.string() + "'");
    } else {
      QSvgGenerator svg;
      svg.setFileName(tmpPath);
      svg.setSize(total);
      svg.setViewBox(QRect(QPoint(0, 0), total));
      svg.setTitle(charts.front()->title());
      QPainter painter(&svg);
      paint(painter);
      painter.end();
    }
  });
  for (auto& view : views) view->setChart(new QChart);  // hand the caller's charts back: views must not delete them
}

void exportChart(QChart& chart, const QString& path, QSize size) { exportCharts({&chart}, path, size); }

}  // namespace powdertwin::charts
