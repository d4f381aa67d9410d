// SPDX-License-Identifier: Apache-2.0
#include "gui/app/TimeLeft.h"

#include <QObject>

#include <cmath>

namespace powdertwin::gui {

std::optional<double> secondsLeft(double elapsed, double fraction) {
  if (!(fraction >= 0.02) || fraction >= 1.0 || !(elapsed >= 2.0)) return std::nullopt;
  return elapsed * (1.0 - fraction) / fraction;
}

QString timeLeftText(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  if (s < 60) return QObject::tr("about %1 s left").arg(std::max(1L, (s + 4) / 5 * 5));
  if (s < 3600) {
    const long rounded = (s + 5) / 10 * 10;  // to ten seconds
    return QObject::tr("about %1 min %2 s left").arg(rounded / 60).arg(rounded % 60, 2, 10, QLatin1Char('0'));
  }
  const long minutes = (s + 30) / 60;
  return QObject::tr("about %1 h %2 min left").arg(minutes / 60).arg(minutes % 60, 2, 10, QLatin1Char('0'));
}

}  // namespace powdertwin::gui
