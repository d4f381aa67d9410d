// SPDX-License-Identifier: Apache-2.0
#pragma once
// How each parameter shows in the measurements: its signature across drum speeds and on a
// shear locus, as a lab engineer would look for it. One table for the whole library: the
// calibration's identifiability warnings name the measurement that would separate two
// parameters from it, and the diagnosis' effects describe themselves with it.
#include <string>

namespace powdertwin::calibration {

struct ParameterSignature {
  const char* parameter;    // a name of params/ParameterNames.h
  const char* speed;        // how its effect on the drum changes with speed
  const char* shear;        // what it does to a shear locus
  const char* description;  // the physics and its signature in one sentence
};

// Null for a parameter the table does not hold.
const ParameterSignature* signatureOf(const std::string& parameter);

}  // namespace powdertwin::calibration
