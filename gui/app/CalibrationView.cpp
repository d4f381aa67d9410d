// SPDX-License-Identifier: Apache-2.0
#include "gui/app/CalibrationView.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>
#include <exception>
#include <functional>
#include <memory>

#include "gui/app/BackgroundTask.h"
#include "gui/app/CalibrationForm.h"
#include "gui/app/ChartPanel.h"
#include "gui/app/EmptyHint.h"
#include "gui/app/ErrorDialog.h"
#include "gui/app/Quantity.h"
#include "gui/app/ResultFolder.h"
#include "gui/app/ResultTable.h"
#include "gui/charts/CalibrationCharts.h"
#include "libanalysis/calibration/CalibrationRun.h"

namespace powdertwin::gui {
namespace {

using nlohmann::json;

}  // namespace

CalibrationView::CalibrationView(BackgroundTask& task, QWidget* parent) : View(task, parent) {
  fileLabel_ = new QLabel(tr("(no calibration open)"));
  fileLabel_->setObjectName("calibrationFile");
  auto* run = new QPushButton(tr("Run calibration…"));
  run->setObjectName("calibrationRun");
  connect(run, &QPushButton::clicked, this, [this] {
    const auto [config, out] =
        askConfigAndFolder(this, tr("Calibrate to the measurements of a config"), tr("Calibration configs (*.json)"));
    if (!config.isEmpty()) runConfig(config, out);
  });
  auto* open = new QPushButton(tr("Open calibration…"));
  connect(open, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a calibration (calibration.json)"), QString(), fileFilter());
    if (!path.isEmpty()) openFiles({path});
  });
  auto* bar = new QHBoxLayout;
  bar->addWidget(fileLabel_, 1);
  bar->addWidget(run);
  bar->addWidget(open);

  summary_ = new QLabel;
  summary_->setObjectName("calibrationSummary");
  summary_->setWordWrap(true);
  summary_->setTextFormat(Qt::RichText);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  estimates_ = new QTableWidget;
  estimates_->setObjectName("calibrationEstimates");
  estimates_->setColumnCount(6);
  estimates_->setHorizontalHeaderLabels(
      {tr("Parameter"), tr("Start"), tr("Calibrated"), tr("95 % low"), tr("95 % high"), tr("At a bound")});
  trials_ = new QTableWidget;
  trials_->setObjectName("calibrationTrials");
  for (QTableWidget* t : {estimates_, trials_}) {
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    t->setAlternatingRowColors(true);
    t->verticalHeader()->setVisible(false);
    t->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    t->horizontalHeader()->setStretchLastSection(true);
  }
  estimates_->setMaximumHeight(150);  // a few parameters: the trials and the plot get the room
  convergence_ = new ChartPanel(QStringLiteral("convergence"));
  addEmptyHint(estimates_, tr("<b>No calibration yet.</b> Fill in the form on the left (drum videos with their speed, "
                              "the free parameters and their bounds) and press <i>Run calibration…</i>, or "
                              "<i>Open calibration…</i> for a folder that <tt>powdertwin calibrate</tt> wrote."));
  addEmptyHint(trials_, tr("Each simulated candidate shows here as the calibration runs."));
  convergence_->setEmptyText(tr("The objective of each trial shows here as the calibration runs."));

