// SPDX-License-Identifier: Apache-2.0
#include "gui/app/CalibrationForm.h"

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QLocale>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <exception>
#include <memory>
#include <stdexcept>

#include "gui/app/DrumRecording.h"
#include "gui/app/ErrorDialog.h"
#include "gui/app/InstrumentBox.h"
#include "gui/app/QtJson.h"
#include "gui/app/Quantity.h"
#include "gui/app/ResultTable.h"
#include "libanalysis/calibration/CalibrationConfig.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/common/JsonFields.h"
#include "libanalysis/drum/RecordingName.h"
#include "libanalysis/params/ParameterNames.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libanalysis/twin/DrumTwin.h"
#include "libdem/io/AtomicFile.h"

namespace powdertwin::gui {
namespace {

using nlohmann::json;

constexpr const char* kConfigName = "config.json";
constexpr const char* kStartName = "start.json";

// A single picture (a time-averaged photograph) is listed under "photographs", else under "videos".
bool isPicture(const QString& file) { return isDrumPicture(QFileInfo(file)); }

QString shortest(double v) { return QLocale().toString(v, 'g', QLocale::FloatingPointShortest); }

// A bound or an rpm as typed: its number, or the text itself so the library names the key.
json typedNumber(const QString& text) {
  if (const auto v = parseNumber(text)) return *v;
  return text.trimmed().toStdString();
}

QTableWidget* formTable(const QString& name, const QStringList& headers) {
  auto* t = new QTableWidget;
  t->setObjectName(name);
  t->setColumnCount(static_cast<int>(headers.size()));
  t->setHorizontalHeaderLabels(headers);
  t->verticalHeader()->setVisible(false);
  t->setSelectionBehavior(QAbstractItemView::SelectRows);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);  // values are typed into their own line edits
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  t->horizontalHeader()->setStretchLastSection(true);
  return t;
}

// Paths in the project go into "files" arrays (the project stores those relative to itself and
// reports the ones gone); "folders" are mapped alike but may not exist yet (a result folder).
QJsonObject fileList(const QStringList& files) { return QJsonObject{{"files", QJsonArray::fromStringList(files)}}; }
QStringList filesOf(const QJsonValue& v) {
  QStringList out;
  for (const auto& f : v.toObject().value("files").toArray()) out << f.toString();
  return out;
}

}  // namespace

