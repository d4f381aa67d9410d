#pragma once
// Compare view: a measured shear test and a simulated one (the twin's export, `sim shear
// --export`) side by side and overlaid — both series on the measured time axis, both yield loci
// with their steady-state circles on one chart, and the R² of the paper's Table 4 with the phase
// by phase table — computed by libanalysis's compareShearCurves, the call of `powdertwin shear
// compare`. A second page does the same for drum videos (DrumComparePanel). Files reach it when it
// is the current tab, shear exports the shear page and videos or images the drum page: the first
// of each is the measurement, the next the simulation.
#include <memory>
#include <optional>

#include "gui/app/DrumComparePanel.h"
#include "gui/app/View.h"
#include "libanalysis/shear/ShearCurveComparison.h"
#include "libanalysis/shear/ShearEvaluation.h"

class QLabel;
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
  // Where the drum page's "Run twin…" takes its parameter set from (the Simulation tab's).
  void setTwinSettingsSource(DrumComparePanel::TwinSettingsSource source);

 private:
  struct Side {
    QString path;
    shear::ShearExport exported;
    std::vector<shear::EvaluatedLocus> loci;
  };
  enum class Which { Measured, Simulated };

  void open(const QString& path, Which which);
  void chooseFile(Which which);
  void set(std::shared_ptr<const Side> side, Which which);
  void refresh();

  std::shared_ptr<const Side> measured_, simulated_;
  std::optional<shear::ShearCurveComparison> comparison_;

  QLabel* measuredLabel_;
  QLabel* simulatedLabel_;
  QLabel* summary_;
  ChartPanel* curvesChart_;
  ChartPanel* lociChart_;
  QTableWidget* phases_;
  QTabWidget* pages_;
  DrumComparePanel* drum_;
};

}  // namespace powdertwin::gui
