// SPDX-License-Identifier: Apache-2.0
#pragma once
// One drum frame with what the analysis found drawn over it: the drum's inner circle, the bed
// mask (tinted), the free surface, the fitted angle line and the bed centroid.
#include <QImage>
#include <QPointF>
#include <QPolygonF>
#include <QWidget>

#include <optional>

namespace powdertwin::gui {

struct DrumOverlay {
  bool hasDrum = false;
  QPointF drumCentre;  // image pixels (pixel centres at integer + 0.5 in Qt's coordinates)
  double drumRadius = 0.0;
  QImage bedMask;      // ARGB, same size as the frame, transparent outside the bed
  QPolygonF surface;   // free-surface profile, image pixels
  std::optional<QPointF> centroid;
  QLineF angleLine;    // the fitted dynamic-angle line (null when none)
  QString caption;     // drawn in the top-left corner
};

class DrumFrameView : public QWidget {
  Q_OBJECT
 public:
  explicit DrumFrameView(QWidget* parent = nullptr);

  void setFrame(const QImage& frame, const DrumOverlay& overlay);
  void clearFrame();
  const QImage& frame() const { return frame_; }
  const DrumOverlay& overlay() const { return overlay_; }
  QSize sizeHint() const override { return {520, 520}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QImage frame_;
  DrumOverlay overlay_;
};

// 8-bit gray (CV_8UC1) data to a QImage that owns its pixels.
QImage grayToImage(const unsigned char* data, int width, int height, std::size_t stride);

// A CV_8U mask (255 = bed) to a tinted, half-transparent ARGB image.
QImage maskToTint(const unsigned char* data, int width, int height, std::size_t stride, QColor colour);

}  // namespace powdertwin::gui
