// SPDX-License-Identifier: Apache-2.0
#include "gui/app/TableExport.h"

#include <QAbstractItemModel>
#include <QLocale>
#include <QSaveFile>

#include <cmath>
#include <stdexcept>

namespace powdertwin::gui {
namespace {

QString quoted(QString field, QChar separator) {
  field.replace(QChar(0x00A0), QChar(' '));
  if (field.contains(separator) || field.contains('"') || field.contains('\n')) {
    field.replace("\"", "\"\"");
    return "\"" + field + "\"";
  }
  return field;
}

}  // namespace

QString tableToCsv(const QAbstractItemModel& model) {
  QLocale locale;
  locale.setNumberOptions(QLocale::OmitGroupSeparator);
  const bool decimalComma = locale.decimalPoint() == QStringLiteral(",");
  const QChar separator = decimalComma ? ';' : ',';
  QString out;
  const int rows = model.rowCount();
  const int cols = model.columnCount();
  // A vertical header (e.g. the file name) becomes the first column.
  bool hasRowNames = false;
  for (int r = 0; r < rows && !hasRowNames; ++r) {
    const QVariant name = model.headerData(r, Qt::Vertical, Qt::DisplayRole);
    hasRowNames = name.isValid() && name.toString() != QString::number(r + 1);
  }
  QStringList header;
  if (hasRowNames) header << QString();
  for (int c = 0; c < cols; ++c) {
    const QVariant exportName = model.headerData(c, Qt::Horizontal, Qt::UserRole);
    if (exportName.typeId() == QMetaType::QStringList) {
      for (const QString& n : exportName.toStringList()) header << quoted(n, separator);
    } else {
      header << quoted(exportName.isValid() ? exportName.toString() : model.headerData(c, Qt::Horizontal).toString(),
                       separator);
    }
  }
  out += header.join(separator) + "\n";
  for (int r = 0; r < rows; ++r) {
    QStringList fields;
    if (hasRowNames) fields << quoted(model.headerData(r, Qt::Vertical).toString(), separator);
    for (int c = 0; c < cols; ++c) {
      const QModelIndex index = model.index(r, c);
      const QVariant raw = model.data(index, Qt::UserRole);
      if (raw.typeId() == QMetaType::QVariantList) {
        for (const QVariant& v : raw.toList()) {
          const double d = v.toDouble();
          fields << (std::isfinite(d) ? locale.toString(d, 'g', 12) : QString());
        }
        continue;
      }
      if (raw.typeId() == QMetaType::QString) {
        fields << quoted(raw.toString(), separator);
        continue;
      }
      bool isNumber = false;
      const double value = raw.toDouble(&isNumber);
      if (raw.isValid() && isNumber) {
        fields << (std::isfinite(value) ? locale.toString(value, 'g', 12) : QString());
      } else {
        fields << quoted(model.data(index, Qt::DisplayRole).toString(), separator);
      }
    }
    out += fields.join(separator) + "\n";
  }
  return out;
}

void exportTableCsv(const QAbstractItemModel& model, const QString& path) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Text)) {
    throw std::runtime_error("cannot write table '" + path.toStdString() + "': " + file.errorString().toStdString());
  }
  const QByteArray bytes = tableToCsv(model).toUtf8();
  if (file.write(bytes) != bytes.size() || !file.commit()) {
    throw std::runtime_error("cannot write table '" + path.toStdString() + "': " + file.errorString().toStdString());
  }
}

}  // namespace powdertwin::gui
