// SPDX-License-Identifier: Apache-2.0
#pragma once
// The live end view of the DEM drum: the particles seen along the drum axis (as the lab camera
// sees the transparent end wall), coloured by speed, with the drum's inner circle and a colour bar.
#include <QWidget>

#include <vector>

namespace powdertwin::gui {

struct EndViewParticle {
  float x = 0, z = 0;   // m, drum frame (x right, z up)
  float depth = 0;      // m along the axis; nearer ones are drawn last
  float radius = 0;     // m
  float speed = 0;      // m/s
};

class ParticleEndView : public QWidget {
  Q_OBJECT
 public:
  explicit ParticleEndView(QWidget* parent = nullptr);

  // drumRadius in m; speedScale: the speed (m/s) at the top of the colour bar.
  void setDrum(double drumRadius, double speedScale);
  void setParticles(std::vector<EndViewParticle> particles, const QString& caption);
  void clearParticles();
  std::size_t particleCount() const { return particles_.size(); }
  QSize sizeHint() const override { return {520, 520}; }

  // Speed → colour (a perceptually ordered blue–green–yellow ramp), t in [0, 1].
  static QColor speedColour(double t);

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<EndViewParticle> particles_;
  double drumRadius_ = 0.027;
  double speedScale_ = 0.25;
  QString caption_;
};

}  // namespace powdertwin::gui
