// SPDX-License-Identifier: Apache-2.0
#pragma once
// A sentence over an area that has nothing to show yet — a chart without data, a table without
// rows — saying what to open and how, so that no tab opens blank. It covers its area (and follows
// its size) while shown.
#include <QLabel>
#include <QString>

class QAbstractItemView;

namespace powdertwin::gui {

class EmptyHint : public QLabel {
  Q_OBJECT
 public:
  // Over `area` (a child of it); hidden until setShown(true).
  EmptyHint(QWidget* area, const QString& text);
  void setShown(bool shown);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void fit();
  QWidget* area_;
};

// A hint over a table's rows, shown while its model has none.
EmptyHint* addEmptyHint(QAbstractItemView* view, const QString& text);

}  // namespace powdertwin::gui