CalibrationForm::CalibrationForm(QWidget* parent) : QWidget(parent) {
  // Measurements.
  instrument_ = new InstrumentBox(tr("none: the start set's drum"));
  instrument_->setObjectName("calibrationInstrument");
  instrument_->setToolTip(tr("The drum the videos or photographs were made in (the config's \"instrument\"): its "
                             "drum, camera and image comparison for every drum simulation"));
  connect(instrument_, &QComboBox::currentIndexChanged, this, [this] { check(); });
  videos_ = formTable("calibrationVideos", {tr("Drum video or photograph"), tr("Speed [rpm]"), tr("Kind")});
  videos_->setMaximumHeight(120);
  auto* addVideos = new QPushButton(tr("Add videos or photographs…"));
  addVideos->setObjectName("calibrationAddVideos");
  connect(addVideos, &QPushButton::clicked, this, [this] {
    this->addVideos(QFileDialog::getOpenFileNames(this,
                                                  tr("Drum videos and photographs (their rpm from a '<N>rpm' name)"),
                                                  QString(), drumRecordingFilter() + tr(";;All files (*)")));
  });
  auto* removeVideo = new QPushButton(tr("Remove"));
  removeVideo->setObjectName("calibrationRemoveVideo");
  connect(removeVideo, &QPushButton::clicked, this, [this] {
    if (videos_->currentRow() >= 0) videos_->removeRow(videos_->currentRow());
    check();
  });
  exports_ = new QListWidget;
  exports_->setObjectName("calibrationExports");
  exports_->setMaximumHeight(60);
  auto* addExports = new QPushButton(tr("Add shear exports…"));
  addExports->setObjectName("calibrationAddExports");
  connect(addExports, &QPushButton::clicked, this, [this] {
    this->addExports(QFileDialog::getOpenFileNames(this, tr("Ring shear exports"), QString(),
                                                   tr("Shear-test exports (*.txt *.csv *.tsv *.dat);;All files (*)")));
  });
  auto* removeExport = new QPushButton(tr("Remove"));
  connect(removeExport, &QPushButton::clicked, this, [this] {
    delete exports_->takeItem(exports_->currentRow());
    check();
  });
  auto* measurements = new QGroupBox(tr("Measurements"));
  auto* mLayout = new QVBoxLayout(measurements);
  auto* instrumentRow = new QHBoxLayout;
  instrumentRow->addWidget(new QLabel(tr("Drum instrument")));
  instrumentRow->addWidget(instrument_, 1);
  mLayout->addLayout(instrumentRow);
  mLayout->addWidget(videos_);
  auto* videoButtons = new QHBoxLayout;
  videoButtons->addWidget(addVideos);
  videoButtons->addWidget(removeVideo);
  videoButtons->addStretch(1);
  mLayout->addLayout(videoButtons);
  mLayout->addWidget(exports_);
  auto* exportButtons = new QHBoxLayout;
  exportButtons->addWidget(addExports);
  exportButtons->addWidget(removeExport);
  exportButtons->addStretch(1);
  mLayout->addLayout(exportButtons);

  // The start.
  start_ = new QLineEdit;
  start_->setObjectName("calibrationStart");
  start_->setPlaceholderText(tr("the plain model"));
  connect(start_, &QLineEdit::textEdited, this, [this] {
    startSet_.reset();  // a path typed replaces a set taken from the Parameters tab
    startNote_->clear();
    check();
  });
  auto* chooseStart = new QPushButton(tr("File…"));
  connect(chooseStart, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Starting parameter set"), QString(), tr("Parameter sets (*.json)"));
    if (!path.isEmpty()) setStartFile(path);
  });
  auto* fromTab = new QPushButton(tr("Parameters tab's set"));
  fromTab->setObjectName("calibrationStartFromParameters");
  connect(fromTab, &QPushButton::clicked, this, [this] { takeStartSetFromSource(); });
  startNote_ = new QLabel;
  startNote_->setObjectName("calibrationStartNote");
  auto* startButtons = new QHBoxLayout;
  startButtons->addWidget(chooseStart);
  startButtons->addWidget(fromTab);
  startButtons->addStretch(1);

  // Free parameters.
  free_ = formTable("calibrationFree", {tr("Parameter"), tr("Lower"), tr("Upper"), tr("Physical range")});
  free_->setMaximumHeight(130);
  // Room for the bounds beside a long name; the range text takes what is left.
  free_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  free_->horizontalHeader()->setStretchLastSection(true);
  free_->setColumnWidth(0, 190);
  free_->setColumnWidth(1, 70);
  free_->setColumnWidth(2, 70);
  auto* addFree = new QPushButton(tr("Add parameter"));
  addFree->setObjectName("calibrationAddFree");
  connect(addFree, &QPushButton::clicked, this, [this] { addFreeParameter({}); });
  auto* removeFree = new QPushButton(tr("Remove"));
  removeFree->setObjectName("calibrationRemoveFree");
  connect(removeFree, &QPushButton::clicked, this, [this] {
    if (free_->currentRow() >= 0) free_->removeRow(free_->currentRow());
    check();
  });
  auto* freeBox = new QGroupBox(tr("Free parameters and their bounds"));
  auto* fLayout = new QVBoxLayout(freeBox);
  fLayout->addWidget(free_);
  auto* freeButtons = new QHBoxLayout;
  freeButtons->addWidget(addFree);
  freeButtons->addWidget(removeFree);
  freeButtons->addStretch(1);
  fLayout->addLayout(freeButtons);

  // The run.
  budget_ = new QSpinBox;
  budget_->setObjectName("calibrationBudget");
  budget_->setRange(1, 10000);  // what the config reader accepts
  parallel_ = new QSpinBox;
  parallel_->setObjectName("calibrationParallel");
  parallel_->setRange(0, 1024);
  parallel_->setSpecialValueText(tr("one per core"));
  spinUp_ = new QDoubleSpinBox;
  spinUp_->setObjectName("calibrationSpinUp");
  spinUp_->setRange(0.0, 3600.0);
  spinUp_->setDecimals(3);
  spinUp_->setSingleStep(0.1);
  spinUp_->setSuffix(" s");
  record_ = new QDoubleSpinBox;
  record_->setObjectName("calibrationRecord");
  record_->setRange(0.001, 3600.0);
  record_->setDecimals(3);
  record_->setSingleStep(0.1);
  record_->setSuffix(" s");
  for (QSpinBox* s : {budget_, parallel_}) connect(s, &QSpinBox::valueChanged, this, [this] { check(); });
  for (QDoubleSpinBox* s : {spinUp_, record_}) connect(s, &QDoubleSpinBox::valueChanged, this, [this] { check(); });
  out_ = new QLineEdit;
  out_->setObjectName("calibrationOut");
  out_->setPlaceholderText(tr("folder for config.json and the result"));
  connect(out_, &QLineEdit::textEdited, this, [this] { check(); });
  auto* chooseOut = new QPushButton(tr("Folder…"));
  connect(chooseOut, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Folder for the result (a run stopped there continues)"),
                                                          out_->text());
    if (!dir.isEmpty()) setOutFolder(dir);
  });
  auto* outRow = new QHBoxLayout;
  outRow->addWidget(out_, 1);
  outRow->addWidget(chooseOut);
  startNote_->setWordWrap(true);
  auto* runBox = new QGroupBox(tr("Start and run"));
  auto* runForm = new QFormLayout(runBox);
  runForm->addRow(tr("Start set"), start_);
  runForm->addRow(QString(), startButtons);
  runForm->addRow(QString(), startNote_);
  runForm->addRow(tr("Budget [simulations]"), budget_);
  runForm->addRow(tr("Simulations at once"), parallel_);
  runForm->addRow(tr("Drum spin-up"), spinUp_);
  runForm->addRow(tr("Drum recorded"), record_);
  runForm->addRow(tr("Result folder"), outRow);

  status_ = new QLabel;
  status_->setObjectName("calibrationFormStatus");
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* openConfig = new QPushButton(tr("Open config…"));
  openConfig->setObjectName("calibrationOpenConfig");
  connect(openConfig, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a calibration config"), QString(),
                                                      tr("Calibration configs (*.json)"));
    if (path.isEmpty()) return;
    try {
      loadConfig(path);
    } catch (...) {
      showError(this, describeError(std::current_exception(), tr("Opening a calibration config")));
    }
  });
  run_ = new QPushButton(tr("Run"));
  run_->setObjectName("calibrationFormRun");
  connect(run_, &QPushButton::clicked, this, [this] {
    try {
      const QString config = writeConfig();
      emit runRequested(config, out_->text());
    } catch (...) {
      showError(this, describeError(std::current_exception(), tr("Writing the calibration config")));
    }
  });
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(openConfig);
  buttons->addStretch(1);
  buttons->addWidget(run_);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(measurements);
  layout->addWidget(freeBox);
  layout->addWidget(runBox);
  layout->addWidget(status_);
  layout->addLayout(buttons);
  layout->addStretch(1);
  clear();
}

