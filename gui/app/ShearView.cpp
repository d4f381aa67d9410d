// SPDX-License-Identifier: Apache-2.0
#include "gui/app/ShearView.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <cmath>

#include "gui/app/BackgroundTask.h"
#include "gui/app/ChartPanel.h"
#include "gui/app/EmptyHint.h"
#include "gui/app/Quantity.h"
#include "gui/app/ResultTable.h"
#include "gui/charts/ShearCharts.h"
#include "gui/charts/ShearRepeatCharts.h"
#include "libanalysis/shear/ShearExportReader.h"

namespace powdertwin::gui {
namespace {

constexpr double kDeg = 180.0 / M_PI;

// Columns of the results table: header on screen, export header, unit, decimals.
struct Column {
  const char* key;  // the CLI JSON key
  QString header;
  QString unit;
  int decimals;
};

const std::vector<Column>& resultColumns() {
  static const std::vector<Column> columns = {
      {"sigma_pre", "σpre", "kPa", 2},   {"tau_pre", "τpre", "kPa", 3},      {"sigma1", "σ1", "kPa", 2},
      {"sigma2", "σ2", "kPa", 2},        {"sigma_c", "σc", "kPa", 3},        {"ffc", "ffc", "", 2},
      {"ffc_class", "class", "", 0},     {"phi_e_deg", "φe", "°", 2},        {"phi_lin_deg", "φlin", "°", 2},
      {"phi_sf_deg", "φsf", "°", 2},     {"tau_c", "τc", "kPa", 3},          {"sigma_t", "σt", "kPa", 3},
      {"mu_static", "μs", "", 3},        {"mu_dynamic", "μd", "", 3},        {"r_squared", "R² of locus", "", 4},
  };
  return columns;
}

double resultValue(const shear::LocusEvaluation& r, const std::string& key) {
  if (key == "sigma_pre") return r.points.preshear.sigma / 1e3;
  if (key == "tau_pre") return r.points.preshear.tau / 1e3;
  if (key == "sigma1") return r.sigma1 / 1e3;
  if (key == "sigma2") return r.sigma2 / 1e3;
  if (key == "sigma_c") return r.sigmaC / 1e3;
  if (key == "ffc") return r.ffc;
  if (key == "phi_e_deg") return r.phiE * kDeg;
  if (key == "phi_lin_deg") return r.phiLin * kDeg;
  if (key == "phi_sf_deg") return r.phiSf * kDeg;
  if (key == "tau_c") return r.tauC / 1e3;
  if (key == "sigma_t") return r.sigmaT / 1e3;
  if (key == "mu_static") return r.friction.staticMean;
  if (key == "mu_dynamic") return r.friction.dynamicMean;
  if (key == "r_squared") return r.locus.rSquared;
  return std::nan("");
}

QString headerWithUnit(const Column& c) {
  return c.unit.isEmpty() ? c.header : QStringLiteral("%1 [%2]").arg(c.header, c.unit);
}

QString meanStdText(const shear::MeanStd& m, double scale, const QString& unit, int decimals) {
  if (m.count == 0 || !std::isfinite(m.mean)) return QStringLiteral("–");
  QString s = formatNumber(m.mean * scale, decimals);
  if (m.count > 1 && std::isfinite(m.std)) s += QStringLiteral(" ± ") + formatNumber(m.std * scale, decimals);
  if (!unit.isEmpty()) s += (unit == "°" ? QString() : QString(QChar(0x00A0))) + unit;
  return s;
}

QTableWidget* makeTable(const QString& objectName) {
  auto* t = new QTableWidget;
  t->setObjectName(objectName);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setSelectionBehavior(QAbstractItemView::SelectRows);
  t->setSelectionMode(QAbstractItemView::SingleSelection);
  t->setAlternatingRowColors(true);
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  t->horizontalHeader()->setStretchLastSection(true);
  t->verticalHeader()->setDefaultSectionSize(t->fontMetrics().height() + 6);
  return t;
}

}  // namespace

ShearView::ShearView(BackgroundTask& task, QWidget* parent) : View(task, parent) {
  fileTree_ = new QTreeWidget;
  fileTree_->setObjectName("shearFiles");
  fileTree_->setHeaderLabels({tr("Test"), tr("σpre")});
  fileTree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  fileTree_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  fileTree_->header()->setStretchLastSection(false);
  fileTree_->setRootIsDecorated(true);
  auto* remove = new QPushButton(tr("Remove"));
  auto* clearAll = new QPushButton(tr("Clear all"));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(remove);
  buttons->addWidget(clearAll);
  buttons->addStretch();
  auto* left = new QWidget;
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  auto* heading = new QLabel(tr("<b>Shear-test exports</b>"));
  leftLayout->addWidget(heading);
  leftLayout->addWidget(fileTree_, 1);
  leftLayout->addLayout(buttons);

  seriesChart_ = new ChartPanel("series");
  locusChart_ = new ChartPanel("yield_locus");
  flowChart_ = new ChartPanel("flow_function");
  frictionChart_ = new ChartPanel("friction");
  addEmptyHint(fileTree_, tr("<b>No shear test open.</b><br>Open ring shear tester exports (RST-01 .txt or .csv): "
                             "File ▸ Open…, or drop them on the window."));
  seriesChart_->setEmptyText(tr("The recorded series with the points of each shear shows here once an export is open."));
  locusChart_->setEmptyText(tr("The yield locus with its Mohr circles shows here once an export is open."));
  flowChart_->setEmptyText(tr("The flow function shows here: open the exports of one powder at several pre-shear "
                              "stresses (several files at once in File ▸ Open…)."));
  frictionChart_->setEmptyText(tr("The friction coefficients over the repeats show here once exports are open."));

  results_ = makeTable("shearResults");
  QStringList headers{tr("Test"), tr("Locus")};
  for (const Column& c : resultColumns()) headers << c.header;
  headers << tr("Note");
  results_->setColumnCount(static_cast<int>(headers.size()));
  results_->setHorizontalHeaderLabels(headers);
  for (std::size_t i = 0; i < resultColumns().size(); ++i) {
    results_->horizontalHeaderItem(static_cast<int>(i) + 2)->setData(Qt::UserRole, headerWithUnit(resultColumns()[i]));
  }

  repeats_ = makeTable("shearRepeats");
  note_ = new QLabel;
  note_->setWordWrap(true);
  note_->setText(tr("Open ring shear tester exports (File ▸ Open, or drop them here). Several files side by side "
                    "give the flow function and friction coefficients with mean ± standard deviation over repeats. "
                    "φsf = arctan(τpre/σpre), the steady-state flow point (Schulze, Powders and Bulk Solids, ch. 3)."));

  // Tab 1: one test.
  auto* chartsRow = new QSplitter(Qt::Horizontal);
  chartsRow->addWidget(seriesChart_);
  chartsRow->addWidget(locusChart_);
  chartsRow->setSizes({500, 500});
  auto* single = new QSplitter(Qt::Vertical);
  single->addWidget(chartsRow);
  single->addWidget(results_);
  single->setStretchFactor(0, 3);
  single->setStretchFactor(1, 2);

  // Tab 2: across tests.
  auto* repeatCharts = new QSplitter(Qt::Horizontal);
  repeatCharts->addWidget(flowChart_);
  repeatCharts->addWidget(frictionChart_);
  auto* across = new QSplitter(Qt::Vertical);
  across->addWidget(repeatCharts);
  across->addWidget(repeats_);
  across->setStretchFactor(0, 3);
  across->setStretchFactor(1, 2);

  tabs_ = new QTabWidget;
  tabs_->setObjectName("shearTabs");
  tabs_->addTab(single, tr("Yield locus"));
  tabs_->addTab(across, tr("Flow function and friction (repeats)"));
  auto* right = new QWidget;
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->setContentsMargins(0, 0, 0, 0);
  rightLayout->addWidget(tabs_, 1);
  rightLayout->addWidget(note_);

  auto* splitter = new QSplitter(Qt::Horizontal);
  splitter->addWidget(left);
  splitter->addWidget(right);
  splitter->setSizes({300, 1000});
  splitter->setStretchFactor(1, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->addWidget(splitter);

  connect(results_, &QTableWidget::currentCellChanged, this, [this](int row) {
    if (row >= 0 && row != selected_) selectLocus(row);
  });
  connect(fileTree_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (!item) return;
    const QVariant row = item->data(0, Qt::UserRole);
    if (row.isValid() && row.toInt() != selected_) selectLocus(row.toInt());
  });
  connect(remove, &QPushButton::clicked, this, &ShearView::removeSelectedFile);
  connect(clearAll, &QPushButton::clicked, this, [this] {
    clear();
    emit contentChanged();
  });
}

bool isShearExportFile(const QFileInfo& file) {
  const QString ext = file.suffix().toLower();
  return ext == "csv" || ext == "txt" || ext == "tsv" || ext == "dat";
}

QString shearExportFilter() { return QObject::tr("Shear-test exports (*.txt *.csv *.tsv *.dat)"); }

QString ShearView::fileFilter() const { return shearExportFilter(); }

bool ShearView::accepts(const QFileInfo& file) const { return isShearExportFile(file); }

QStringList ShearView::openFilesList() const {
  QStringList paths;
  for (const auto& f : files_) paths << f->path;
  return paths;
}

void ShearView::openFiles(const QStringList& paths) {
  for (const QString& path : paths) {
    task().start(tr("Evaluating %1").arg(QFileInfo(path).fileName()), [this, path](TaskContext& context) {
      auto file = std::make_shared<File>();
      file->path = path;
      context.reportProgress(-1, QObject::tr("Reading %1").arg(QFileInfo(path).fileName()));
      file->exported = shear::readShearExport(path.toStdString());
      context.checkCancelled();
      file->loci = shear::evaluateShearExport(file->exported);
      context.checkCancelled();
      std::shared_ptr<const File> done = file;
      return std::function<void()>([this, done] { addFile(done); });
    });
  }
}

void ShearView::addFile(std::shared_ptr<const File> file) {
  auto same = std::find_if(files_.begin(), files_.end(), [&](const auto& f) { return f->path == file->path; });
  if (same != files_.end()) *same = file;
  else files_.push_back(file);
  refresh();
  // Show the file just opened.
  for (std::size_t r = 0; r < rows_.size(); ++r)
    if (files_[rows_[r].first]->path == file->path) {
      selectLocus(static_cast<int>(r));
      break;
    }
  emit fileOpened(file->path);
  emit contentChanged();
}

void ShearView::removeSelectedFile() {
  if (selected_ < 0 || selected_ >= static_cast<int>(rows_.size())) return;
  files_.erase(files_.begin() + static_cast<std::ptrdiff_t>(rows_[static_cast<std::size_t>(selected_)].first));
  selected_ = -1;
  refresh();
  if (!rows_.empty()) selectLocus(0);
  emit contentChanged();
}

std::vector<shear::EvaluatedLocus> ShearView::loci() const {
  std::vector<shear::EvaluatedLocus> all;
  for (const auto& [f, l] : rows_) all.push_back(files_[f]->loci[l]);
  return all;
}

void ShearView::refresh() {
  rows_.clear();
  for (std::size_t f = 0; f < files_.size(); ++f)
    for (std::size_t l = 0; l < files_[f]->loci.size(); ++l) rows_.emplace_back(f, l);

  const QSignalBlocker blockTree(fileTree_);
  fileTree_->clear();
  for (std::size_t f = 0, row = 0; f < files_.size(); ++f) {
    auto* top = new QTreeWidgetItem(fileTree_, {QFileInfo(files_[f]->path).fileName()});
    top->setToolTip(0, files_[f]->path);
    top->setData(0, Qt::UserRole, static_cast<int>(row));
    if (files_[f]->loci.size() == 1) {
      // One locus: the file is the locus; no child row needed.
      top->setText(1, formatStress(files_[f]->loci.front().result.points.preshear.sigma));
      if (!files_[f]->loci.front().result.valid()) top->setForeground(0, QColor(190, 60, 20));
      ++row;
      continue;
    }
    for (std::size_t l = 0; l < files_[f]->loci.size(); ++l, ++row) {
      const auto& locus = files_[f]->loci[l];
      auto* child = new QTreeWidgetItem(top, {tr("Locus %1").arg(l + 1), formatStress(locus.result.points.preshear.sigma)});
      child->setData(0, Qt::UserRole, static_cast<int>(row));
      if (!locus.result.valid()) child->setForeground(0, QColor(190, 60, 20));
    }
    top->setExpanded(true);
  }
  fillResults();

  std::vector<shear::EvaluatedLocus> all = loci();
  const auto repeats = shear::summarizeRepeats(all);
  fillRepeats(repeats);
  if (repeats.empty()) {
    flowChart_->setFactory({});
    frictionChart_->setFactory({});
  } else {
    flowChart_->setFactory([repeats] { return charts::flowFunctionChart(repeats); });
    frictionChart_->setFactory([repeats] { return charts::frictionCoefficientChart(repeats); });
  }
  if (selected_ >= static_cast<int>(rows_.size())) selected_ = -1;
  if (rows_.empty()) {
    seriesChart_->setFactory({});
    locusChart_->setFactory({});
  }
}

void ShearView::fillResults() {
  const QSignalBlocker block(results_);
  results_->setRowCount(0);
  results_->setRowCount(static_cast<int>(rows_.size()));
  const auto& columns = resultColumns();
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const auto& locus = files_[rows_[r].first]->loci[rows_[r].second];
    const auto& res = locus.result;
    const int row = static_cast<int>(r);
    auto* name = textItem(QFileInfo(QString::fromStdString(locus.source)).fileName());
    name->setToolTip(QString::fromStdString(locus.source));
    results_->setItem(row, 0, name);
    results_->setItem(row, 1, quantityItem(double(locus.index + 1), "", 0));
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const int col = static_cast<int>(c) + 2;
      if (std::string(columns[c].key) == "ffc_class") {
        results_->setItem(row, col, textItem(res.valid() ? QString::fromUtf8(shear::flowabilityClassName(res.ffcClass))
                                                         : QStringLiteral("–")));
        continue;
      }
      results_->setItem(row, col,
                        quantityItem(resultValue(res, columns[c].key), columns[c].unit, columns[c].decimals));
    }
    auto* note = textItem(res.valid() ? QString() : QString::fromStdString(res.problem));
    if (!res.valid()) note->setForeground(QColor(190, 60, 20));
    results_->setItem(row, static_cast<int>(columns.size()) + 2, note);
  }
}

