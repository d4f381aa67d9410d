// SPDX-License-Identifier: Apache-2.0
#include "gui/app/ParameterSetView.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QStyledItemDelegate>
#include <QTableWidget>
#include <QVBoxLayout>

#include <exception>
#include <functional>

#include "gui/app/EmptyHint.h"
#include "gui/app/ErrorDialog.h"
#include "gui/app/Quantity.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/common/JsonFields.h"
#include "libanalysis/common/TextFile.h"
#include "libanalysis/export/DrumDeck.h"
#include "libanalysis/export/ExportRecord.h"
#include "libanalysis/export/ShearCellDeck.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libanalysis/twin/DrumTwin.h"
#include "libanalysis/twin/ShearTwin.h"

namespace powdertwin::gui {
namespace {

using nlohmann::json;

// Every value of a document (numbers, strings, booleans, null), in document order, with the path
// the table shows for it: "contacts.particle_particle.restitution", "particles.size_distribution[0].diameter".
void collectLeaves(const json& j, const json::json_pointer& at, const std::string& shown,
                   std::vector<std::pair<json::json_pointer, std::string>>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      collectLeaves(it.value(), at / it.key(), shown.empty() ? it.key() : shown + "." + it.key(), out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) collectLeaves(j[i], at / i, shown + "[" + std::to_string(i) + "]", out);
  } else {
    out.emplace_back(at, shown);
  }
}

QString shownValue(const json& v) {
  if (v.is_string()) return QString::fromStdString(v.get<std::string>());
  if (v.is_number_float()) return QLocale().toString(v.get<double>(), 'g', QLocale::FloatingPointShortest);
  return QString::fromStdString(v.dump());
}

// What a typed text means in place of `old`: a string stays a string; a number is read in the
// locale or with a decimal point; anything that is not what the key held goes in as text, so that
// the library's own reading names the key and what it expected.
json typedValue(const json& old, const QString& text) {
  if (old.is_string()) return text.toStdString();
  const QString t = text.trimmed();
  if (old.is_boolean()) {
    if (t.compare("true", Qt::CaseInsensitive) == 0) return true;
    if (t.compare("false", Qt::CaseInsensitive) == 0) return false;
    return t.toStdString();
  }
  bool ok = false;
  if (old.is_number_integer() || old.is_number_unsigned()) {
    const qlonglong n = t.toLongLong(&ok);
    if (ok) return n;
  }
  if (const auto d = parseNumber(t)) return *d;
  if (t == "null") return nullptr;
  return t.toStdString();
}

// The value column's editor reports every keystroke, so the set is checked as it is typed.
class TypingDelegate : public QStyledItemDelegate {
 public:
  TypingDelegate(std::function<void(int, const QString&)> typed, std::function<void()> closed, QObject* parent)
      : QStyledItemDelegate(parent), typed_(std::move(typed)), closed_(std::move(closed)) {}

  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem&, const QModelIndex& index) const override {
    auto* editor = new QLineEdit(parent);
    editor->setObjectName("parameterEditor");
    const int row = index.row();
    connect(editor, &QLineEdit::textEdited, editor, [this, row](const QString& text) { typed_(row, text); });
    return editor;
  }
  void destroyEditor(QWidget* editor, const QModelIndex& index) const override {
    QStyledItemDelegate::destroyEditor(editor, index);
    closed_();  // committed or not, the status shows the set as it now stands
  }

 private:
  std::function<void(int, const QString&)> typed_;
  std::function<void()> closed_;
};

}  // namespace

