// SPDX-License-Identifier: Apache-2.0
#include "gui/charts/OffscreenApplication.h"

#include <cstdlib>

namespace powdertwin::charts {

std::unique_ptr<QApplication> ensureChartApplication() {
  if (QApplication::instance()) return nullptr;
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY") && !std::getenv("QT_QPA_PLATFORM"))
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
  static int argc = 1;
  static char name[] = "powdertwin";
  static char* argv[] = {name, nullptr};
  return std::make_unique<QApplication>(argc, argv);
}

}  // namespace powdertwin::charts
