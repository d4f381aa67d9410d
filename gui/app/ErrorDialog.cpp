// SPDX-License-Identifier: Apache-2.0
#include "gui/app/ErrorDialog.h"

#include <QFileInfo>
#include <QMessageBox>

#include <new>
#include <stdexcept>

#include "libanalysis/common/InputError.h"

namespace powdertwin::gui {

ErrorReport describeError(std::exception_ptr error, const QString& action) {
  ErrorReport report;
  report.title = action.isEmpty() ? QObject::tr("Something went wrong") : action + QObject::tr(" failed");
  try {
    if (error) std::rethrow_exception(error);
    report.detail = QObject::tr("Unknown error.");
  } catch (const InputError& e) {
    report.file = QString::fromStdString(e.file());
    report.line = static_cast<int>(e.line());
    report.column = static_cast<int>(e.column());
    report.detail = QString::fromStdString(e.problem());
    QString where = report.file.isEmpty() ? QObject::tr("the input") : QFileInfo(report.file).fileName();
    if (report.line > 0) where += QObject::tr(", line %1").arg(report.line);
    if (report.column > 0) where += QObject::tr(", column %1").arg(report.column);
    report.summary = where;
  } catch (const std::invalid_argument& e) {
    report.detail = QString::fromStdString(e.what());
    report.summary = QObject::tr("Invalid input");
  } catch (const std::bad_alloc&) {
    report.detail = QObject::tr("Not enough memory for this job.");
    report.summary = QObject::tr("Out of memory");
  } catch (const std::exception& e) {
    report.detail = QString::fromStdString(e.what());
    report.summary = QObject::tr("Internal error");
  } catch (...) {
    report.detail = QObject::tr("Unknown error.");
    report.summary = QObject::tr("Internal error");
  }
  return report;
}

QMessageBox* showError(QWidget* parent, const ErrorReport& report) {
  auto* box = new QMessageBox(parent);
  box->setObjectName("errorDialog");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setIcon(QMessageBox::Warning);
  box->setWindowTitle(report.title);
  box->setText(QStringLiteral("<b>%1</b>").arg(report.summary.toHtmlEscaped()));
  QString info = report.detail;
  if (!report.file.isEmpty()) info += QObject::tr("\n\nFile: %1").arg(report.file);
  box->setInformativeText(info);
  box->setTextFormat(Qt::RichText);
  box->setStandardButtons(QMessageBox::Ok);
  box->open();
  return box;
}

}  // namespace powdertwin::gui
