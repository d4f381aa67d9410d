// SPDX-License-Identifier: Apache-2.0
#pragma once
// Start values of a calibration from the ring shear tester, as the paper took them: the
// particle-particle friction coefficients from the slopes of the yield loci (mu = tan phi,
// eq. 19: static from the locus of incipient flow, dynamic from the locus of the steady values
// after the peaks) and the cohesion energy density from the loci's cohesion tau_c (both are
// stresses: J/m^3 = Pa; the paper's Tables 2-3 follow the measured tau_c closely). What the
// tester cannot measure (wall contacts, restitution, rolling resistance) keeps the base set's
// values.
#include <string>
#include <vector>

#include "libanalysis/params/ParameterSet.h"
#include "libanalysis/shear/ShearEvaluation.h"

namespace powdertwin::params {

struct ShearStartValues {
  ParameterSet set;
  std::size_t loci = 0;             // valid loci used
  double staticFriction = 0.0, staticSpread = 0.0;    // mean and standard deviation over the loci
  double dynamicFriction = 0.0, dynamicSpread = 0.0;
  double cohesion = 0.0, cohesionSpread = 0.0;        // J/m^3
  std::vector<std::string> notes;   // what was assumed (e.g. no steady values: mu_d = mu_s)
};

// Throws std::invalid_argument when no locus is valid.
ShearStartValues startValuesFromShear(const std::vector<shear::EvaluatedLocus>& loci, const ParameterSet& base);

}  // namespace powdertwin::params
