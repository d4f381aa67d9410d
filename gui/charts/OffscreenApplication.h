// SPDX-License-Identifier: Apache-2.0
#pragma once
// Charts need a QApplication. A command-line program that renders them creates one, on the
// offscreen platform when there is no display, so batch jobs run on headless machines.
#include <QApplication>
#include <memory>

namespace powdertwin::charts {

// Nothing when an application exists already.
std::unique_ptr<QApplication> ensureChartApplication();

}  // namespace powdertwin::charts
