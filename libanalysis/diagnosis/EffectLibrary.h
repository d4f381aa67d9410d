// SPDX-License-Identifier: Apache-2.0
#pragma once
// The effects a diagnosis can add to a model, each with the range it is first fitted over and
// the physical limit up to which that range is widened when the fit ends at its upper bound,
// and the signature by which it shows across conditions (calibration/ParameterSignatures).
//
// Most effects are one parameter of the parameter set switched off (or at a default) in a
// starting model. The fill is not: the twin's bulk fill (its particle count) is a condition of
// the measurement, and the fill effect takes it from the measurement: the twin's fill scaled by
// the measured bed area over the simulated one (averaged over the drum conditions), so that a
// bed whose area differs from the twin's is explained by its particle count, not by cohesion or
// rolling resistance.
#include <string>
#include <vector>

#include "libanalysis/params/ParameterSet.h"

namespace powdertwin::diagnosis {

struct Effect {
  std::string name;       // "air_drag" (the JSON's `effect`)
  std::string parameter;  // "drag_alpha" (a name of params/ParameterNames.h); "fill" for the fill
  double lower = 0.0, upper = 0.0;
  std::string signature;  // how it changes the drum across speeds and the shear locus
                          // (calibration/ParameterSignatures, the one table of signatures)
  std::string limitReason;  // the physical limit of the widened range, in words
  bool fill = false;      // the twin's fill taken from the measurement (no fitted parameter)
};

// air_drag, rolling_resistance, wall_friction, cohesion, fill (the order of a verdict "a+b").
const std::vector<Effect>& effectLibrary();
const Effect* findEffect(const std::string& name);

// The largest value the effect's parameter is fitted up to for particles of this set (the range
// is widened towards it, x3 at a time, when a fit ends at its upper bound):
//   drag_alpha: the drag of eqs. 21-22 at 0.3 m/s (the shell speed of a 27 mm drum at about
//     100 rpm) equals the particle's weight: beyond it air would carry the bed;
//   cohesion_energy_density: a granular Bond number of 10, the cohesion force k A over the
//     weight, A the Hertz contact area under the particle's own weight (pi R* delta);
//   rolling_friction: 1 (a resisting torque of the normal force times the radius);
//   wall_friction: 2 (the catalogue's bound).
double physicalLimit(const Effect& e, const params::ParameterSet& set);

}  // namespace powdertwin::diagnosis
