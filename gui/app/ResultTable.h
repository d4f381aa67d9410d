// SPDX-License-Identifier: Apache-2.0
#pragma once
// A two-column "quantity | value" table whose rows carry a machine key (the CLI's JSON key)
// so tests and exports can find a value without depending on its wording or locale.
#include <QString>
#include <QTableWidget>

#include "libanalysis/common/Figures.h"

namespace powdertwin::gui {

inline constexpr int kKeyRole = Qt::UserRole + 1;

// Rows of quantity / value; each value cell keeps its unrounded number in Qt::UserRole.
class ResultTable : public QTableWidget {
  Q_OBJECT
 public:
  explicit ResultTable(QWidget* parent = nullptr);

  void clearRows();
  // Appends "label | 12.3 unit". key: the CLI JSON key ("angle_deg"); decimals for display.
  void addQuantity(const QString& key, const QString& label, double value, const QString& unit, int decimals);
  void addText(const QString& key, const QString& label, const QString& text);
  void addSection(const QString& label);

  // The displayed text of the row with this key (empty when none).
  QString text(const QString& key) const;
  // The unrounded value of the row with this key (NaN when none).
  double value(const QString& key) const;
};

// A cell showing value with unit in the locale, keeping the number (in that unit) in UserRole.
QTableWidgetItem* quantityItem(double value, const QString& unit, int decimals);
// The same with the digits the precision gives (libanalysis/common/Figures.h).
QTableWidgetItem* quantityItem(double value, const QString& unit, Precision precision);
// A read-only cell of text.
QTableWidgetItem* textItem(const QString& text);

}  // namespace powdertwin::gui
