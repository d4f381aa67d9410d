// SPDX-License-Identifier: Apache-2.0
#include "gui/app/DiagnosisView.h"

#include <QCheckBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFont>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QLabel>
#include <QPixmap>
#include <QPushButton>
#include <QScrollArea>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <exception>
#include <functional>
#include <memory>
#include <stdexcept>

#include "gui/app/BackgroundTask.h"
#include "gui/app/DiagnosisReport.h"
#include "gui/app/EmptyHint.h"
#include "gui/app/ErrorDialog.h"
#include "gui/app/Quantity.h"
#include "gui/app/ResultFolder.h"
#include "gui/app/ResultTable.h"
#include "libanalysis/diagnosis/DiagnosisRun.h"
#include "libanalysis/diagnosis/EffectLibrary.h"

namespace powdertwin::gui {
namespace {

using nlohmann::json;

QTableWidget* makeTable(const QString& name, const QStringList& headers) {
  auto* t = new QTableWidget;
  t->setObjectName(name);
  t->setColumnCount(static_cast<int>(headers.size()));
  t->setHorizontalHeaderLabels(headers);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setAlternatingRowColors(true);
  t->verticalHeader()->setVisible(false);
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  t->horizontalHeader()->setStretchLastSection(true);
  return t;
}

// "alpha_cg = 190 [179, 201]" for each fitted parameter of a candidate, to the interval's digits.
QString estimatesText(const json& parameters) {
  QStringList parts;
  if (parameters.is_object())
    for (auto it = parameters.begin(); it != parameters.end(); ++it)
      parts << QObject::tr("%1 = %2").arg(QString::fromStdString(it.key()),
                                          localInterval(numberAt(*it, "value"), numberAt(*it, "low"), numberAt(*it, "high")));
  return parts.join("; ");
}

QString warningsText(const json& c) {
  QStringList w;
  if (c.contains("warnings") && c["warnings"].is_array())
    for (const auto& s : c["warnings"])
      if (s.is_string()) w << QString::fromStdString(s.get<std::string>());
  return w.join(" ");
}

}  // namespace

DiagnosisView::DiagnosisView(BackgroundTask& task, QWidget* parent) : View(task, parent) {
  fileLabel_ = new QLabel(tr("(no diagnosis open)"));
  fileLabel_->setObjectName("diagnosisFile");
  auto* open = new QPushButton(tr("Open diagnosis…"));
  connect(open, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a diagnosis (diagnosis.json)"), QFileInfo(path_).path(),
                                                      fileFilter());
    if (!path.isEmpty()) openFiles({path});
  });
  auto* run = new QPushButton(tr("Run diagnosis…"));
  run->setObjectName("diagnosisRun");
  connect(run, &QPushButton::clicked, this, [this] {
    const auto [config, out] = askConfigAndFolder(this, tr("Diagnose the measurements of a config"),
                                                  tr("Calibration and diagnosis configs (*.json)"));
    if (!config.isEmpty()) runConfig(config, out);
  });
  exportReport_ = new QPushButton(tr("Export report…"));
  exportReport_->setObjectName("diagnosisExportReport");
  connect(exportReport_, &QPushButton::clicked, this, [this] {
    const QString start = QFileInfo(path_).absoluteDir().filePath("diagnosis_report.html");
    const QString path = QFileDialog::getSaveFileName(this, tr("Export the diagnosis report"), start, tr("HTML page (*.html)"));
    if (path.isEmpty()) return;
    try {
      exportReport(path);
    } catch (...) {
      showError(this, describeError(std::current_exception(), tr("Exporting the diagnosis report")));
    }
  });
  auto* bar = new QHBoxLayout;
  bar->addWidget(fileLabel_, 1);
  bar->addWidget(new QLabel(tr("Effects to try:")));
  for (const auto& effect : diagnosis::effectLibrary()) {
    auto* box = new QCheckBox(QString::fromStdString(effect.name));
    box->setObjectName(QString::fromStdString("effect_" + effect.name));
    box->setChecked(true);
    effectBoxes_.append(box);
    bar->addWidget(box);
  }
  bar->addWidget(run);
  bar->addWidget(open);
  bar->addWidget(exportReport_);

  verdict_ = new QLabel;
  verdict_->setObjectName("diagnosisVerdict");
  verdict_->setWordWrap(true);
  verdict_->setTextFormat(Qt::RichText);
  verdict_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  perCondition_ = makeTable("diagnosisPerCondition",
                            {tr("Condition"), tr("Speed [rpm]"), tr("Δx before [% R]"), tr("Δy before [% R]"),
                             tr("Δx after [% R]"), tr("Δy after [% R]"), tr("x deviation before [%]"),
                             tr("y deviation before [%]"), tr("x deviation after [%]"), tr("y deviation after [%]"),
                             tr("Angle before [°]"), tr("Angle after [°]")});
  candidates_ = makeTable("diagnosisCandidates", {tr("Effect"), tr("Fitted parameters [interval]"), tr("Objective"),
                                                  tr("Residual removed [%]"), tr("Simulations"), tr("Warnings")});
  residual_ = makeTable("diagnosisResidual", {tr("Condition"), tr("Speed [rpm]"), tr("Feature"), tr("Measured"),
                                              tr("Starting model"), tr("Noise"), tr("z")});
  const QString howTo = tr("<b>No diagnosis open.</b> Press <i>Run diagnosis…</i> with a config of drum videos "
                           "(the format of <tt>powdertwin diagnose</tt>, docs/diagnosis.md), or "
                           "<i>Open diagnosis…</i> for a folder it wrote.");
  addEmptyHint(perCondition_, howTo);
  addEmptyHint(candidates_, howTo);
  addEmptyHint(residual_, howTo);
  overlays_ = new QWidget;
  overlayList_ = new QVBoxLayout(overlays_);
  auto* overlayScroll = new QScrollArea;
  overlayScroll->setWidget(overlays_);
  overlayScroll->setWidgetResizable(true);

  pages_ = new QTabWidget;
  pages_->addTab(perCondition_, tr("Error before and after"));
  pages_->addTab(candidates_, tr("Candidate effects"));
  pages_->addTab(residual_, tr("Residual of the starting model"));
  pages_->addTab(overlayScroll, tr("Overlays"));

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(bar);
  layout->addWidget(verdict_);
  layout->addWidget(pages_, 1);
  clear();
}

