// SPDX-License-Identifier: Apache-2.0
#pragma once
// Turns an exception into words a lab technician can act on (which file, which line and column,
// what was wrong) and shows them in a message box that does not block the caller.
#include <QString>

#include <exception>

class QMessageBox;
class QWidget;

namespace powdertwin::gui {

struct ErrorReport {
  QString title;    // e.g. "Cannot read the shear-test export"
  QString summary;  // one line: "broken.csv, line 12, column 3"
  QString detail;   // the problem itself
  QString file;     // empty when no file is involved
  int line = 0;     // 1-based, 0 = not applicable
  int column = 0;
};

// action says what was being done ("Opening a shear-test export").
ErrorReport describeError(std::exception_ptr error, const QString& action);

// Shows the report in a window-modal QMessageBox (object name "errorDialog") opened with open(),
// so tests and callers are never blocked. The box deletes itself when closed.
QMessageBox* showError(QWidget* parent, const ErrorReport& report);

}  // namespace powdertwin::gui