void ShearView::fillRepeats(const std::vector<shear::RepeatSummary>& repeats) {
  struct RepeatColumn {
    QString header;
    const shear::MeanStd shear::RepeatSummary::*member;
    double scale;
    QString unit;
    int decimals;
  };
  const std::vector<RepeatColumn> columns = {
      {"σpre", &shear::RepeatSummary::sigmaPre, 1e-3, "kPa", 2},
      {"τpre", &shear::RepeatSummary::tauPre, 1e-3, "kPa", 3},
      {"σ1", &shear::RepeatSummary::sigma1, 1e-3, "kPa", 2},
      {"σ2", &shear::RepeatSummary::sigma2, 1e-3, "kPa", 2},
      {"σc", &shear::RepeatSummary::sigmaC, 1e-3, "kPa", 3},
      {"ffc", &shear::RepeatSummary::ffc, 1.0, "", 2},
      {"φe", &shear::RepeatSummary::phiE, kDeg, "°", 2},
      {"φlin", &shear::RepeatSummary::phiLin, kDeg, "°", 2},
      {"φsf", &shear::RepeatSummary::phiSf, kDeg, "°", 2},
      {"τc", &shear::RepeatSummary::tauC, 1e-3, "kPa", 3},
      {"μs", &shear::RepeatSummary::staticFriction, 1.0, "", 3},
      {"μd", &shear::RepeatSummary::dynamicFriction, 1.0, "", 3},
  };
  repeats_->setRowCount(0);
  repeats_->setColumnCount(static_cast<int>(columns.size()) + 3);
  QStringList headers{tr("Sample"), tr("Nominal σpre"), tr("Repeats")};
  for (const auto& c : columns) headers << c.header;
  repeats_->setHorizontalHeaderLabels(headers);
  repeats_->horizontalHeaderItem(1)->setData(Qt::UserRole, QStringLiteral("Nominal σpre [kPa]"));
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const QString unit = columns[c].unit.isEmpty() ? QString() : QStringLiteral(" [%1]").arg(columns[c].unit);
    repeats_->horizontalHeaderItem(static_cast<int>(c) + 3)
        ->setData(Qt::UserRole, QStringList{columns[c].header + QStringLiteral(" mean") + unit,
                                            columns[c].header + QStringLiteral(" std") + unit});
  }
  repeats_->setRowCount(static_cast<int>(repeats.size()));
  for (std::size_t r = 0; r < repeats.size(); ++r) {
    const auto& s = repeats[r];
    const int row = static_cast<int>(r);
    repeats_->setItem(row, 0, textItem(s.sample.empty() ? tr("(unnamed)") : QString::fromStdString(s.sample)));
    repeats_->setItem(row, 1, quantityItem(s.nominalPreshear / 1e3, "kPa", 1));
    repeats_->setItem(row, 2, quantityItem(double(s.repeats), "", 0));
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const shear::MeanStd& m = s.*(columns[c].member);
      auto* item = textItem(meanStdText(m, columns[c].scale, columns[c].unit, columns[c].decimals));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      item->setData(Qt::UserRole, QVariantList{m.mean * columns[c].scale, m.std * columns[c].scale});
      repeats_->setItem(row, static_cast<int>(c) + 3, item);
    }
  }
}

