// SPDX-License-Identifier: Apache-2.0
#include "gui/app/ChartPanel.h"

#include <QChart>
#include <QContextMenuEvent>
#include <QFileDialog>
#include <QGraphicsLayout>
#include <QMenu>

#include <memory>

#include "gui/app/EmptyHint.h"
#include "gui/app/ErrorDialog.h"
#include "gui/charts/ChartExport.h"
#include "gui/charts/ChartStyle.h"

namespace powdertwin::gui {

ChartPanel::ChartPanel(const QString& name, QWidget* parent) : QChartView(parent), name_(name) {
  setRenderHint(QPainter::Antialiasing);
  setMinimumSize(320, 240);
  auto* empty = new QChart;
  empty->setTitle(tr("No data yet"));
  empty->legend()->hide();
  setChart(empty);
  refit_.setSingleShot(true);
  refit_.setInterval(60);
  connect(&refit_, &QTimer::timeout, this, &ChartPanel::rebuild);
}

void ChartPanel::setEmptyText(const QString& text) {
  if (!emptyHint_) emptyHint_ = new EmptyHint(viewport(), text);
  emptyHint_->setText(text);
  rebuild();
}

QString ChartPanel::emptyText() const { return emptyHint_ ? emptyHint_->text() : tr("No data yet"); }

void ChartPanel::resizeEvent(QResizeEvent* event) {
  QChartView::resizeEvent(event);
  if (chart()) charts::fitToSize(*chart(), QSizeF(viewport()->size()));
  if (chart() && chart()->property("equalAspect").toBool()) refit_.start();
}

void ChartPanel::fitEqualAspect() {
  // The ranges are widened from the chart's own, so start from a fresh chart each time.
  QChart* c = chart();
  if (!c || !c->property("equalAspect").toBool()) return;
  c->resize(viewport()->size());
  c->layout()->activate();
  charts::applyEqualAspect(*c);
  // Lay the axes out again now: their tick type changed, and a chart on screen would otherwise
  // keep the fixed ticks of its first layout until something else moves it.
  c->layout()->invalidate();
  c->layout()->activate();
}

void ChartPanel::setFactory(Factory factory) {
  factory_ = std::move(factory);
  rebuild();
}

void ChartPanel::rebuild() {
  QChart* old = chart();
  QChart* fresh = factory_ ? factory_() : nullptr;
  if (!fresh) {
    fresh = new QChart;
    if (!emptyHint_) fresh->setTitle(tr("No data yet"));
    fresh->legend()->hide();
  }
  if (emptyHint_) emptyHint_->setShown(!factory_);
  setChart(fresh);  // the view owns the new chart; the old one is ours to delete
  delete old;
  charts::fitToSize(*fresh, QSizeF(viewport()->size()));
  fitEqualAspect();
}

void ChartPanel::exportTo(const QString& path, QSize size) const {
  if (!factory_) throw std::invalid_argument("the plot '" + name_.toStdString() + "' has no data to export");
  std::unique_ptr<QChart> copy(factory_());
  charts::exportChart(*copy, path, size);
}

void ChartPanel::contextMenuEvent(QContextMenuEvent* event) {
  QMenu menu(this);
  QAction* png = menu.addAction(tr("Export plot as PNG…"));
  QAction* svg = menu.addAction(tr("Export plot as SVG…"));
  png->setEnabled(hasChart());
  svg->setEnabled(hasChart());
  QAction* chosen = menu.exec(event->globalPos());
  if (!chosen) return;
  const bool asPng = chosen == png;
  const QString path = QFileDialog::getSaveFileName(this, tr("Export plot"), name_ + (asPng ? ".png" : ".svg"),
                                                    asPng ? tr("PNG image (*.png)") : tr("SVG drawing (*.svg)"));
  if (path.isEmpty()) return;
  try {
    exportTo(path);
  } catch (...) {
    showError(this, describeError(std::current_exception(), tr("Exporting the plot")));
  }
}

}  // namespace powdertwin::gui
