// SPDX-License-Identifier: Apache-2.0
#pragma once
// The Diagnosis tab written out as one HTML page that stands on its own: the verdict, each table
// of the tab as it shows it (error before and after per condition in the manner of the paper's
// Tables 5-7, the candidate effects with their scores, the residual of the starting model) and
// the overlay images embedded as PNG data URIs, so the page can be mailed or archived alone.
// The numbers are the tab's own cell texts, so the report says what the user saw.
#include <QList>
#include <QString>
#include <QStringList>

class QAbstractItemModel;

namespace powdertwin::gui {

struct ReportTable {
  QString title;
  const QAbstractItemModel* model;
};

struct DiagnosisReport {
  QString source;        // the diagnosis.json shown
  QString verdictHtml;   // the verdict as the tab shows it (rich text, already escaped)
  QList<ReportTable> tables;
  QStringList images;    // PNG files, embedded under their file names
};

// The page's HTML.
QString diagnosisReportHtml(const DiagnosisReport& report);
// Writes it atomically; throws std::runtime_error naming the file when it cannot.
void writeDiagnosisReport(const QString& path, const DiagnosisReport& report);

}  // namespace powdertwin::gui