void ShearView::selectLocus(int row) {
  if (row < 0 || row >= static_cast<int>(rows_.size())) return;
  selected_ = row;
  {
    const QSignalBlocker block(results_);
    results_->selectRow(row);
  }
  {
    const QSignalBlocker block(fileTree_);
    for (int t = 0; t < fileTree_->topLevelItemCount(); ++t) {
      QTreeWidgetItem* top = fileTree_->topLevelItem(t);
      if (top->childCount() == 0 && top->data(0, Qt::UserRole).toInt() == row) fileTree_->setCurrentItem(top);
      for (int c = 0; c < top->childCount(); ++c)
        if (top->child(c)->data(0, Qt::UserRole).toInt() == row) fileTree_->setCurrentItem(top->child(c));
    }
  }
  showSelected();
}

void ShearView::showSelected() {
  const auto [f, l] = rows_[static_cast<std::size_t>(selected_)];
  const std::shared_ptr<const File> file = files_[f];
  const QString name = QFileInfo(file->path).fileName();
  if (file->exported.kind == shear::ShearExport::Kind::TimeSeries) {
    std::vector<shear::ShearPoints> points;
    for (const auto& locus : file->loci) points.push_back(locus.result.points);
    seriesChart_->setFactory([file, points, name] {
      return charts::shearSeriesChart(file->exported.series, points, name);
    });
  } else {
    seriesChart_->setFactory({});  // a typed table of points has no time series
  }
  const QString title = file->loci.size() > 1 ? tr("%1 — locus %2").arg(name).arg(l + 1) : name;
  locusChart_->setFactory([file, l = l, title] { return charts::yieldLocusChart(file->loci[l].result, title); });
}