ParameterSetView::ParameterSetView(BackgroundTask& task, QWidget* parent) : View(task, parent) {
  fileLabel_ = new QLabel(tr("(no parameter set open)"));
  fileLabel_->setObjectName("parameterFile");
  fileLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* open = new QPushButton(tr("Open…"));
  saveButton_ = new QPushButton(tr("Save"));
  saveButton_->setObjectName("parameterSave");
  saveAsButton_ = new QPushButton(tr("Save As…"));
  engine_ = new QComboBox;
  engine_->setObjectName("parameterEngine");
  engine_->addItem(tr("LIGGGHTS"), QStringLiteral("liggghts"));
  engine_->addItem(tr("LAMMPS"), QStringLiteral("lammps"));
  scene_ = new QComboBox;
  scene_->setObjectName("parameterScene");
  scene_->addItem(tr("drum"), QStringLiteral("drum"));
  scene_->addItem(tr("shear cell"), QStringLiteral("shear"));
  exportButton_ = new QPushButton(tr("Export deck…"));
  exportButton_->setObjectName("parameterExport");
  connect(open, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a parameter set"), QFileInfo(path_).path(), fileFilter());
    if (!path.isEmpty()) openFiles({path});
  });
  connect(saveButton_, &QPushButton::clicked, this, &ParameterSetView::save);
  connect(saveAsButton_, &QPushButton::clicked, this, &ParameterSetView::saveAs);
  connect(exportButton_, &QPushButton::clicked, this, &ParameterSetView::exportClicked);

  auto* bar = new QHBoxLayout;
  bar->addWidget(fileLabel_, 1);
  bar->addWidget(open);
  bar->addWidget(saveButton_);
  bar->addWidget(saveAsButton_);
  bar->addSpacing(16);
  bar->addWidget(engine_);
  bar->addWidget(scene_);
  bar->addWidget(exportButton_);

  table_ = new QTableWidget;
  table_->setObjectName("parameterTable");
  table_->setColumnCount(2);
  table_->setHorizontalHeaderLabels({tr("Parameter"), tr("Value (with its unit)")});
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->setVisible(false);
  table_->setAlternatingRowColors(true);
  table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                          QAbstractItemView::AnyKeyPressed);
  table_->setItemDelegateForColumn(
      1, new TypingDelegate([this](int row, const QString& text) { checkWhileTyping(row, text); },
                            [this] {
                              check(document_);
                              showStatus();
                            },
                            table_));
  addEmptyHint(table_, tr("<b>No parameter set open.</b><br>Open one with <i>Open…</i> above or File ▸ Open…, or drop "
                          "a .json file here (data/params holds the paper's sets; <tt>powdertwin params new</tt> and "
                          "<tt>params from-shear</tt> write new ones). Every value can then be edited here."));
  connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (!filling_ && item->column() == 1) rowEdited(item->row());
  });

  status_ = new QLabel;
  status_->setObjectName("parameterStatus");
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(bar);
  layout->addWidget(table_, 1);
  layout->addWidget(status_);
  showStatus();
}

QString ParameterSetView::fileFilter() const { return tr("Parameter sets (*.json)"); }

bool ParameterSetView::accepts(const QFileInfo& file) const {
  // A diagnosis' or a calibration's result is JSON too, and goes to its own view.
  return file.suffix().compare("json", Qt::CaseInsensitive) == 0 && file.fileName() != QLatin1String("diagnosis.json") &&
         file.fileName() != QLatin1String("calibration.json");
}

void ParameterSetView::openFiles(const QStringList& paths) {
  if (paths.isEmpty()) return;
  const QString path = paths.back();  // one set at a time: the last one named
  try {
    const std::string file = path.toStdString();
    json document = parseJsonText(text::readFileBytes(file), file);
    // A set that reads is shown whole, every value with its unit (what `params check --json`
    // prints); one that does not is shown as its file holds it, to be mended here.
    try {
      document = params::toJson(params::parameterSetFromJson(document, file));
    } catch (const InputError&) {
    }
    load(path, document, false);
    emit fileOpened(path);
  } catch (...) {
    showError(this, describeError(std::current_exception(), tr("Opening a parameter set")));
  }
}

QStringList ParameterSetView::openFilesList() const { return path_.isEmpty() ? QStringList{} : QStringList{path_}; }

void ParameterSetView::load(const QString& path, const json& document, bool modified) {
  path_ = path;
  document_ = document;
  modified_ = modified;
  fillTable();
  check(document_);
  showStatus();
  emit contentChanged();
}