void CalibrationForm::clear() {
  filling_ = true;
  instrument_->setName({});
  videos_->setRowCount(0);
  exports_->clear();
  free_->setRowCount(0);
  start_->clear();
  startNote_->clear();
  startSet_.reset();
  extra_ = json::object();
  budget_->setValue(40);  // the config's defaults
  parallel_->setValue(0);
  out_->clear();
  filling_ = false;
  takeStartDefaults();
  check();
}

void CalibrationForm::addVideo(const QString& file, const QString& rpm) {
  const int row = videos_->rowCount();
  videos_->insertRow(row);
  QTableWidgetItem* name = textItem(QFileInfo(file).fileName());
  name->setData(Qt::UserRole, QFileInfo(file).absoluteFilePath());
  name->setToolTip(QDir::toNativeSeparators(QFileInfo(file).absoluteFilePath()));
  videos_->setItem(row, 0, name);
  auto* edit = new QLineEdit(rpm);
  edit->setObjectName("videoRpm");
  edit->setPlaceholderText(tr("rpm?"));
  connect(edit, &QLineEdit::textChanged, this, [this] { check(); });
  videos_->setCellWidget(row, 1, edit);
  videos_->setItem(row, 2, textItem(isPicture(file) ? tr("photograph") : tr("video")));
}

