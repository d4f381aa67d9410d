#pragma once
// Every table of the application exports as CSV. Cells that hold a number carry it unrounded
// in Qt::UserRole (in the column's display unit, named in the header), so the CSV keeps full
// precision while the screen shows rounded, locale-formatted text.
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
