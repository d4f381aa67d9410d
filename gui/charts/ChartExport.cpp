#include "gui/charts/ChartExport.h"

#include <QChart>
#include <QChartView>
#include <QFileInfo>
#include <QGraphicsLayout>
#include <QImage>
#include <QPainter>
#include <QSvgGenerator>

#include <stdexcept>

#include "libdem/io/AtomicFile.h"

namespace powdertwin::charts {

void exportChart(QChart& chart, const QString& path, QSize size) {
  const QString ext = QFileInfo(path).suffix().toLower();
  if (ext != "png" && ext != "svg") {
    throw std::invalid_argument("plot file '" + path.toStdString() +
                                "': expected the extension .png or .svg, got '." + ext.toStdString() + "'");
  }
  // The chart must belong to a scene to lay itself out; a view gives it one.
  QChartView view(&chart);
  view.resize(size);
  chart.resize(size);
  view.setRenderHint(QPainter::Antialiasing);
  chart.layout()->activate();

  writeAtomically(path.toStdString(), [&](const std::filesystem::path& tmp) {
    const QString tmpPath = QString::fromStdString(tmp.string());
    if (ext == "png") {
      QImage image(size, QImage::Format_ARGB32);
      image.fill(Qt::white);
      QPainter painter(&image);
      painter.setRenderHint(QPainter::Antialiasing);
      view.render(&painter, QRectF(QPointF(0, 0), size), view.rect());
      painter.end();
      if (!image.save(tmpPath, "PNG")) throw std::runtime_error("cannot write PNG '" + tmp.string() + "'");
    } else {
      QSvgGenerator svg;
      svg.setFileName(tmpPath);
      svg.setSize(size);
      svg.setViewBox(QRect(QPoint(0, 0), size));
      svg.setTitle(chart.title());
      QPainter painter(&svg);
      view.render(&painter, QRectF(QPointF(0, 0), size), view.rect());
      painter.end();
    }
  });
  view.setChart(new QChart);  // hand the caller's chart back: the view must not delete it
}

}  // namespace powdertwin::charts
