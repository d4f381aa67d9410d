// SPDX-License-Identifier: Apache-2.0
#pragma once
// Shear test view: ring shear tester exports (Schulze RST-01) read and evaluated by
// libanalysis — readShearExport() and evaluateShearExport(), the calls of
// `powdertwin shear analyze`. One test at a time: the series with the detected points and the
// yield locus with both Mohr circles; all tests side by side: the results table, the flow
// function and the friction coefficients with mean ± std over repeats.
#include <memory>
#include <vector>

#include "gui/app/View.h"
#include "libanalysis/shear/ShearEvaluation.h"

class QTableWidget;
class QTreeWidget;
class QTabWidget;
class QLabel;

namespace powdertwin::gui {

class ChartPanel;

// What the shear views open: ring shear tester exports (.txt .csv .tsv .dat), and the file
// dialog's filter for them.
bool isShearExportFile(const QFileInfo& file);
QString shearExportFilter();

class ShearView : public View {
  Q_OBJECT
 public:
  explicit ShearView(BackgroundTask& task, QWidget* parent = nullptr);

  QString title() const override { return tr("Shear test"); }
  QString key() const override { return QStringLiteral("shear"); }
  QString fileFilter() const override;
  bool accepts(const QFileInfo& file) const override;
  void openFiles(const QStringList& paths) override;
  QStringList openFilesList() const override;
  QJsonObject saveState() const override;
  void restoreState(const QJsonObject& state) override;
  void clear() override;
  QList<ChartPanel*> charts() const override;
  QList<NamedTable> tables() const override;

  // For tests: every evaluated locus in table order, and the one the charts show.
  std::vector<shear::EvaluatedLocus> loci() const;
  void selectLocus(int row);
  int selectedLocus() const { return selected_; }
  void showRepeats(bool repeats);

 private:
  struct File {
    QString path;
    shear::ShearExport exported;
    std::vector<shear::EvaluatedLocus> loci;
  };

  void addFile(std::shared_ptr<const File> file);
  void removeSelectedFile();
  void refresh();
  void fillResults();
  void fillRepeats(const std::vector<shear::RepeatSummary>& repeats);
  void showSelected();

  std::vector<std::shared_ptr<const File>> files_;
  // Row of the results table -> (file, locus within the file).
  std::vector<std::pair<std::size_t, std::size_t>> rows_;
  int selected_ = -1;

  QTreeWidget* fileTree_;
  QTabWidget* tabs_;
  ChartPanel* seriesChart_;
  ChartPanel* locusChart_;
  ChartPanel* flowChart_;
  ChartPanel* frictionChart_;
  QTableWidget* results_;
  QTableWidget* repeats_;
  QLabel* note_;
};

}  // namespace powdertwin::gui
