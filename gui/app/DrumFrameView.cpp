// SPDX-License-Identifier: Apache-2.0
#include "gui/app/DrumFrameView.h"

#include <QPainter>
#include <QPainterPath>

#include <cstring>

namespace powdertwin::gui {

DrumFrameView::DrumFrameView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(300, 300);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void DrumFrameView::setFrame(const QImage& frame, const DrumOverlay& overlay) {
  frame_ = frame;
  overlay_ = overlay;
  update();
}

void DrumFrameView::clearFrame() {
  frame_ = QImage();
  overlay_ = DrumOverlay();
  update();
}

void DrumFrameView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(38, 41, 46));
  if (frame_.isNull()) {
    p.setPen(QColor(200, 200, 200));
    p.drawText(rect(), Qt::AlignCenter, tr("Open a drum video or image\n(File ▸ Open, or drop it here)"));
    return;
  }
  // Fit the frame into the widget, keeping its aspect ratio.
  const QSizeF img = frame_.size();
  const double scale = std::min(width() / img.width(), height() / img.height());
  const QPointF origin((width() - img.width() * scale) / 2, (height() - img.height() * scale) / 2);
  p.translate(origin);
  p.scale(scale, scale);
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  p.drawImage(QPointF(0, 0), frame_);
  if (!overlay_.bedMask.isNull()) p.drawImage(QPointF(0, 0), overlay_.bedMask);

  p.setRenderHint(QPainter::Antialiasing);
  // Analysis coordinates put pixel centres at integers; Qt puts them at +0.5.
  p.translate(0.5, 0.5);
  const double line = 1.8 / scale;
  if (overlay_.hasDrum) {
    p.setPen(QPen(QColor(0, 200, 120), line));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(overlay_.drumCentre, overlay_.drumRadius, overlay_.drumRadius);
    p.setPen(QPen(QColor(0, 200, 120), line * 0.7));
    const double tick = overlay_.drumRadius * 0.04;
    p.drawLine(overlay_.drumCentre - QPointF(tick, 0), overlay_.drumCentre + QPointF(tick, 0));
    p.drawLine(overlay_.drumCentre - QPointF(0, tick), overlay_.drumCentre + QPointF(0, tick));
  }
  if (overlay_.surface.size() > 1) {
    p.setPen(QPen(QColor(255, 60, 60), line));
    p.drawPolyline(overlay_.surface);
  }
  if (!overlay_.angleLine.isNull()) {
    QPen pen(QColor(255, 225, 40), line);
    pen.setStyle(Qt::DashLine);
    p.setPen(pen);
    p.drawLine(overlay_.angleLine);
  }
  if (overlay_.centroid) {
    const double r = std::max(4.0 / scale, overlay_.drumRadius * 0.025);
    p.setPen(QPen(Qt::white, line));
    p.setBrush(QColor(0, 114, 178));
    p.drawEllipse(*overlay_.centroid, r, r);
  }
  if (!overlay_.caption.isEmpty()) {
    p.resetTransform();
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 1.05);
    p.setFont(f);
    const QRectF box = p.boundingRect(QRectF(10, 10, width() - 20, 60), Qt::AlignLeft | Qt::AlignTop, overlay_.caption);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0, 0, 0, 150));
    p.drawRoundedRect(box.adjusted(-6, -4, 6, 4), 4, 4);
    p.setPen(Qt::white);
    p.drawText(box, Qt::AlignLeft | Qt::AlignTop, overlay_.caption);
  }
}

QImage grayToImage(const unsigned char* data, int width, int height, std::size_t stride) {
  QImage image(width, height, QImage::Format_Grayscale8);
  for (int y = 0; y < height; ++y) std::memcpy(image.scanLine(y), data + y * stride, static_cast<std::size_t>(width));
  return image;
}

QImage maskToTint(const unsigned char* data, int width, int height, std::size_t stride, QColor colour) {
  QImage image(width, height, QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::transparent);
  const QRgb tint = qPremultiply(qRgba(colour.red(), colour.green(), colour.blue(), colour.alpha()));
  for (int y = 0; y < height; ++y) {
    auto* out = reinterpret_cast<QRgb*>(image.scanLine(y));
    const unsigned char* in = data + y * stride;
    for (int x = 0; x < width; ++x)
      if (in[x]) out[x] = tint;
  }
  return image;
}

}  // namespace powdertwin::gui
