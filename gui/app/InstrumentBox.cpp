// SPDX-License-Identifier: Apache-2.0
#include "gui/app/InstrumentBox.h"

#include <exception>

#include "gui/app/ErrorDialog.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/twin/Instrument.h"

namespace powdertwin::gui {

InstrumentBox::InstrumentBox(const QString& noneText, QWidget* parent) : QComboBox(parent) {
  if (!noneText.isEmpty()) addItem(noneText, QString());
  for (const twin::Instrument& i : twin::instruments()) {
    addItem(QString::fromStdString(i.title), QString::fromStdString(i.name));
    setItemData(count() - 1,
                tr("%1: inner radius %2 mm, %3").arg(QString::fromStdString(i.name)).arg(i.radius * 1e3, 0, 'g', 4)
                    .arg(i.photographs ? tr("time-averaged photographs") : tr("videos")),
                Qt::ToolTipRole);
  }
}

const twin::Instrument* InstrumentBox::instrument() const { return twin::findInstrument(name().toStdString()); }

QString InstrumentBox::name() const { return currentData().toString(); }

bool InstrumentBox::setName(const QString& name) {
  const QString key = name.isEmpty() && findData(QString()) < 0
                          ? QString::fromStdString(twin::defaultInstrument().name) : name;
  const int index = findData(key);
  if (index < 0) return false;
  setCurrentIndex(index);
  return true;
}

void InstrumentBox::restoreName(const QString& name, const QString& key) {
  if (setName(name)) return;
  setName({});
  const InputError error("project", "'" + key.toStdString() + "': unknown instrument '" + name.toStdString() +
                                        "' (known: " + twin::instrumentNames() + "); opened with the default");
  showError(this, describeError(std::make_exception_ptr(error), tr("Reading the instrument of the project")));
}

}  // namespace powdertwin::gui