QString DiagnosisView::fileFilter() const { return tr("Diagnosis results (diagnosis.json)"); }

bool DiagnosisView::accepts(const QFileInfo& file) const { return file.fileName() == QLatin1String("diagnosis.json"); }

void DiagnosisView::openFiles(const QStringList& paths) {
  for (QString path : paths) {
    try {
      json j = readResultFile(path, "diagnosis.json", "diagnose",
                              {{"effect", json::value_t::string}, {"error_before", json::value_t::number_float},
                               {"error_after", json::value_t::number_float}, {"per_condition", json::value_t::array},
                               {"candidates", json::value_t::array}});
      show(path, std::move(j));
      emit fileOpened(path);
    } catch (...) {
      showError(this, describeError(std::current_exception(), tr("Opening a diagnosis")));
    }
  }
}

void DiagnosisView::setEffects(const QStringList& names) {
  for (QCheckBox* box : effectBoxes_) box->setChecked(names.contains(box->text()));
}

QStringList DiagnosisView::effects() const {
  QStringList names;
  for (QCheckBox* box : effectBoxes_)
    if (box->isChecked()) names << box->text();
  return names;
}

void DiagnosisView::runConfig(const QString& config, const QString& out) {
  diagnosis::DiagnosisRunOptions options;
  options.out = out.toStdString();
  if (effects().size() < effectBoxes_.size())  // all ticked: the whole library, as without --effects
    for (const QString& name : effects()) options.effects.push_back(name.toStdString());
  const std::string file = config.toStdString();
  task().start(tr("Diagnosis of %1").arg(QFileInfo(config).fileName()), [this, file, options](TaskContext& context) {
    diagnosis::DiagnosisRunOptions o = options;
    o.cancel = context.cancelFlag();
    o.log = [&context](const std::string& line) { context.reportProgress(-1.0, QString::fromStdString(line)); };
    diagnosis::DiagnosisRun run = diagnosis::runDiagnosisConfig(file, o);
    if (run.result.cancelled) throw TaskCancelled{};  // the histories keep what was simulated
    const QString path = QString::fromStdString((run.out / "diagnosis.json").string());
    auto result = std::make_shared<nlohmann::json>(std::move(run.json));
    return std::function<void()>([this, path, result] {
      show(path, std::move(*result));
      emit fileOpened(path);
    });
  });
}

QStringList DiagnosisView::openFilesList() const { return path_.isEmpty() ? QStringList{} : QStringList{path_}; }

