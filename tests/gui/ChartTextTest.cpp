// The charts' text at the window's default size: every line of a title fits across the chart,
// and the legend lies inside the chart, below the plot and its axis titles, with room for its
// rows (the first release cut legends to "Yiel…" and the Mohr chart's subtitle to "φli…").
#include <gtest/gtest.h>

#include <QChart>
#include <QFontMetricsF>
#include <QLegend>
#include <QLegendMarker>
#include <QRegularExpression>
#include <QTextDocument>
#include <QValueAxis>

#include <memory>

#include "GuiTestSupport.h"
#include "gui/app/BackgroundTask.h"
#include "gui/app/ChartPanel.h"
#include "gui/app/MainWindow.h"
#include "gui/app/ShearView.h"
#include "gui/charts/ChartStyle.h"

namespace powdertwin::gui {
namespace {

using testing::app;
using testing::saveScreenshot;
using testing::sourcePath;
using testing::waitUntil;

// The lines of a rich-text title as shown, tags removed.
QStringList titleLines(const QString& title) {
  QString text = title;
  text.replace(QRegularExpression(QStringLiteral("<br\\s*/?>")), QStringLiteral("\n"));
  QTextDocument doc;
  doc.setHtml(text.replace('\n', QStringLiteral("<br>")));
  return doc.toPlainText().split(QChar::LineSeparator).join('\n').split('\n', Qt::SkipEmptyParts);
}

TEST(ChartText, TitlesAndLegendsFitAtTheDefaultWindowSize) {
  app();
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();  // the default size
  window->openPaths({sourcePath(QStringLiteral("data/shear/nmc622-old_04kPa_r1.txt"))});
  ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }));
  auto* view = qobject_cast<ShearView*>(window->view("shear"));
  ASSERT_NE(view, nullptr);
  view->selectLocus(0);
  QApplication::processEvents();
  waitUntil([] { return false; }, 300);  // the equal-aspect chart refits after its resize
  int checked = 0;
  for (ChartPanel* panel : view->charts()) {
    if (!panel->isVisible() || !panel->hasChart()) continue;
    QChart* chart = panel->chart();
    const QSizeF size = chart->size();
    QFont plain = chart->titleFont();
    plain.setBold(false);
    const QStringList lines = titleLines(chart->title());
    for (int i = 0; i < lines.size(); ++i)
      EXPECT_LE(QFontMetricsF(i == 0 ? chart->titleFont() : plain).horizontalAdvance(lines[i]), size.width() - 16)
          << panel->name().toStdString() << ": title line '" << lines[i].toStdString() << "' is wider than the chart";
    QLegend* legend = chart->legend();
    if (legend->isVisible()) {
      const QRectF box = legend->geometry();
      EXPECT_GE(box.top(), chart->plotArea().bottom() + 20) << panel->name().toStdString() << ": legend over the plot";
      EXPECT_LE(box.bottom(), size.height() + 0.5) << panel->name().toStdString() << ": legend below the chart";
      EXPECT_GE(box.left(), 0);
      EXPECT_LE(box.right(), size.width() + 0.5);
      // A legend in one row needs at least each label's text and marker across: less, and Qt
      // cuts the labels short.
      if (legend->isAttachedToChart()) {
        const QFontMetricsF fm(legend->font());
        double needed = 0.0;
        for (QLegendMarker* m : legend->markers())
          if (m->isVisible()) needed += fm.horizontalAdvance(m->label()) + fm.height();
        EXPECT_LE(needed, box.width()) << panel->name().toStdString() << ": legend labels cut short";
      }
    }
    ++checked;
  }
  EXPECT_GE(checked, 2);
  saveScreenshot(*window, "chart_text_default_size");
}

TEST(ChartText, AnAxisTitleLongerThanItsAxisShowsItsSymbolAndUnit) {
  app();
  QChart chart;
  chart.legend()->hide();
  charts::styleChart(chart, "Yield locus");
  auto* x = charts::addValueAxis(chart, Qt::AlignBottom, "Normal stress σ [kPa]");
  auto* y = charts::addValueAxis(chart, Qt::AlignLeft, "Shear stress τ [kPa]");
  chart.resize(QSizeF(600, 170));  // a short plot: the y axis is shorter than its title
  charts::fitToSize(chart, QSizeF(600, 170));
  EXPECT_EQ(y->titleText(), "τ [kPa]");
  EXPECT_EQ(x->titleText(), "Normal stress σ [kPa]");  // it fits along the wide x axis
  chart.resize(QSizeF(600, 600));
  charts::fitToSize(chart, QSizeF(600, 600));
  EXPECT_EQ(y->titleText(), "Shear stress τ [kPa]");  // back in full once there is room
}

}  // namespace
}  // namespace powdertwin::gui
