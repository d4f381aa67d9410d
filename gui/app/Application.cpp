// SPDX-License-Identifier: Apache-2.0
// The standard window: the views a lab works with, in the order of the workflow.
#include "gui/app/CalibrationForm.h"
#include "gui/app/CalibrationView.h"
#include "gui/app/CompareView.h"
#include "gui/app/DiagnosisView.h"
#include "gui/app/DrumView.h"
#include "gui/app/MainWindow.h"
#include "gui/app/ParameterSetView.h"
#include "gui/app/ShearView.h"
#include "gui/app/SimulationView.h"

namespace powdertwin::gui {

MainWindow* createMainWindow() {
  auto* window = new MainWindow;
  window->addView(new ShearView(window->task()));
  window->addView(new DrumView(window->task()));
  auto* simulation = new SimulationView(window->task());
  window->addView(simulation);
  auto* compare = new CompareView(window->task());
  // The drum comparison's twin runs with what the Simulation tab holds.
  compare->setTwinSettingsSource([simulation] { return simulation->settings(); });
  window->addView(compare);
  auto* parameters = new ParameterSetView(window->task());
  auto* calibration = new CalibrationView(window->task());
  // A calibration built in its tab may start from the set the Parameters tab holds.
  calibration->form()->setStartSetSource([parameters] { return parameters->parameterSet(); });
  window->addView(calibration);
  window->addView(new DiagnosisView(window->task()));
  window->addView(parameters);
  return window;
}

}  // namespace powdertwin::gui
