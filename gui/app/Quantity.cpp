// SPDX-License-Identifier: Apache-2.0
#include "gui/app/Quantity.h"

#include <QLocale>

#include <cmath>

namespace powdertwin::gui {

QString formatNumber(double value, int decimals) {
  if (!std::isfinite(value)) return QStringLiteral("–");
  QLocale locale;
  locale.setNumberOptions(QLocale::OmitGroupSeparator);
  return locale.toString(value, 'f', decimals);
}

QString formatQuantity(double value, const QString& unit, int decimals) {
  if (!std::isfinite(value)) return QStringLiteral("–");
  if (unit.isEmpty()) return formatNumber(value, decimals);
  // The degree sign sits on the number; other units get a (non-breaking) space.
  if (unit == QStringLiteral("°")) return formatNumber(value, decimals) + unit;
  return formatNumber(value, decimals) + QChar(0x00A0) + unit;
}

QString formatStress(double pascal, int decimals) {
  return formatQuantity(toKilopascal(pascal), QStringLiteral("kPa"), decimals);
}

QString formatAngle(double degrees, int decimals) { return formatQuantity(degrees, QStringLiteral("°"), decimals); }

namespace {
QString localised(const std::string& figure) {
  return QString::fromStdString(figure).replace(QLatin1Char('.'), QLocale().decimalPoint());
}
}  // namespace

QString localFigure(double value, Precision precision) { return localised(powdertwin::formatFigure(value, precision)); }

QString localInterval(double value, double low, double high) {
  return localised(powdertwin::formatWithInterval(value, low, high));
}

std::optional<double> parseNumber(const QString& text) {
  const QString t = text.trimmed();
  bool ok = false;
  double d = QLocale().toDouble(t, &ok);
  if (!ok) d = QLocale::c().toDouble(t, &ok);
  if (!ok) return std::nullopt;
  return d;
}

}  // namespace powdertwin::gui
