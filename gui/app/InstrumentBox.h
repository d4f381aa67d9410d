// SPDX-License-Identifier: Apache-2.0
#pragma once
// The drum instrument, chosen from the library's one table (twin/Instrument.h): each entry by its
// title, its key ("paper-drum", "granudrum") as the item's data, what a project or a config keeps.
// With a `noneText`, a first entry for "no instrument" (a calibration config without the key).
#include <QComboBox>
#include <QString>

namespace powdertwin::twin {
struct Instrument;
}

namespace powdertwin::gui {

class InstrumentBox : public QComboBox {
  Q_OBJECT
 public:
  explicit InstrumentBox(const QString& noneText = {}, QWidget* parent = nullptr);
  // The chosen instrument, or nullptr for the "none" entry.
  const twin::Instrument* instrument() const;
  // The chosen instrument's key; empty for the "none" entry.
  QString name() const;
  // Chooses the instrument of that key (empty: the "none" entry, else the default); false when
  // the table holds no such instrument (the choice then stays).
  bool setName(const QString& name);
  // The choice a project kept under `key` ("drum.settings.instrument"): none (a project from
  // before the choice) is the default; an unknown one is the default too, and an error dialog
  // names the key and the known instruments.
  void restoreName(const QString& name, const QString& key);
};

}  // namespace powdertwin::gui
