// SPDX-License-Identifier: Apache-2.0
#pragma once
// Numbers as the user reads them: in the user's locale (decimal comma where it is used) and
// always with their unit. SI values come in; the display unit is chosen here.
#include <QString>

#include <optional>

#include "libanalysis/common/Figures.h"

namespace powdertwin::gui {

// "4.52 kPa" / "4,52 kPa"; NaN shows as "–".
QString formatNumber(double value, int decimals);
QString formatQuantity(double value, const QString& unit, int decimals);

// Stresses are entered and shown in kPa (the tester's own unit).
inline double toKilopascal(double pascal) { return pascal / 1000.0; }
QString formatStress(double pascal, int decimals = 2);
QString formatAngle(double degrees, int decimals = 1);

// The library's figures (libanalysis/common/Figures.h: the digits from an uncertainty, a
// resolution or a count of significant digits, as the CLI prints them) in the user's locale.
QString localFigure(double value, Precision precision);
// "0,591 [0,570, 0,612]" in a locale with a decimal comma.
QString localInterval(double value, double low, double high);

// A number as typed: in the user's locale or with a decimal point; nothing when it is none.
std::optional<double> parseNumber(const QString& text);

}  // namespace powdertwin::gui
