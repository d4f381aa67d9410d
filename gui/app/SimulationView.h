#pragma once
// Simulation view: the embedded DEM drum.
#include "gui/app/View.h"

namespace powdertwin::gui {

class SimulationView : public View {
  Q_OBJECT
 public:
  explicit SimulationView(BackgroundTask& task, QWidget* parent = nullptr);
  QString title() const override { return tr("Simulation"); }
  QString key() const override { return QStringLiteral("simulation"); }
  QJsonObject saveState() const override { return {}; }
  void restoreState(const QJsonObject&) override {}
};

}  // namespace powdertwin::gui
