// SPDX-License-Identifier: Apache-2.0
#include "gui/app/DiagnosisReport.h"

#include <QAbstractItemModel>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QFont>

#include <stdexcept>

#include "libdem/io/AtomicFile.h"
#include "powdertwin/Version.h"

namespace powdertwin::gui {
namespace {

QString tableHtml(const QAbstractItemModel& m) {
  QString out = QStringLiteral("<table>\n<tr>");
  for (int c = 0; c < m.columnCount(); ++c)
    out += "<th>" + m.headerData(c, Qt::Horizontal, Qt::DisplayRole).toString().toHtmlEscaped() + "</th>";
  out += "</tr>\n";
  for (int r = 0; r < m.rowCount(); ++r) {
    out += "<tr>";
    for (int c = 0; c < m.columnCount(); ++c) {
      const QModelIndex i = m.index(r, c);
      QString text = m.data(i, Qt::DisplayRole).toString().toHtmlEscaped();
      // The chosen effect is bold in the tab; so it is here.
      if (m.data(i, Qt::FontRole).value<QFont>().bold()) text = "<b>" + text + "</b>";
      out += "<td>" + text + "</td>";
    }
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

QString imageHtml(const QString& file) {
  QFile f(file);
  const QString name = QFileInfo(file).fileName().toHtmlEscaped();
  if (!f.open(QIODevice::ReadOnly)) return "<p class='missing'>" + name + " could not be read</p>\n";
  return QStringLiteral("<figure><img alt='%1' src='data:image/png;base64,%2'><figcaption>%1</figcaption></figure>\n")
      .arg(name, QString::fromLatin1(f.readAll().toBase64()));
}

}  // namespace

QString diagnosisReportHtml(const DiagnosisReport& report) {
  QString body = QStringLiteral("<h1>Diagnosis: the effect the model lacks</h1>\n");
  body += QStringLiteral("<p class='source'>%1 · %2 %3 · %4</p>\n")
              .arg(QDir::toNativeSeparators(report.source).toHtmlEscaped(), QString::fromLatin1(kProgramName),
                   QString::fromLatin1(kVersion), QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
  body += "<p class='verdict'>" + report.verdictHtml + "</p>\n";
  for (const ReportTable& t : report.tables) {
    body += "<h2>" + t.title.toHtmlEscaped() + "</h2>\n";
    if (t.model) body += tableHtml(*t.model);
  }
  body += QStringLiteral("<h2>Overlays</h2>\n");
  if (report.images.isEmpty()) body += QStringLiteral("<p class='missing'>No overlays beside this result.</p>\n");
  for (const QString& image : report.images) body += imageHtml(image);
  return QStringLiteral("<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'><title>Diagnosis report</title><style>"
                        "body{font-family:sans-serif;max-width:1200px;margin:2em auto;color:#222}"
                        "table{border-collapse:collapse;margin:0.8em 0}td,th{border:1px solid #bbb;padding:3px 8px;"
                        "text-align:right}th{background:#eee}td:first-child{text-align:left}img{max-width:100%}"
                        ".missing{color:#a00}.source{color:#666}.verdict{font-size:1.1em}</style></head><body>\n") +
         body + QStringLiteral("</body></html>\n");
}

void writeDiagnosisReport(const QString& path, const DiagnosisReport& report) {
  writeTextAtomically(path.toStdString(), diagnosisReportHtml(report).toStdString());
}

}  // namespace powdertwin::gui
