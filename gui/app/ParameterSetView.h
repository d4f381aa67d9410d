// SPDX-License-Identifier: Apache-2.0
#pragma once
// Parameter sets view: opens a parameter set (docs/parameters.md), shows every value of it with
// its unit in one table, lets each be edited — checked as it is typed by the library's own
// reading of the set (params::parameterSetFromJson, what `powdertwin params check` runs), its
// message shown under the table — saves it atomically, and writes it as a LIGGGHTS or LAMMPS deck
// of the drum or the shear cell (the calls of `powdertwin export`).
#include <QJsonObject>
#include <QString>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gui/app/View.h"
#include "libanalysis/params/ParameterSet.h"

class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace powdertwin::gui {

class ParameterSetView : public View {
  Q_OBJECT
 public:
  explicit ParameterSetView(BackgroundTask& task, QWidget* parent = nullptr);

  QString title() const override { return tr("Parameters"); }
  QString key() const override { return QStringLiteral("parameters"); }
  QString fileFilter() const override;
  bool accepts(const QFileInfo& file) const override;
  void openFiles(const QStringList& paths) override;
  QStringList openFilesList() const override;
  QJsonObject saveState() const override;
  void restoreState(const QJsonObject& state) override;
  void clear() override;
  QList<NamedTable> tables() const override;

  // The set as edited, when it reads; the library's message (without the file) when it does not.
  const std::optional<params::ParameterSet>& parameterSet() const { return set_; }
  const QString& problem() const { return problem_; }
  bool modified() const { return modified_; }

  // The value at a key path ("contacts.particle_particle.restitution") as the table shows it;
  // setValue edits it as typing it into the table would (checked at once).
  QString value(const QString& path) const;
  bool setValue(const QString& path, const QString& text);
  // Checks the set with one value as it stands while typing (the table is not changed).
  void checkWhileTyping(int row, const QString& text);

  // Writes the set (only a valid one); false with the reason in a dialog otherwise.
  bool saveTo(const QString& path);
  // Writes the deck of a scene ("drum" or "shear") for an engine ("liggghts" or "lammps") into
  // folder; the caveats the export lists, or nothing when it failed (the reason in a dialog).
  std::optional<std::vector<std::string>> exportDeck(const QString& engine, const QString& scene, const QString& folder);

 private:
  void load(const QString& path, const nlohmann::json& document, bool modified);
  void fillTable();
  void rowEdited(int row);
  // The document with the value of `row` replaced by `text` (typed as the value it replaces).
  nlohmann::json withValue(int row, const QString& text) const;
  void check(const nlohmann::json& document);
  void showStatus();
  void save();
  void saveAs();
  void exportClicked();

  QString path_;
  nlohmann::json document_;           // the set as edited, in its file's layout
  std::vector<nlohmann::json::json_pointer> leaves_;  // one per table row
  std::optional<params::ParameterSet> set_;
  std::vector<std::string> warnings_;
  QString problem_;
  bool modified_ = false;
  bool filling_ = false;

  QLabel* fileLabel_;
  QTableWidget* table_;
  QLabel* status_;
  QPushButton* saveButton_;
  QPushButton* saveAsButton_;
  QPushButton* exportButton_;
  QComboBox* engine_;
  QComboBox* scene_;
};

}  // namespace powdertwin::gui
