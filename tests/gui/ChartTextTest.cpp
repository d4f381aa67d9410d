// SPDX-License-Identifier: Apache-2.0
// The charts' text at the window's default size: every line of a title fits across the chart,
// and the legend lies inside the chart, below the plot and its axis titles, with room for its
// rows (the first release cut legends to "Yiel…" and the Mohr chart's subtitle to "φli…").
#include <gtest/gtest.h>

#include <QChart>
#include <QFontMetricsF>
#include <QLegend>
#include <QLegendMarker>
#include <QLogValueAxis>
#include <QRegularExpression>
#include <QTextDocument>
#include <QValueAxis>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "GuiTestSupport.h"
#include "gui/app/BackgroundTask.h"
#include "gui/app/ChartPanel.h"
#include "gui/app/MainWindow.h"
#include "gui/app/ShearView.h"
#include "gui/charts/CalibrationCharts.h"
#include "gui/charts/ChartExport.h"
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


// The equal-aspect σ–τ chart on a wide, short plot (the Compare tab's yield loci): the stretched
// axis gets round ticks, and the short axis more than its zero (it showed only "0" before).
TEST(ChartText, AnEqualAspectChartHasRoundTicksOnBothAxes) {
  app();
  for (const QSizeF size : {QSizeF(1000, 170), QSizeF(300, 700), QSizeF(600, 600)}) {
    SCOPED_TRACE(std::to_string(size.width()) + " x " + std::to_string(size.height()));
    QChart chart;
    chart.legend()->hide();
    charts::styleChart(chart, "Yield loci");
    auto* x = charts::addValueAxis(chart, Qt::AlignBottom, "σ [kPa]");
    auto* y = charts::addValueAxis(chart, Qt::AlignLeft, "τ [kPa]");
    x->setRange(0.0, 8.3);
    y->setRange(0.0, 4.1);
    chart.setProperty("equalAspect", true);
    chart.resize(size);
    charts::fitToSize(chart, size);
    charts::applyEqualAspect(chart);
    const QRectF area = chart.plotArea();
    // One kPa as long on both axes (to a few pixels: new tick labels move the plot area's edge
    // until the panel's next refit).
    EXPECT_NEAR((x->max() - x->min()) / area.width(), (y->max() - y->min()) / area.height(),
                0.03 * (x->max() - x->min()) / area.width());
    for (QValueAxis* a : {x, y}) {
      ASSERT_EQ(a->tickType(), QValueAxis::TicksDynamic);
      EXPECT_EQ(a->tickAnchor(), 0.0);
      const double step = a->tickInterval();
      const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
      EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 2.5) < 1e-9 ||
                  std::abs(mantissa - 5) < 1e-9)
          << "step " << step;
      const double ticks = std::floor((a->max() + 1e-9) / step) - std::ceil((a->min() - 1e-9) / step) + 1;
      EXPECT_GE(ticks, 3) << "step " << step << " over " << a->min() << " .. " << a->max();
      EXPECT_LE(ticks, 11) << "step " << step << " over " << a->min() << " .. " << a->max();
    }
    // The longer axis' grid lines fall on the shorter one's.
    const double ratio = std::max(x->tickInterval(), y->tickInterval()) / std::min(x->tickInterval(), y->tickInterval());
    EXPECT_NEAR(ratio, std::round(ratio), 1e-9);
  }
}

// The calibration's convergence chart: ticks on whole trials (a %d label on a tick at 0.75 read
// "0 1 2 2 3"), and a log axis of whole decades, so that it has at least two labels.
TEST(ChartText, TheConvergenceChartTicksWholeTrialsAndWholeDecades) {
  app();
  for (const std::vector<double>& objectives : {std::vector<double>{330.8, 148.3, 361.5}, std::vector<double>(37, 5.0)}) {
    SCOPED_TRACE(std::to_string(objectives.size()) + " trials");
    std::unique_ptr<QChart> chart(charts::convergenceChart(objectives));
    auto* x = qobject_cast<QValueAxis*>(chart->axes(Qt::Horizontal).value(0));
    auto* y = qobject_cast<QLogValueAxis*>(chart->axes(Qt::Vertical).value(0));
    ASSERT_NE(x, nullptr);
    ASSERT_NE(y, nullptr);
    ASSERT_EQ(x->tickType(), QValueAxis::TicksDynamic);
    EXPECT_EQ(x->tickInterval(), std::round(x->tickInterval()));
    EXPECT_EQ(x->tickAnchor(), std::round(x->tickAnchor()));
    EXPECT_LE((x->max() - x->min()) / x->tickInterval(), 11.0);
    const double decades = std::log10(y->max()) - std::log10(y->min());
    EXPECT_GE(decades, 1.0 - 1e-9);
    EXPECT_NEAR(decades, std::round(decades), 1e-9);
  }
}

}  // namespace
}  // namespace powdertwin::gui