void ParameterSetView::fillTable() {
  std::vector<std::pair<json::json_pointer, std::string>> leaves;
  collectLeaves(document_, json::json_pointer{}, "", leaves);
  filling_ = true;
  table_->setRowCount(static_cast<int>(leaves.size()));
  leaves_.clear();
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    const int row = static_cast<int>(i);
    auto* name = new QTableWidgetItem(QString::fromStdString(leaves[i].second));
    name->setFlags(name->flags() & ~Qt::ItemIsEditable);
    const json& v = document_.at(leaves[i].first);
    auto* value = new QTableWidgetItem(shownValue(v));
    // The format and its version name the file's kind: not a value of the model.
    if (leaves[i].second == "format" || leaves[i].second == "version") value->setFlags(value->flags() & ~Qt::ItemIsEditable);
    table_->setItem(row, 0, name);
    table_->setItem(row, 1, value);
    leaves_.push_back(leaves[i].first);
  }
  filling_ = false;
}

json ParameterSetView::withValue(int row, const QString& text) const {
  json document = document_;
  const auto& at = leaves_.at(static_cast<std::size_t>(row));
  document[at] = typedValue(document_.at(at), text);
  return document;
}

void ParameterSetView::check(const json& document) {
  warnings_.clear();
  try {
    set_ = params::parameterSetFromJson(document, path_.isEmpty() ? "parameter set" : path_.toStdString(), &warnings_);
    problem_.clear();
  } catch (const InputError& e) {
    set_.reset();
    problem_ = QString::fromStdString(e.problem());  // the key and what was wrong; the file is on the label
  } catch (const std::exception& e) {
    set_.reset();
    problem_ = QString::fromStdString(e.what());
  }
}

void ParameterSetView::checkWhileTyping(int row, const QString& text) {
  if (row < 0 || row >= static_cast<int>(leaves_.size())) return;
  check(withValue(row, text));
  showStatus();
}

void ParameterSetView::rowEdited(int row) {
  document_ = withValue(row, table_->item(row, 1)->text());
  modified_ = true;
  check(document_);
  showStatus();
  emit contentChanged();
}

QString ParameterSetView::value(const QString& path) const {
  for (int row = 0; row < table_->rowCount(); ++row)
    if (table_->item(row, 0)->text() == path) return table_->item(row, 1)->text();
  return {};
}

bool ParameterSetView::setValue(const QString& path, const QString& text) {
  for (int row = 0; row < table_->rowCount(); ++row)
    if (table_->item(row, 0)->text() == path) {
      table_->item(row, 1)->setText(text);  // itemChanged: the edit is taken and checked
      return true;
    }
  return false;
}

void ParameterSetView::showStatus() {
  const bool valid = set_.has_value();
  saveButton_->setEnabled(valid && !path_.isEmpty() && modified_);
  saveAsButton_->setEnabled(valid);
  exportButton_->setEnabled(valid);
  fileLabel_->setText(path_.isEmpty() ? tr("(no parameter set open)")
                                      : QFileInfo(path_).fileName() + (modified_ ? tr(" (edited, not saved)") : QString()));
  fileLabel_->setToolTip(path_);
  if (path_.isEmpty() && document_.is_null()) {
    status_->setText(tr("Open a parameter set (File ▸ Open, or a .json file dropped here). Every value can be "
                        "edited in the table; the set is checked as you type."));
    status_->setStyleSheet({});
    return;
  }
  if (!valid) {
    status_->setText(tr("Not a valid parameter set: %1").arg(problem_.toHtmlEscaped()));
    status_->setStyleSheet(QStringLiteral("color: #b00020;"));
    return;
  }
  QString text = tr("Valid parameter set “%1”.").arg(QString::fromStdString(set_->name).toHtmlEscaped());
  for (const auto& w : warnings_) text += "<br>" + tr("Warning: %1").arg(QString::fromStdString(w).toHtmlEscaped());
  status_->setText(text);
  status_->setStyleSheet(warnings_.empty() ? QStringLiteral("color: #1b5e20;") : QStringLiteral("color: #8a5a00;"));
}