void DiagnosisView::show(const QString& path, json r) {
  path_ = path;
  result_ = std::move(r);
  fileLabel_->setText(QDir::toNativeSeparators(path));

  const QString effect = QString::fromStdString(result_["effect"].get<std::string>());
  const json& chosen = result_.contains("chosen") ? result_["chosen"] : json();
  const QString partial = result_.contains("best_partial") && result_["best_partial"].is_string()
                              ? QString::fromStdString(result_["best_partial"].get<std::string>())
                              : QString();
  QString head = effect == "none"          ? tr("<b>No missing effect</b>: the recalibrated model explains the measurements "
                                                "within their noise.")
                 : effect == "unexplained" ? tr("<b>Unexplained</b>: no model of the library explains the measurements "
                                                "within their noise (best tried: %1).")
                                                 .arg(partial.toHtmlEscaped())
                                           : tr("<b>Missing effect: %1</b>").arg(effect.toHtmlEscaped());
  if (chosen.is_object() && chosen.contains("parameters")) head += " — " + estimatesText(chosen["parameters"]).toHtmlEscaped();
  head += "<br>" + tr("Error (RMS centroid shift over the conditions, % of the drum radius): %1 → %2")
                       .arg(formatNumber(numberAt(result_, "error_before"), 2), formatNumber(numberAt(result_, "error_after"), 2));
  if (result_.contains("error_heldout") && result_["error_heldout"].is_number())
    head += tr(" (held out: %1)").arg(formatNumber(numberAt(result_, "error_heldout"), 2));
  if (result_.contains("simulations"))
    head += tr(", %1 simulations").arg(result_["simulations"].is_number() ? result_["simulations"].get<int>() : 0);
  if (result_.contains("verdict") && result_["verdict"].is_string())
    head += "<br>" + QString::fromStdString(result_["verdict"].get<std::string>()).toHtmlEscaped();
  verdict_->setText(head);

  perCondition_->setRowCount(0);
  for (const auto& c : result_["per_condition"]) {
    const int row = perCondition_->rowCount();
    perCondition_->insertRow(row);
    perCondition_->setItem(row, 0, textItem(QString::fromStdString(c.value("condition", std::string()))));
    perCondition_->setItem(row, 1, quantityItem(numberAt(c, "rpm"), {}, 0));
    auto pair = [&](const char* group, const char* when, std::size_t i) {
      const json* g = c.contains(group) ? &c[group] : nullptr;
      return g && g->contains(when) && (*g)[when].is_array() && (*g)[when].size() > i && (*g)[when][i].is_number()
                 ? (*g)[when][i].get<double>()
                 : std::nan("");
    };
    int col = 2;
    for (const char* group : {"centroid_shift_percent_r", "centroid_deviation_percent"})
      for (const char* when : {"before", "after"})
        for (std::size_t i = 0; i < 2; ++i) perCondition_->setItem(row, col++, quantityItem(pair(group, when, i), {}, 2));
    const json* angle = c.contains("angle_difference_deg") ? &c["angle_difference_deg"] : nullptr;
    for (const char* when : {"before", "after"})
      perCondition_->setItem(row, col++, quantityItem(angle ? numberAt(*angle, when) : std::nan(""), {}, 2));
  }

  candidates_->setRowCount(0);
  auto addCandidate = [&](const json& c, const QString& label) {
    const int row = candidates_->rowCount();
    candidates_->insertRow(row);
    candidates_->setItem(row, 0, textItem(label));
    candidates_->setItem(row, 1, textItem(estimatesText(c.contains("parameters") ? c["parameters"] : json())));
    candidates_->setItem(row, 2, quantityItem(numberAt(c, "objective"), {}, 1));
    candidates_->setItem(row, 3, quantityItem(100.0 * numberAt(c, "removed"), {}, 1));
    candidates_->setItem(row, 4, quantityItem(numberAt(c, "simulations"), {}, 0));
    candidates_->setItem(row, 5, textItem(warningsText(c)));
    if (c.value("effect", std::string()) == effect.toStdString())
      for (int col = 0; col < candidates_->columnCount(); ++col) {
        QFont f = candidates_->item(row, col)->font();
        f.setBold(true);
        candidates_->item(row, col)->setFont(f);
      }
  };
  if (result_.contains("existing") && result_["existing"].is_object())
    addCandidate(result_["existing"], tr("existing parameters, recalibrated"));
  for (const auto& c : result_["candidates"]) addCandidate(c, QString::fromStdString(c.value("effect", std::string())));

  residual_->setRowCount(0);
  if (result_.contains("residual") && result_["residual"].is_array())
    for (const auto& f : result_["residual"]) {
      const int row = residual_->rowCount();
      residual_->insertRow(row);
      residual_->setItem(row, 0, textItem(QString::fromStdString(f.value("condition", std::string()))));
      residual_->setItem(row, 1, quantityItem(numberAt(f, "rpm"), {}, 0));
      residual_->setItem(row, 2, textItem(QString::fromStdString(f.value("feature", std::string()))));
      residual_->setItem(row, 3, quantityItem(numberAt(f, "measured"), {}, 3));
      residual_->setItem(row, 4, quantityItem(numberAt(f, "simulated"), {}, 3));
      residual_->setItem(row, 5, quantityItem(numberAt(f, "noise"), {}, 3));
      residual_->setItem(row, 6, quantityItem(numberAt(f, "z"), {}, 1));
    }

  // The overlays beside the result or one folder up (the main job writes out/diagnosis/ and draws
  // out/overlay_*.png: experiment light grey, model black).
  while (QLayoutItem* item = overlayList_->takeAt(0)) {
    delete item->widget();
    delete item;
  }
  QDir folder = QFileInfo(path).absoluteDir();
  QFileInfoList images = folder.entryInfoList({"overlay_*.png"}, QDir::Files, QDir::Name);
  if (images.isEmpty() && folder.cdUp()) images = folder.entryInfoList({"overlay_*.png"}, QDir::Files, QDir::Name);
  overlayFiles_.clear();
  for (const QFileInfo& image : images) {
    overlayFiles_ << image.absoluteFilePath();
    auto* caption = new QLabel(image.fileName());
    auto* picture = new QLabel;
    picture->setObjectName("diagnosisOverlay");
    picture->setPixmap(QPixmap(image.absoluteFilePath()).scaledToWidth(480, Qt::SmoothTransformation));
    overlayList_->addWidget(caption);
    overlayList_->addWidget(picture);
  }
  if (images.isEmpty())
    overlayList_->addWidget(new QLabel(tr("No overlays beside this result (tools/run demo draws them as overlay_*.png).")));
  overlayList_->addStretch(1);
  exportReport_->setEnabled(true);
  emit contentChanged();
}