void CalibrationForm::addVideos(const QStringList& files) {
  for (const QString& f : files) {
    const auto rpm = drum::rpmFromFileName(f.toStdString());
    addVideo(f, rpm ? shortest(*rpm) : QString());
  }
  check();
}

void CalibrationForm::addExports(const QStringList& files) {
  for (const QString& f : files) {
    auto* item = new QListWidgetItem(QFileInfo(f).fileName());
    item->setData(Qt::UserRole, QFileInfo(f).absoluteFilePath());
    item->setToolTip(QDir::toNativeSeparators(QFileInfo(f).absoluteFilePath()));
    exports_->addItem(item);
  }
  check();
}

void CalibrationForm::setStartFile(const QString& path) {
  startSet_.reset();
  startNote_->clear();
  start_->setText(path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath());
  takeStartDefaults();
  check();
}

bool CalibrationForm::takeStartSetFromSource() {
  const std::optional<params::ParameterSet> set = startSource_ ? startSource_() : std::nullopt;
  if (!set) {
    startNote_->setText(tr("The Parameters tab holds no valid parameter set to start from."));
    return false;
  }
  useStartSet(*set);
  takeStartDefaults();
  check();
  return true;
}

void CalibrationForm::useStartSet(const params::ParameterSet& set) {
  startSet_ = set;
  // The checks read the start as a file, like every config's.
  params::writeParameterSet(QDir(scratch_.path()).filePath(kStartName).toStdString(), set);
  start_->clear();
  startNote_->setText(tr("The Parameters tab's set “%1”, as it was when taken (written as %2 into the result folder)")
                          .arg(QString::fromStdString(set.name), kStartName));
}

QString CalibrationForm::startPath() const {
  if (startSet_) return QDir(scratch_.path()).filePath(kStartName);
  return start_->text().trimmed();
}

// The runs' lengths the start set gives (its drum section), or the library's defaults.
void CalibrationForm::takeStartDefaults() {
  twin::DrumConditions d;
  try {
    const QString start = startPath();
    d = twin::drumConditions(start.isEmpty() ? params::plainModel() : params::readParameterSet(start.toStdString()));
  } catch (const std::exception&) {
    // A start that does not read: the check says why; the lengths stay the defaults.
  }
  filling_ = true;
  spinUp_->setValue(d.spinUp);
  record_->setValue(d.record);
  filling_ = false;
}

void CalibrationForm::addFreeRow(const QString& name, const QString& lower, const QString& upper) {
  const int row = free_->rowCount();
  free_->insertRow(row);
  auto* names = new QComboBox;
  names->setObjectName("freeName");
  for (const params::ParameterInfo& info : params::parameterCatalogue()) {
    names->addItem(QString::fromLatin1(info.name));
    names->setItemData(names->count() - 1, QString::fromLatin1(info.meaning), Qt::ToolTipRole);
  }
  if (!name.isEmpty()) names->setCurrentText(name);
  auto* lo = new QLineEdit(lower);
  lo->setObjectName("freeLower");
  auto* hi = new QLineEdit(upper);
  hi->setObjectName("freeUpper");
  free_->setCellWidget(row, 0, names);
  free_->setCellWidget(row, 1, lo);
  free_->setCellWidget(row, 2, hi);
  free_->setItem(row, 3, textItem(QString()));
  const auto describe = [this, names, row] {
    if (const params::ParameterInfo* info = params::findParameter(names->currentText().toStdString()))
      if (QTableWidgetItem* item = free_->item(row, 3))
        item->setText(tr("%1 … %2 %3 (%4)")
                          .arg(shortest(info->lower), shortest(info->upper), QString::fromLatin1(info->unit),
                               QString::fromLatin1(info->meaning)));
  };
  describe();
  // Bounds left at the old name's whole range follow the new name's range.
  auto previous = std::make_shared<QString>(names->currentText());
  connect(names, &QComboBox::currentTextChanged, this, [this, describe, previous, lo, hi](const QString& now) {
    const params::ParameterInfo* was = params::findParameter(previous->toStdString());
    const params::ParameterInfo* is = params::findParameter(now.toStdString());
    if (was && is && parseNumber(lo->text()) == was->lower && parseNumber(hi->text()) == was->upper) {
      const bool wasFilling = filling_;
      filling_ = true;
      lo->setText(shortest(is->lower));
      hi->setText(shortest(is->upper));
      filling_ = wasFilling;
    }
    *previous = now;
    describe();
    check();
  });
  for (QLineEdit* e : {lo, hi}) connect(e, &QLineEdit::textChanged, this, [this] { check(); });
}

