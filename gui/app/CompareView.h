// SPDX-License-Identifier: Apache-2.0
#pragma once
// Compare view: a measured shear test and a simulated one (the twin's export, `sim shear
// --export`) side by side and overlaid — both series on the measured time axis, both yield loci
// with their steady-state circles on one chart, and the R² of the paper's Table 4 with the phase
// by phase table — computed by libanalysis's compareShearCurves, the call of `powdertwin shear
// compare`. A second page does the same for drum videos (DrumComparePanel). Files reach it when it
// is the current tab, shear exports the shear page and videos or images the drum page: the first
// of each is the measurement, the next the simulation.
//
// *Run twin…* on the shear page runs the ring shear cell twin with the Simulation tab's
// parameter set at the open measurement's loads (twin::matchMeasuredExport, what `sim shear
// --match` runs), the simulated curve filling in as its samples come; the export it writes is
// then opened as the simulation.
#include <cstddef>
#include <memory>
#include <optional>

#include "gui/app/DrumComparePanel.h"
#include "gui/app/View.h"
#include "libanalysis/shear/ShearCurveComparison.h"
#include "libanalysis/shear/ShearEvaluation.h"
#include "libanalysis/twin/ShearTwin.h"

class QComboBox;
class QLabel;
class QPushButton;
class QTabWidget;
class QTableWidget;

namespace powdertwin::gui {

class CompareView : public View {
  Q_OBJECT
 public:
  explicit CompareView(BackgroundTask& task, QWidget* parent = nullptr);

  QString title() const override { return tr("Compare"); }
  QString key() const override { return QStringLiteral("compare"); }
  QString fileFilter() const override;
  bool accepts(const QFileInfo& file) const override;
  void openFiles(const QStringList& paths) override;
  QStringList openFilesList() const override;
  QJsonObject saveState() const override;
  void restoreState(const QJsonObject& state) override;
  void clear() override;
  QList<ChartPanel*> charts() const override;
  QList<NamedTable> tables() const override;

  // For tests: the comparison shown (none until both sides are open).
  const std::optional<shear::ShearCurveComparison>& comparison() const { return comparison_; }
  // The drum page.
  DrumComparePanel* drum() const { return drum_; }
  // Where both pages' "Run twin…" take their parameter set from (the Simulation tab's).
  void setTwinSettingsSource(DrumComparePanel::TwinSettingsSource source);

  // The cell the shear page's twin runs: the parameter set's own (its shear_cell section, else
  // the RST-XS cell) or a small one on a short protocol for a quick look.
  enum class TwinCell { Default, Small };
  void setTwinCell(TwinCell cell);
  TwinCell twinCell() const;
  // The set and the cell a shear twin run would take now (before the measurement's loads).
  params::ParameterSet twinParameterSet() const;
  twin::ShearCellSetup twinSetup() const;
  // Runs the shear cell twin at the open measurement's loads, as `powdertwin sim shear --match
  // MEASURED --export exportPath` does, and opens the export as the simulation once written.
  void runTwin(const QString& exportPath);
  bool twinRunning() const { return twinRunning_; }
  // For tests: while the twin runs, its samples so far and their comparison (when they hold a phase).
  std::size_t liveSamples() const { return liveSamples_; }
  const std::optional<shear::ShearCurveComparison>& liveComparison() const { return live_; }

 private:
  struct Side {
    QString path;
    shear::ShearExport exported;
    std::vector<shear::EvaluatedLocus> loci;
  };
  enum class Which { Measured, Simulated };

  static std::shared_ptr<const Side> readSide(const QString& path);
  void open(const QString& path, Which which);
  void chooseFile(Which which);
  void chooseTwinExport();
  void showLive(std::optional<shear::ShearCurveComparison> live, std::size_t samples, const QString& phase);
  void set(std::shared_ptr<const Side> side, Which which);
  void refresh();

  std::shared_ptr<const Side> measured_, simulated_;
  std::optional<shear::ShearCurveComparison> comparison_;
  DrumComparePanel::TwinSettingsSource twinSettings_;
  bool twinRunning_ = false;
  std::optional<shear::ShearCurveComparison> live_;
  std::size_t liveSamples_ = 0;
  QString livePhase_;
  QString twinNote_;  // what the running twin was matched to

  QLabel* measuredLabel_;
  QPushButton* runTwin_;
  QComboBox* twinCell_;
  QLabel* simulatedLabel_;
  QLabel* summary_;
  ChartPanel* curvesChart_;
  ChartPanel* lociChart_;
  QTableWidget* phases_;
  QTabWidget* pages_;
  DrumComparePanel* drum_;
};

}  // namespace powdertwin::gui
