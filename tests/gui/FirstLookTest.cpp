// SPDX-License-Identifier: Apache-2.0
// What a new user meets: every tab says at start what to open and how; on the Compare tab's time
// chart measurement and simulation are told apart (experiment gray, simulation black, a legend
// that says which is which) and no axis title is cut short at the window's default size.
#include <gtest/gtest.h>

#include <QAbstractAxis>
#include <QChart>
#include <QFontMetricsF>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QTabWidget>

#include <map>
#include <memory>

#include "GuiTestSupport.h"
#include "gui/app/BackgroundTask.h"
#include "gui/app/ChartPanel.h"
#include "gui/app/CompareView.h"
#include "gui/app/EmptyHint.h"
#include "gui/app/MainWindow.h"

namespace powdertwin::gui {
namespace {

using testing::app;
using testing::findErrorDialog;
using testing::saveScreenshot;
using testing::sourcePath;
using testing::waitUntil;

// The hints the current tab shows (what its empty areas say).
QString shownHints(QWidget& tab) {
  QStringList texts;
  for (EmptyHint* hint : tab.findChildren<EmptyHint*>())
    if (hint->isVisibleTo(&tab) && hint->isVisible()) texts << hint->text();
  return texts.join("\n");
}

TEST(FirstLook, EveryTabSaysWhatToOpenAndHowAtStart) {
  app();
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();  // the default size
  // Each tab, and the words of what it asks for.
  const std::map<QString, QStringList> asks = {
      {"shear", {"ring shear tester exports", "File ▸ Open"}},
      {"drum", {"drum video", "photograph", "File ▸ Open"}},
      {"simulation", {"<i>Run</i>"}},
      {"compare", {"measured shear test", "<i>Open measurement…</i>", "<i>Run twin…</i>"}},
      {"calibration", {"<i>Run calibration…</i>", "<i>Open calibration…</i>"}},
      {"diagnosis", {"<i>Run diagnosis…</i>", "<i>Open diagnosis…</i>"}},
      {"parameters", {"File ▸ Open", ".json"}}};
  ASSERT_EQ(window->viewKeys().size(), static_cast<qsizetype>(asks.size()));
  for (const QString& key : window->viewKeys()) {
    ASSERT_TRUE(window->showView(key));
    waitUntil([] { return false; }, 50);
    const QString hints = shownHints(*window->view(key));
    ASSERT_TRUE(asks.count(key)) << key.toStdString();
    for (const QString& words : asks.at(key))
      EXPECT_TRUE(hints.contains(words)) << key.toStdString() << " does not say \"" << words.toStdString() << "\": "
                                         << hints.toStdString();
    saveScreenshot(*window, "first_look_" + key);
  }
  // Once something is open the hints go.
  ASSERT_TRUE(window->showView("shear"));
  window->openPaths({sourcePath("data/shear/nmc622-old_04kPa_r1.txt")});
  ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }));
  ASSERT_EQ(findErrorDialog(), nullptr);
  waitUntil([] { return false; }, 50);
  EXPECT_FALSE(shownHints(*window->view("shear")).contains("No shear test open")) << shownHints(*window->view("shear")).toStdString();
}

TEST(FirstLook, TheCompareTimeChartTellsExperimentFromSimulation) {
  app();
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();  // the default size
  ASSERT_TRUE(window->showView("compare"));
  auto* view = qobject_cast<CompareView*>(window->view("compare"));
  window->openPaths({sourcePath("data/drum/lab-c_44rpm.mp4"), sourcePath("data/drum/sim-lab_44rpm.mp4")});
  ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }, 120000));
  ASSERT_EQ(findErrorDialog(), nullptr) << findErrorDialog()->informativeText().toStdString();
  waitUntil([] { return false; }, 300);
  ChartPanel* panel = view->drum()->chart();
  ASSERT_TRUE(panel->hasChart());
  QChart* chart = panel->chart();

  // Experiment light gray and broad, simulation black, each of its three quantities.
  int experiment = 0, simulation = 0;
  for (QAbstractSeries* s : chart->series()) {
    auto* line = qobject_cast<QLineSeries*>(s);
    ASSERT_NE(line, nullptr);
    if (line->name().startsWith("experiment")) {
      EXPECT_EQ(line->pen().color(), QColor(170, 170, 170)) << line->name().toStdString();
      EXPECT_GT(line->pen().widthF(), 3.0);
      ++experiment;
    } else {
      EXPECT_TRUE(line->name().startsWith("simulation")) << line->name().toStdString();
      EXPECT_EQ(line->pen().color(), QColor(Qt::black)) << line->name().toStdString();
      ++simulation;
    }
  }
  EXPECT_EQ(experiment, 3);
  EXPECT_EQ(simulation, 3);
  // The legend names each line, and draws it as the chart does (its colour and dashes).
  QStringList labels;
  for (QLegendMarker* m : chart->legend()->markers())
    if (m->isVisible()) labels << m->label();
  for (const char* who : {"experiment", "simulation"})
    for (const char* what : {"centroid x", "centroid y", "dynamic angle"})
      EXPECT_TRUE(labels.contains(QString(who) + " " + what)) << labels.join(", ").toStdString();
  EXPECT_EQ(chart->legend()->markerShape(), QLegend::MarkerShapeFromSeries);

  // Every axis title in full or in its short form, within its axis.
  const QRectF plot = chart->plotArea();
  for (QAbstractAxis* axis : chart->axes()) {
    const double room = axis->orientation() == Qt::Vertical ? plot.height() : plot.width();
    EXPECT_LE(QFontMetricsF(axis->titleFont()).horizontalAdvance(axis->titleText()), room)
        << axis->titleText().toStdString() << " is cut short";
  }
  saveScreenshot(*window, "first_look_compare_drum");
}

}  // namespace
}  // namespace powdertwin::gui