void CalibrationForm::addFreeParameter(const QString& name) {
  const auto& catalogue = params::parameterCatalogue();
  const params::ParameterInfo* info = params::findParameter(name.toStdString());
  if (!info) info = &catalogue.front();
  addFreeRow(QString::fromLatin1(info->name), shortest(info->lower), shortest(info->upper));
  check();
}

void CalibrationForm::setOutFolder(const QString& folder) {
  out_->setText(folder.isEmpty() ? QString() : QDir::cleanPath(QFileInfo(folder).absoluteFilePath()));
  check();
}

QString CalibrationForm::configPath() const {
  const QString out = out_->text().trimmed();
  return out.isEmpty() ? tr("calibration form") : QDir(out).filePath(kConfigName);
}

json CalibrationForm::configJson() const {
  json j = extra_;
  const QString start = startPath();
  if (start.isEmpty()) j.erase("start");
  else j["start"] = start.toStdString();
  if (const QString instrument = instrument_->name(); instrument.isEmpty()) j.erase("instrument");
  else j["instrument"] = instrument.toStdString();
  json videos = json::array(), photographs = json::array();
  for (int r = 0; r < videos_->rowCount(); ++r) {
    const QString file = videos_->item(r, 0)->data(Qt::UserRole).toString();
    json v{{"file", file.toStdString()}};
    const QString rpm = qobject_cast<QLineEdit*>(videos_->cellWidget(r, 1))->text();
    if (!rpm.trimmed().isEmpty()) v["rpm"] = typedNumber(rpm);  // none: the library asks for it
    (isPicture(file) ? photographs : videos).push_back(v);
  }
  if (videos.empty() && photographs.empty()) {
    j.erase("drum");
  } else {
    if (!j.contains("drum") || !j["drum"].is_object()) j["drum"] = json::object();
    json& drum = j["drum"];
    drum.erase("videos");
    drum.erase("photographs");
    if (!videos.empty()) drum["videos"] = videos;
    if (!photographs.empty()) drum["photographs"] = photographs;
    drum["spin_up_s"] = spinUp_->value();
    drum["record_s"] = record_->value();
  }
  json exports = json::array();
  for (int r = 0; r < exports_->count(); ++r) exports.push_back(exports_->item(r)->data(Qt::UserRole).toString().toStdString());
  if (exports.empty()) {
    j.erase("shear");
  } else {
    if (!j.contains("shear") || !j["shear"].is_object()) j["shear"] = json::object();
    j["shear"]["exports"] = exports;
  }
  json free = json::object();
  for (int r = 0; r < free_->rowCount(); ++r) {
    const std::string name = qobject_cast<QComboBox*>(free_->cellWidget(r, 0))->currentText().toStdString();
    free[name] = json::array({typedNumber(qobject_cast<QLineEdit*>(free_->cellWidget(r, 1))->text()),
                              typedNumber(qobject_cast<QLineEdit*>(free_->cellWidget(r, 2))->text())});
  }
  j["free"] = free;
  j["budget"] = budget_->value();
  if (parallel_->value() > 0) j["parallel"] = parallel_->value();
  else j.erase("parallel");
  return j;
}

