// SPDX-License-Identifier: Apache-2.0
#pragma once
// A diagnosis result for the GUI tests that show one without running a diagnosis: the shape a
// three-speed drum diagnosis gives (air drag found), as the library's toJson writes it.
#include <QDir>
#include <QImage>
#include <QString>

#include <fstream>
#include <string>

#include "libanalysis/diagnosis/Diagnosis.h"
#include "libanalysis/params/ParameterSet.h"
#include "libanalysis/params/ParameterSetJson.h"

namespace powdertwin::gui::testing {

// A result of the shape a three-speed drum diagnosis gives (air drag found), as the library writes it.
inline diagnosis::DiagnosisResult airDragResult() {
  diagnosis::DiagnosisResult r;
  r.effect = "air_drag";
  r.verdict = "air_drag removes 94 % of the residual, more than the recalibrated existing parameters by 41 (noise 12)";
  r.parameters = params::plainModel();
  r.parameters.drag.alphaCG = 189.8;
  r.errorBefore = 3.35;
  r.errorAfter = 0.19;
  r.startObjective = 420.0;
  r.observations = 18;
  r.simulations = 54;
  r.existing.effect = "existing";
  r.existing.estimates = {{"static_friction", 0.61, 0.55, 0.66}};
  r.existing.objective = 63.0;
  r.existing.removed = 0.85;
  r.existing.simulations = 15;
  for (const char* effect : {"air_drag", "rolling_resistance", "wall_friction", "cohesion"}) {
    diagnosis::CandidateScore c;
    c.effect = effect;
    c.estimates = {{std::string(effect) == "air_drag" ? "alpha_cg" : "value", 189.8, 178.7, 200.9}};
    c.objective = std::string(effect) == "air_drag" ? 22.0 : 70.0;
    c.removed = std::string(effect) == "air_drag" ? 0.948 : 0.83;
    c.simulations = 13;
    r.candidates.push_back(c);
  }
  const double rpm[] = {44, 98, 132};
  for (int i = 0; i < 3; ++i) {
    diagnosis::ConditionError e;
    e.label = "lab_" + std::to_string(static_cast<int>(rpm[i])) + "rpm";
    e.speed = rpm[i];
    e.dxBefore = 1.0 + i, e.dyBefore = -0.5 * i, e.dxAfter = 0.1 * i, e.dyAfter = 0.05;
    e.deviationXBefore = 8.7 + i, e.deviationYBefore = 2.0, e.deviationXAfter = 2.7, e.deviationYAfter = 1.0;
    e.angleBefore = -2.0 * i, e.angleAfter = 0.3;
    r.perCondition.push_back(e);
    r.residual.push_back({e.label, rpm[i], "centroid_x_r", 0.10, 0.12 + 0.01 * i, 0.004});
  }
  return r;
}

// As the main job leaves a diagnosis: OUT/diagnosis/ with the result and the set, and an overlay
// OUT/overlay_after_98rpm.png (64 x 64, one grey); returns OUT/diagnosis.
inline QString writeDiagnosisFolder(const QString& out) {
  QDir(out).mkpath("diagnosis");
  const QDir dir(QDir(out).filePath("diagnosis"));
  std::ofstream(dir.filePath("diagnosis.json").toStdString()) << diagnosis::toJson(airDragResult()).dump(2);
  params::writeParameterSet(dir.filePath("diagnosed.json").toStdString(), airDragResult().parameters);
  QImage overlay(64, 64, QImage::Format_RGB32);
  overlay.fill(QColor(90, 120, 150));
  overlay.save(QDir(out).filePath("overlay_after_98rpm.png"));
  return dir.path();
}

}  // namespace powdertwin::gui::testing
