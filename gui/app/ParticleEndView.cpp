// SPDX-License-Identifier: Apache-2.0
#include "gui/app/ParticleEndView.h"

#include <QLinearGradient>
#include <QPainter>

#include <algorithm>
#include <array>
#include <cmath>

#include "gui/app/Quantity.h"

namespace powdertwin::gui {

ParticleEndView::ParticleEndView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(300, 300);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void ParticleEndView::setDrum(double drumRadius, double speedScale) {
  drumRadius_ = drumRadius > 0 ? drumRadius : 0.027;
  speedScale_ = speedScale > 0 ? speedScale : 0.25;
  update();
}

void ParticleEndView::setParticles(std::vector<EndViewParticle> particles, const QString& caption) {
  particles_ = std::move(particles);
  // Far ones first so the near end wall's particles are on top, as the camera sees them.
  std::sort(particles_.begin(), particles_.end(), [](const auto& a, const auto& b) { return a.depth > b.depth; });
  caption_ = caption;
  update();
}

void ParticleEndView::clearParticles() {
  particles_.clear();
  caption_.clear();
  update();
}

QColor ParticleEndView::speedColour(double t) {
  // Stops of a viridis-like ramp.
  static const std::array<QColor, 5> stops = {QColor(68, 1, 84), QColor(59, 82, 139), QColor(33, 145, 140),
                                              QColor(94, 201, 98), QColor(253, 231, 37)};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * (stops.size() - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(t), stops.size() - 2);
  const double f = t - static_cast<double>(i);
  const QColor& a = stops[i];
  const QColor& b = stops[i + 1];
  return QColor::fromRgbF(float(a.redF() + f * (b.redF() - a.redF())), float(a.greenF() + f * (b.greenF() - a.greenF())),
                          float(a.blueF() + f * (b.blueF() - a.blueF())));
}

void ParticleEndView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(38, 41, 46));
  p.setRenderHint(QPainter::Antialiasing);
  const double barWidth = 70;
  const QRectF area(10, 10, width() - 30 - barWidth, height() - 20);
  const double side = std::min(area.width(), area.height());
  const QPointF centre(area.left() + area.width() / 2, area.top() + area.height() / 2);
  const double scale = 0.47 * side / drumRadius_;  // px per metre

  // Drum: light back-lit end wall inside, the wall ring around it.
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(90, 95, 104));
  p.drawEllipse(centre, drumRadius_ * scale * 1.06, drumRadius_ * scale * 1.06);
  p.setBrush(QColor(232, 234, 238));
  p.drawEllipse(centre, drumRadius_ * scale, drumRadius_ * scale);

  if (particles_.empty()) {
    p.setPen(QColor(90, 90, 90));
    p.drawText(QRectF(centre.x() - 150, centre.y() - 30, 300, 60), Qt::AlignCenter,
               tr("Set the parameters and press Run"));
  }
  p.setPen(QPen(QColor(0, 0, 0, 60), 0.6));
  for (const auto& q : particles_) {
    p.setBrush(speedColour(q.speed / speedScale_));
    const double r = std::max(1.0, q.radius * scale);
    p.drawEllipse(QPointF(centre.x() + q.x * scale, centre.y() - q.z * scale), r, r);
  }

  // Colour bar.
  const QRectF bar(width() - barWidth - 6, area.top() + 30, 16, area.height() - 80);
  QLinearGradient g(bar.bottomLeft(), bar.topLeft());
  for (int i = 0; i <= 10; ++i) g.setColorAt(i / 10.0, speedColour(i / 10.0));
  p.setPen(QPen(QColor(200, 200, 200), 1));
  p.setBrush(g);
  p.drawRect(bar);
  p.setPen(QColor(220, 220, 220));
  p.drawText(QPointF(bar.left() - 4, bar.top() - 10), tr("speed"));
  p.drawText(QPointF(bar.right() + 4, bar.top() + 5), formatNumber(speedScale_, 2));
  p.drawText(QPointF(bar.right() + 4, bar.center().y() + 5), formatNumber(speedScale_ / 2, 2));
  p.drawText(QPointF(bar.right() + 4, bar.bottom() + 5), formatNumber(0.0, 0));
  p.drawText(QPointF(bar.left() - 4, bar.bottom() + 22), tr("m/s"));

  if (!caption_.isEmpty()) {
    const QRectF box = p.boundingRect(QRectF(14, 14, width() - 28, 80), Qt::AlignLeft | Qt::AlignTop, caption_);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0, 0, 0, 150));
    p.drawRoundedRect(box.adjusted(-6, -4, 6, 4), 4, 4);
    p.setPen(Qt::white);
    p.drawText(box, Qt::AlignLeft | Qt::AlignTop, caption_);
  }
}

}  // namespace powdertwin::gui
