#pragma once
// Numbers as the user reads them: in the user's locale (decimal comma where it is used) and
// always with their unit. SI values come in; the display unit is chosen here.
#include <QString>

namespace powdertwin::gui {

// "4.52 kPa" / "4,52 kPa"; NaN shows as "–".
QString formatNumber(double value, int decimals);
QString formatQuantity(double value, const QString& unit, int decimals);

// Stresses are entered and shown in kPa (the tester's own unit).
inline double toKilopascal(double pascal) { return pascal / 1000.0; }
QString formatStress(double pascal, int decimals = 2);
QString formatAngle(double degrees, int decimals = 1);

}  // namespace powdertwin::gui