void CalibrationForm::check() {
  if (filling_) return;
  // Each row on its own first, marked where it is wrong, in the words of the config reader.
  QStringList rows, names;
  for (int r = 0; r < free_->rowCount(); ++r) {
    const QString name = qobject_cast<QComboBox*>(free_->cellWidget(r, 0))->currentText();
    auto* lo = qobject_cast<QLineEdit*>(free_->cellWidget(r, 1));
    auto* hi = qobject_cast<QLineEdit*>(free_->cellWidget(r, 2));
    const auto lower = parseNumber(lo->text()), upper = parseNumber(hi->text());
    QString problem;
    if (names.contains(name)) problem = tr("'free.%1': named twice").arg(name);
    else if (!lower || !upper) problem = tr("'free.%1': expected bounds [low, high]").arg(name);
    else if (const std::string p = calibration::freeParameterProblem({name.toStdString(), *lower, *upper}); !p.empty())
      problem = QStringLiteral("'free.%1': %2").arg(name, QString::fromStdString(p));
    names << name;
    for (QLineEdit* e : {lo, hi}) {
      e->setStyleSheet(problem.isEmpty() ? QString() : QStringLiteral("background: #f6d0d0"));
      e->setToolTip(problem);
    }
    if (!problem.isEmpty()) rows << problem;
  }
  problem_.clear();
  if (!rows.isEmpty()) {
    problem_ = rows.front();
  } else {
    try {
      calibration::calibrationConfigFromJson(configJson(), configPath().toStdString(), true);
    } catch (const InputError& e) {
      problem_ = QString::fromStdString(e.problem());
    } catch (const std::exception& e) {
      problem_ = QString::fromUtf8(e.what());
    }
  }
  if (problem_.isEmpty() && out_->text().trimmed().isEmpty()) problem_ = tr("choose the folder the result goes to");
  run_->setEnabled(problem_.isEmpty());
  status_->setStyleSheet(problem_.isEmpty() ? QString() : QStringLiteral("color: #a00000"));
  status_->setText(problem_.isEmpty()
                       ? tr("Ready: %n measurement(s)", nullptr, videos_->rowCount() + exports_->count()) +
                             tr(", %n free parameter(s); Run writes %1 and calibrates there.", nullptr, free_->rowCount())
                                 .arg(QDir::toNativeSeparators(configPath()))
                       : problem_);
}

QString CalibrationForm::writeConfig() {
  check();
  if (!problem_.isEmpty()) throw std::invalid_argument(problem_.toStdString());
  const QDir out(out_->text().trimmed());
  if (!QDir().mkpath(out.path())) throw std::runtime_error("cannot create the folder " + out.path().toStdString());
  json j = configJson();
  if (startSet_) {
    // The set as taken goes beside the config, so the folder holds everything the run read.
    const QString start = out.filePath(kStartName);
    params::writeParameterSet(start.toStdString(), *startSet_);
    j["start"] = start.toStdString();
  }
  const QString path = out.filePath(kConfigName);
  writeTextAtomically(path.toStdString(), j.dump(2) + "\n");
  return path;
}

void CalibrationForm::loadConfig(const QString& path) {
  const std::string file = QFileInfo(path).absoluteFilePath().toStdString();
  const calibration::CalibrationConfig c = calibration::readCalibrationConfig(file, false);
  json raw = readJsonFile(file);
  filling_ = true;
  clear();
  filling_ = true;
  extra_ = raw;  // scene, cell, weights, fixed, seed, held_out: kept; what the form shows is written anew
  if (raw.contains("instrument")) instrument_->setName(QString::fromStdString(raw["instrument"].get<std::string>()));
  // Held-out measurements are kept as they were, their files made absolute as the form's are (a
  // config written into the result folder reads them from there).
  if (!c.heldOut.empty()) {
    json heldOut = json::array();
    for (const auto& v : c.heldOut) heldOut.push_back({{"file", v.file.string()}, {"rpm", v.rpm}});
    extra_["drum"]["held_out"] = heldOut;
  }
  if (c.startFile) start_->setText(QString::fromStdString(c.startFile->string()));
  for (const auto& v : c.videos) addVideo(QString::fromStdString(v.file.string()), shortest(v.rpm));
  for (const auto& e : c.exports) {
    auto* item = new QListWidgetItem(QString::fromStdString(e.filename().string()));
    item->setData(Qt::UserRole, QString::fromStdString(e.string()));
    exports_->addItem(item);
  }
  for (const auto& f : c.free) addFreeRow(QString::fromStdString(f.name), shortest(f.lower), shortest(f.upper));
  budget_->setValue(c.budget);
  parallel_->setValue(c.parallel);
  spinUp_->setValue(c.drum.spinUp);
  record_->setValue(c.drum.record);
  // Where `calibrate` would write it without --out.
  if (out_->text().isEmpty()) out_->setText(QDir(QFileInfo(path).absolutePath()).filePath("calibration"));
  filling_ = false;
  check();
}

