// SPDX-License-Identifier: Apache-2.0
#pragma once
// Every table of the application exports as CSV. The screen shows rounded, locale-formatted
// text with units; Qt::UserRole holds the export form: a cell's unrounded number (in the unit
// its header names), or a list of numbers (e.g. mean and std) that becomes several fields; a
// header's Qt::UserRole may give its export name(s) with the unit ("σ1 [kPa]", or a list).
#include <QString>

class QAbstractItemModel;

namespace powdertwin::gui {

// CSV in the locale's convention: decimal point with ',' between fields, or decimal comma with
// ';' between fields (what spreadsheets in such locales expect). Written atomically (QSaveFile).
// Throws std::runtime_error naming the file when it cannot be written.
void exportTableCsv(const QAbstractItemModel& model, const QString& path);

// The CSV text itself (for tests and the clipboard).
QString tableToCsv(const QAbstractItemModel& model);

}  // namespace powdertwin::gui
