// SPDX-License-Identifier: Apache-2.0
#pragma once
// A chart on screen that can also be written to PNG or SVG. The chart is built by a factory
// (the same function from gui/charts that the CLI uses), so the exported file is drawn by the
// very code that draws the screen, and exporting never disturbs the chart on screen.
#include <QChartView>
#include <QString>
#include <QTimer>

#include <functional>

namespace powdertwin::gui {

class EmptyHint;

class ChartPanel : public QChartView {
  Q_OBJECT
 public:
  using Factory = std::function<QChart*()>;

  // name is used for file names ("yield_locus") and the title of the export dialog.
  ChartPanel(const QString& name, QWidget* parent = nullptr);

  const QString& name() const { return name_; }
  void setFactory(Factory factory);  // rebuilds the chart on screen
  bool hasChart() const { return static_cast<bool>(factory_); }
  void rebuild();
  // What the panel says while it has no chart: what to open and how ("No data yet" until set).
  void setEmptyText(const QString& text);
  QString emptyText() const;

  // Writes the chart to path (.png or .svg, atomically). Throws on a bad extension or I/O error.
  void exportTo(const QString& path, QSize size = QSize(1000, 700)) const;

 protected:
  void contextMenuEvent(QContextMenuEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void fitEqualAspect();

  QString name_;
  Factory factory_;
  QTimer refit_;  // charts with equal axis scales (Mohr circles) are re-fitted after a resize
  EmptyHint* emptyHint_ = nullptr;  // what it says while it has no chart
};

}  // namespace powdertwin::gui