void DiagnosisView::exportReport(const QString& path) const {
  if (result_.is_null()) throw std::invalid_argument("there is no diagnosis to report on: open or run one first");
  DiagnosisReport report;
  report.source = path_;
  report.verdictHtml = verdict_->text();
  const QList<QTableWidget*> tables{perCondition_, candidates_, residual_};
  for (QTableWidget* t : tables) report.tables.append({pages_->tabText(pages_->indexOf(t)), t->model()});
  report.images = overlayFiles_;
  writeDiagnosisReport(path, report);
}

QJsonObject DiagnosisView::saveState() const {
  QJsonObject state;
  if (!path_.isEmpty()) state["files"] = QJsonArray{path_};
  state["effects_tried"] = QJsonArray::fromStringList(effects());
  state["page"] = pages_->currentIndex();
  if (!result_.is_null()) {
    state["effect"] = QString::fromStdString(result_["effect"].get<std::string>());
    state["error_before"] = numberAt(result_, "error_before");
    state["error_after"] = numberAt(result_, "error_after");
  }
  return state;
}

void DiagnosisView::restoreState(const QJsonObject& state) {
  const QJsonArray files = state.value("files").toArray();
  if (!files.isEmpty()) openFiles({files.first().toString()});
  if (state.value("effects_tried").isArray()) {
    QStringList names;
    for (const auto& n : state.value("effects_tried").toArray()) names << n.toString();
    setEffects(names);
  }
  pages_->setCurrentIndex(state.value("page").toInt(0));
}

void DiagnosisView::clear() {
  path_.clear();
  result_ = json();
  fileLabel_->setText(tr("(no diagnosis open)"));
  verdict_->setText(tr("Open the folder a diagnosis wrote (<tt>powdertwin diagnose CONFIG --out DIR</tt>, or "
                       "<tt>tools/run demo</tt>'s out/diagnosis), or its diagnosis.json."));
  perCondition_->setRowCount(0);
  candidates_->setRowCount(0);
  residual_->setRowCount(0);
  overlayFiles_.clear();
  exportReport_->setEnabled(false);
}

QList<NamedTable> DiagnosisView::tables() const {
  return {{QStringLiteral("per_condition"), perCondition_->model()},
          {QStringLiteral("candidates"), candidates_->model()},
          {QStringLiteral("residual"), residual_->model()}};
}

}  // namespace powdertwin::gui