bool ParameterSetView::saveTo(const QString& path) {
  try {
    if (!set_) throw InputError(path.toStdString(), "not saved: the set is not valid: " + problem_.toStdString());
    params::writeParameterSet(path.toStdString(), *set_);  // atomic: a temporary file renamed
    load(path, params::toJson(*set_), false);
    emit fileOpened(path);
    return true;
  } catch (...) {
    showError(this, describeError(std::current_exception(), tr("Saving the parameter set")));
    return false;
  }
}

void ParameterSetView::save() {
  if (!path_.isEmpty()) saveTo(path_);
}

void ParameterSetView::saveAs() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save the parameter set"), path_, fileFilter());
  if (!path.isEmpty()) saveTo(path);
}

std::optional<std::vector<std::string>> ParameterSetView::exportDeck(const QString& engine, const QString& scene,
                                                                     const QString& folder) {
  try {
    if (!set_) throw InputError(path_.toStdString(), "no deck written: the set is not valid: " + problem_.toStdString());
    const exchange::Engine e = exchange::parseEngine(engine.toStdString());
    exchange::ExportedDeck d;
    // The set's own scene section, as `powdertwin export ENGINE SET --scene drum|shear -o DIR`
    // writes it without further flags.
    if (scene == "shear") {
      const twin::ShearCellSetup s = twin::shearCellSetup(*set_);
      d = exchange::exportShearCellDeck(e, *set_, s, folder.toStdString());
      exchange::writeExportRecord(d, twin::withShearCellSetup(*set_, s), "shear");
    } else {
      const twin::DrumConditions c = twin::drumConditions(*set_, twin::DrumConditions{.spinUp = 0.0, .record = 1.0});
      d = exchange::exportDrumDeck(e, *set_, c, folder.toStdString());
      exchange::writeExportRecord(d, twin::withDrumConditions(*set_, c), "drum");
    }
    QString text = tr("Wrote %1 (%2 particles, %3 steps). Run it from inside its folder: %4 -in %5")
                       .arg(QString::fromStdString((d.folder / d.deck).string()))
                       .arg(d.particles)
                       .arg(d.steps)
                       .arg(e == exchange::Engine::Liggghts ? "liggghts" : "lmp", QString::fromStdString(d.deck));
    for (const auto& c : d.caveats) text += "<br>" + tr("Caveat: %1").arg(QString::fromStdString(c).toHtmlEscaped());
    status_->setText(text);
    status_->setStyleSheet({});
    return d.caveats;
  } catch (...) {
    showError(this, describeError(std::current_exception(), tr("Exporting the deck")));
    return std::nullopt;
  }
}

void ParameterSetView::exportClicked() {
  const QString folder =
      QFileDialog::getExistingDirectory(this, tr("Folder for the %1 deck").arg(engine_->currentText()), QFileInfo(path_).path());
  if (!folder.isEmpty()) exportDeck(engine_->currentData().toString(), scene_->currentData().toString(), folder);
}

QJsonObject ParameterSetView::saveState() const {
  QJsonObject state;
  if (!path_.isEmpty()) state["files"] = QJsonArray{path_};
  // The set as edited, saved or not: the project reopens it exactly.
  if (!document_.is_null())
    state["set"] = QJsonDocument::fromJson(QByteArray::fromStdString(document_.dump())).object();
  state["modified"] = modified_;
  state["valid"] = set_.has_value();
  return state;
}

void ParameterSetView::restoreState(const QJsonObject& state) {
  const QJsonArray files = state.value("files").toArray();
  const QString path = files.isEmpty() ? QString() : files.first().toString();
  if (state.contains("set")) {
    const QByteArray bytes = QJsonDocument(state.value("set").toObject()).toJson(QJsonDocument::Compact);
    load(path, json::parse(bytes.toStdString()), state.value("modified").toBool());
  } else if (!path.isEmpty()) {
    openFiles({path});
  }
}

void ParameterSetView::clear() {
  path_.clear();
  document_ = json();
  set_.reset();
  problem_.clear();
  modified_ = false;
  leaves_.clear();
  table_->setRowCount(0);
  showStatus();
}

QList<NamedTable> ParameterSetView::tables() const { return {{QStringLiteral("parameters"), table_->model()}}; }

}  // namespace powdertwin::gui
