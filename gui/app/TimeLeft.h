// SPDX-License-Identifier: Apache-2.0
#pragma once
// How long a job still needs, from how far it came in how long: a lab technician starting a
// calibration wants to know whether to wait or come back after lunch.
#include <QString>

#include <optional>

namespace powdertwin::gui {

// Seconds left at `fraction` done after `elapsed` seconds, at the pace so far; nothing while the
// estimate would be noise (under 2 s run or under 2 % done) or the share is unknown (< 0).
std::optional<double> secondsLeft(double elapsed, double fraction);

// "about 40 s left", "about 3 min 10 s left", "about 2 h 05 min left" (rounded to what matters).
QString timeLeftText(double seconds);

}  // namespace powdertwin::gui