QJsonObject CalibrationForm::saveState() const {
  QJsonObject state;
  if (startSet_) state["start_set"] = toQJson(params::toJson(*startSet_));
  else if (!start_->text().trimmed().isEmpty()) state["start"] = fileList({start_->text().trimmed()});
  state["instrument"] = instrument_->name();
  QJsonArray videos;
  for (int r = 0; r < videos_->rowCount(); ++r) {
    QJsonObject v = fileList({videos_->item(r, 0)->data(Qt::UserRole).toString()});
    v["rpm"] = qobject_cast<QLineEdit*>(videos_->cellWidget(r, 1))->text();
    videos.append(v);
  }
  state["videos"] = videos;
  QStringList exports;
  for (int r = 0; r < exports_->count(); ++r) exports << exports_->item(r)->data(Qt::UserRole).toString();
  state["exports"] = fileList(exports);
  QJsonArray free;
  for (int r = 0; r < free_->rowCount(); ++r)
    free.append(QJsonObject{{"name", qobject_cast<QComboBox*>(free_->cellWidget(r, 0))->currentText()},
                            {"lower", qobject_cast<QLineEdit*>(free_->cellWidget(r, 1))->text()},
                            {"upper", qobject_cast<QLineEdit*>(free_->cellWidget(r, 2))->text()}});
  state["free"] = free;
  state["budget"] = budget_->value();
  state["parallel"] = parallel_->value();
  state["spin_up_s"] = spinUp_->value();
  state["record_s"] = record_->value();
  if (!out_->text().trimmed().isEmpty())
    state["out"] = QJsonObject{{"folders", QJsonArray{out_->text().trimmed()}}};
  state["extra"] = toQJson(extra_);
  return state;
}

void CalibrationForm::restoreState(const QJsonObject& state) {
  filling_ = true;
  clear();
  filling_ = true;
  if (state.value("start_set").isObject()) {
    try {
      useStartSet(params::parameterSetFromJson(fromQJson(state.value("start_set").toObject()), "project: calibration start set"));
    } catch (...) {
      showError(this, describeError(std::current_exception(), tr("Reading the calibration's start set of the project")));
    }
  } else if (const QStringList start = filesOf(state.value("start")); !start.isEmpty()) {
    start_->setText(start.front());
  }
  // A project from before the choice: none, the start set's drum.
  instrument_->restoreName(state.value("instrument").toString(), QStringLiteral("calibration.form.instrument"));
  for (const auto& v : state.value("videos").toArray()) {
    const QStringList files = filesOf(v);
    if (!files.isEmpty()) addVideo(files.front(), v.toObject().value("rpm").toString());  // a file gone: reported by the window
  }
  addExports(filesOf(state.value("exports")));
  filling_ = true;
  for (const auto& f : state.value("free").toArray()) {
    const QJsonObject o = f.toObject();
    addFreeRow(o.value("name").toString(), o.value("lower").toString(), o.value("upper").toString());
  }
  budget_->setValue(state.value("budget").toInt(budget_->value()));
  parallel_->setValue(state.value("parallel").toInt(parallel_->value()));
  spinUp_->setValue(state.value("spin_up_s").toDouble(spinUp_->value()));
  record_->setValue(state.value("record_s").toDouble(record_->value()));
  if (const QJsonArray out = state.value("out").toObject().value("folders").toArray(); !out.isEmpty())
    out_->setText(out.first().toString());
  if (state.value("extra").isObject()) extra_ = fromQJson(state.value("extra").toObject());
  filling_ = false;
  check();
}

}  // namespace powdertwin::gui
