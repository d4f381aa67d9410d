// SPDX-License-Identifier: Apache-2.0
#include "gui/app/EmptyHint.h"

#include <QAbstractItemModel>
#include <QAbstractItemView>
#include <QEvent>

namespace powdertwin::gui {

EmptyHint::EmptyHint(QWidget* area, const QString& text) : QLabel(text, area), area_(area) {
  setObjectName("emptyHint");
  setWordWrap(true);
  setAlignment(Qt::AlignCenter);
  setTextFormat(Qt::RichText);
  setAttribute(Qt::WA_TransparentForMouseEvents);  // drops and clicks reach the area below
  setStyleSheet(QStringLiteral("color: #6b6f76; padding: 12px;"));
  area_->installEventFilter(this);
  hide();
  fit();
}

void EmptyHint::setShown(bool shown) {
  setVisible(shown);
  if (shown) {
    fit();
    raise();
  }
}

bool EmptyHint::eventFilter(QObject* watched, QEvent* event) {
  if (watched == area_ && (event->type() == QEvent::Resize || event->type() == QEvent::Show)) fit();
  return QLabel::eventFilter(watched, event);
}

void EmptyHint::fit() {
  const int margin = 8;
  setGeometry(area_->rect().adjusted(margin, margin, -margin, -margin));
}

EmptyHint* addEmptyHint(QAbstractItemView* view, const QString& text) {
  auto* hint = new EmptyHint(view->viewport(), text);
  const auto update = [view, hint] { hint->setShown(!view->model() || view->model()->rowCount() == 0); };
  if (QAbstractItemModel* model = view->model()) {
    QObject::connect(model, &QAbstractItemModel::rowsInserted, hint, update);
    QObject::connect(model, &QAbstractItemModel::rowsRemoved, hint, update);
    QObject::connect(model, &QAbstractItemModel::modelReset, hint, update);
    QObject::connect(model, &QAbstractItemModel::layoutChanged, hint, update);
  }
  update();
  return hint;
}

}  // namespace powdertwin::gui