void ShearView::showRepeats(bool repeats) { tabs_->setCurrentIndex(repeats ? 1 : 0); }

QJsonObject ShearView::saveState() const {
  QJsonObject state;
  state["files"] = QJsonArray::fromStringList(openFilesList());
  state["selected"] = selected_;
  state["tab"] = tabs_->currentIndex();
  QJsonArray results;
  for (const auto& locus : loci()) {
    const auto& r = locus.result;
    auto number = [](double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); };
    results.append(QJsonObject{{"file", QString::fromStdString(locus.source)},
                               {"locus", static_cast<int>(locus.index) + 1},
                               {"sigma_pre", number(r.points.preshear.sigma)},
                               {"tau_pre", number(r.points.preshear.tau)},
                               {"sigma1", number(r.sigma1)},
                               {"sigma2", number(r.sigma2)},
                               {"sigma_c", number(r.sigmaC)},
                               {"ffc", number(r.ffc)},
                               {"ffc_class", r.valid() ? QString::fromUtf8(shear::flowabilityClassName(r.ffcClass)) : QString()},
                               {"phi_e_deg", number(r.phiE * kDeg)},
                               {"phi_lin_deg", number(r.phiLin * kDeg)},
                               {"phi_sf_deg", number(r.phiSf * kDeg)},
                               {"tau_c", number(r.tauC)},
                               {"problem", QString::fromStdString(r.problem)}});
  }
  state["results"] = results;
  return state;
}

void ShearView::restoreState(const QJsonObject& state) {
  QStringList files;
  for (const auto& f : state.value("files").toArray()) files << f.toString();
  tabs_->setCurrentIndex(std::clamp(state.value("tab").toInt(), 0, 1));
  openFiles(files);
}

void ShearView::clear() {
  files_.clear();
  selected_ = -1;
  refresh();
}

QList<ChartPanel*> ShearView::charts() const { return {seriesChart_, locusChart_, flowChart_, frictionChart_}; }

QList<NamedTable> ShearView::tables() const {
  return {{QStringLiteral("results"), results_->model()}, {QStringLiteral("repeats"), repeats_->model()}};
}

}  // namespace powdertwin::gui
