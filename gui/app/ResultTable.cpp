// SPDX-License-Identifier: Apache-2.0
#include "gui/app/ResultTable.h"

#include <QHeaderView>

#include <cmath>
#include <limits>

#include "gui/app/Quantity.h"

namespace powdertwin::gui {

QTableWidgetItem* quantityItem(double value, const QString& unit, int decimals) {
  auto* item = new QTableWidgetItem(formatQuantity(value, unit, decimals));
  item->setData(Qt::UserRole, value);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  item->setFlags(item->flags() & ~Qt::ItemIsEditable);
  return item;
}

QTableWidgetItem* quantityItem(double value, const QString& unit, Precision precision) {
  QTableWidgetItem* item = quantityItem(value, unit, 0);
  const QString figure = localFigure(value, precision);
  item->setText(unit.isEmpty() || !std::isfinite(value) ? figure : figure + QChar(0x00A0) + unit);
  return item;
}

QTableWidgetItem* textItem(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(item->flags() & ~Qt::ItemIsEditable);
  return item;
}

ResultTable::ResultTable(QWidget* parent) : QTableWidget(0, 2, parent) {
  setHorizontalHeaderLabels({tr("Quantity"), tr("Value")});
  horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  verticalHeader()->hide();
  setAlternatingRowColors(true);
  setSelectionBehavior(QAbstractItemView::SelectRows);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setWordWrap(false);
  verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
}

void ResultTable::clearRows() { setRowCount(0); }

void ResultTable::addQuantity(const QString& key, const QString& label, double value, const QString& unit,
                              int decimals) {
  const int row = rowCount();
  insertRow(row);
  auto* name = new QTableWidgetItem(label);  // the unit is on the value; the CSV names it here
  name->setData(Qt::UserRole, unit.isEmpty() ? label : QStringLiteral("%1 [%2]").arg(label, unit));
  name->setData(kKeyRole, key);
  name->setFlags(name->flags() & ~Qt::ItemIsEditable);
  setItem(row, 0, name);
  setItem(row, 1, quantityItem(value, unit, decimals));
}

void ResultTable::addText(const QString& key, const QString& label, const QString& text) {
  const int row = rowCount();
  insertRow(row);
  auto* name = new QTableWidgetItem(label);
  name->setData(kKeyRole, key);
  setItem(row, 0, name);
  auto* value = new QTableWidgetItem(text);
  value->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  setItem(row, 1, value);
}

void ResultTable::addSection(const QString& label) {
  const int row = rowCount();
  insertRow(row);
  auto* head = new QTableWidgetItem(label);
  QFont f = head->font();
  f.setBold(true);
  head->setFont(f);
  head->setBackground(palette().window());
  auto* blank = new QTableWidgetItem(QString());
  blank->setBackground(palette().window());
  setItem(row, 0, head);
  setItem(row, 1, blank);
}

QString ResultTable::text(const QString& key) const {
  for (int r = 0; r < rowCount(); ++r)
    if (item(r, 0) && item(r, 0)->data(kKeyRole).toString() == key) return item(r, 1)->text();
  return {};
}

double ResultTable::value(const QString& key) const {
  for (int r = 0; r < rowCount(); ++r)
    if (item(r, 0) && item(r, 0)->data(kKeyRole).toString() == key) {
      bool ok = false;
      const double v = item(r, 1)->data(Qt::UserRole).toDouble(&ok);
      return ok ? v : std::numeric_limits<double>::quiet_NaN();
    }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace powdertwin::gui