  auto* lower = new QSplitter(Qt::Horizontal);
  lower->addWidget(trials_);
  lower->addWidget(convergence_);
  lower->setStretchFactor(0, 1);
  lower->setStretchFactor(1, 1);
  form_ = new CalibrationForm;
  connect(form_, &CalibrationForm::runRequested, this, &CalibrationView::runConfig);
  auto* formScroll = new QScrollArea;
  formScroll->setWidget(form_);
  formScroll->setWidgetResizable(true);
  formScroll->setMinimumWidth(460);
  auto* resultSide = new QWidget;
  auto* resultLayout = new QVBoxLayout(resultSide);
  resultLayout->setContentsMargins(0, 0, 0, 0);
  resultLayout->addLayout(bar);
  resultLayout->addWidget(summary_);
  resultLayout->addWidget(estimates_);
  resultLayout->addWidget(lower, 1);
  auto* sides = new QSplitter(Qt::Horizontal);
  sides->addWidget(formScroll);
  sides->addWidget(resultSide);
  sides->setStretchFactor(0, 0);
  sides->setStretchFactor(1, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(sides);
  clearResult();
}

QString CalibrationView::fileFilter() const { return tr("Calibration results (calibration.json)"); }

bool CalibrationView::accepts(const QFileInfo& file) const { return file.fileName() == QLatin1String("calibration.json"); }

int CalibrationView::trialsShown() const { return trials_->rowCount(); }

void CalibrationView::addTrial(const TrialRow& t) {
  if (trials_->columnCount() != static_cast<int>(t.x.size()) + 5) {
    QStringList headers{tr("Trial")};
    for (const auto& [name, value] : t.x) headers << QString::fromStdString(name);
    headers << tr("Objective") << tr("Wall [s]") << tr("From") << tr("Error");
    trials_->setColumnCount(static_cast<int>(headers.size()));
    trials_->setHorizontalHeaderLabels(headers);
  }
  const int row = trials_->rowCount();
  trials_->insertRow(row);
  int col = 0;
  trials_->setItem(row, col++, quantityItem(t.index + 1, {}, 0));
  for (const auto& [name, value] : t.x) trials_->setItem(row, col++, quantityItem(value, {}, 4));
  trials_->setItem(row, col++, t.failed ? textItem(tr("failed")) : quantityItem(t.objective, {}, 2));
  trials_->setItem(row, col++, quantityItem(t.wallSeconds, {}, 1));
  trials_->setItem(row, col++, textItem(t.source == "history" ? tr("history") : tr("simulated")));
  trials_->setItem(row, col++, textItem(QString::fromStdString(t.error)));
  trials_->scrollToBottom();
  objectives_.push_back(t.failed ? std::nan("") : t.objective);
  redrawConvergence();
}

void CalibrationView::redrawConvergence() {
  const std::vector<double> objectives = objectives_;
  convergence_->setFactory([objectives] { return charts::convergenceChart(objectives); });
}

void CalibrationView::runConfig(const QString& config, const QString& out) {
  clearResult();  // the form keeps what it holds
  summary_->setText(tr("Calibrating to the measurements of %1 …").arg(QFileInfo(config).fileName().toHtmlEscaped()));
  const std::string file = config.toStdString(), folder = out.toStdString();
  task().start(tr("Calibration of %1").arg(QFileInfo(config).fileName()), [this, file, folder](TaskContext& context) {
    calibration::CalibrationRunOptions o;
    o.out = folder;
    o.cancel = context.cancelFlag();
    o.log = [&context](const std::string& line) { context.reportProgress(-1.0, QString::fromStdString(line)); };
    auto names = std::make_shared<std::vector<std::string>>();
    o.onProblem = [names](const calibration::CalibrationProblem& p) {
      for (const auto& f : p.free) names->push_back(f.name);
    };
    o.onTrial = [&context, names, this](const calibration::Trial& t) {
      TrialRow row{t.index, {}, t.objective, t.wallSeconds, t.failed, t.error, t.source};
      for (std::size_t k = 0; k < t.x.size(); ++k)
        row.x.emplace_back(k < names->size() ? (*names)[k] : "x" + std::to_string(k + 1), t.x[k]);
      context.postToUi([this, row] { addTrial(row); });
    };
    calibration::CalibrationRun run = calibration::runCalibrationConfig(file, o);
    if (run.result.cancelled) throw TaskCancelled{};  // the history keeps the trials so far
    const QString path = QString::fromStdString((run.out / "calibration.json").string());
    auto result = std::make_shared<json>(std::move(run.json));
    return std::function<void()>([this, path, result] {
      show(path, std::move(*result));
      emit fileOpened(path);
    });
  });
}

void CalibrationView::openFiles(const QStringList& paths) {
  for (QString path : paths) {
    try {
      json j = readResultFile(path, "calibration.json", "calibrate",
                              {{"uncertainty", json::value_t::object}, {"objective", json::value_t::object},
                               {"trials", json::value_t::array}});
      show(path, std::move(j));
      emit fileOpened(path);
    } catch (...) {
      showError(this, describeError(std::current_exception(), tr("Opening a calibration")));
    }
  }
}

void CalibrationView::show(const QString& path, json r) {
  path_ = path;
  result_ = std::move(r);
  fileLabel_->setText(QDir::toNativeSeparators(path));
  // The form shows the config the result came from, when it is still there and reads.
  if (result_.contains("config") && result_["config"].is_string()) {
    const QString config = QString::fromStdString(result_["config"].get<std::string>());
    try {
      if (QFileInfo::exists(config)) {
        form_->loadConfig(config);
        form_->setOutFolder(QFileInfo(path).absolutePath());
      }
    } catch (const std::exception&) {
      // The result stands without it; the form keeps what it held.
    }
  }
  // The trials as the result lists them, named by their parameters (the live rows were numbered).
  trials_->setRowCount(0);
  trials_->setColumnCount(0);
  objectives_.clear();
  for (const auto& t : result_["trials"]) {
    TrialRow row;
    row.index = t.value("index", 0);
    if (t.contains("parameters") && t["parameters"].is_object())
      for (auto it = t["parameters"].begin(); it != t["parameters"].end(); ++it)
        row.x.emplace_back(it.key(), it->is_number() ? it->get<double>() : std::nan(""));
    row.failed = t.value("failed", false);
    row.objective = numberAt(t, "objective");
    row.wallSeconds = numberAt(t, "wall_seconds");
    row.error = t.value("error", std::string());
    row.source = t.value("source", std::string());
    addTrial(row);
  }
  estimates_->setRowCount(0);
  QStringList values;
  for (auto it = result_["uncertainty"].begin(); it != result_["uncertainty"].end(); ++it) {
    const json& e = *it;
    const int row = estimates_->rowCount();
    estimates_->insertRow(row);
    estimates_->setItem(row, 0, textItem(QString::fromStdString(it.key())));
    // All four to the digits of the interval's half-width, as `powdertwin calibrate` prints them.
    const Precision digits = Precision::uncertainty(0.5 * (numberAt(e, "high") - numberAt(e, "low")));
    estimates_->setItem(row, 1, quantityItem(numberAt(e, "start"), {}, digits));
    estimates_->setItem(row, 2, quantityItem(numberAt(e, "value"), {}, digits));
    estimates_->setItem(row, 3, quantityItem(numberAt(e, "low"), {}, digits));
    estimates_->setItem(row, 4, quantityItem(numberAt(e, "high"), {}, digits));
    estimates_->setItem(row, 5, textItem(e.value("at_bound", false) ? tr("yes: widen the range") : tr("no")));
    values << tr("%1 = %2").arg(QString::fromStdString(it.key()),
                                localInterval(numberAt(e, "value"), numberAt(e, "low"), numberAt(e, "high")));
  }
  const json& objective = result_["objective"];
  QString text = tr("<b>Calibrated</b>: %1").arg(values.join("; ").toHtmlEscaped());
  text += "<br>" + tr("Objective %1 at the start, %2 calibrated, over %3 observations (about one per observation is "
                      "within the measurement noise); %4 simulations")
                       .arg(localFigure(numberAt(objective, "start"), Precision::significant(3)),
                            localFigure(numberAt(objective, "value"), Precision::significant(3)))
                       .arg(static_cast<int>(numberAt(objective, "observations")))
                       .arg(static_cast<int>(numberAt(result_, "simulations")));
  if (result_.contains("warnings") && result_["warnings"].is_array())
    for (const auto& w : result_["warnings"])
      if (w.is_string()) text += "<br>" + tr("Warning: %1").arg(QString::fromStdString(w.get<std::string>()).toHtmlEscaped());
  summary_->setText(text);
  emit contentChanged();
}

QStringList CalibrationView::openFilesList() const { return path_.isEmpty() ? QStringList{} : QStringList{path_}; }

QJsonObject CalibrationView::saveState() const {
  QJsonObject state;
  if (!path_.isEmpty()) state["files"] = QJsonArray{path_};
  if (!result_.is_null()) state["objective"] = numberAt(result_["objective"], "value");
  state["form"] = form_->saveState();
  return state;
}

void CalibrationView::restoreState(const QJsonObject& state) {
  const QJsonArray files = state.value("files").toArray();
  if (!files.isEmpty()) openFiles({files.first().toString()});
  // After the result: the form as it was left, not the config the result names.
  if (state.value("form").isObject()) form_->restoreState(state.value("form").toObject());
}

void CalibrationView::clear() {
  clearResult();
  form_->clear();
}

void CalibrationView::clearResult() {
  path_.clear();
  result_ = json();
  objectives_.clear();
  fileLabel_->setText(tr("(no calibration open)"));
  summary_->setText(tr("Run a calibration from a config (the format of <tt>powdertwin calibrate</tt>, "
                       "docs/calibration.md), or open the folder one wrote."));
  estimates_->setRowCount(0);
  trials_->setRowCount(0);
  trials_->setColumnCount(0);
  convergence_->setFactory({});
}

QList<ChartPanel*> CalibrationView::charts() const { return {convergence_}; }

QList<NamedTable> CalibrationView::tables() const {
  return {{QStringLiteral("estimates"), estimates_->model()}, {QStringLiteral("trials"), trials_->model()}};
}

}  // namespace powdertwin::gui
