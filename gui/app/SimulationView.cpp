#include "gui/app/SimulationView.h"

namespace powdertwin::gui {

SimulationView::SimulationView(BackgroundTask& task, QWidget* parent) : View(task, parent) {}

}  // namespace powdertwin::gui
