// SPDX-License-Identifier: Apache-2.0
#pragma once
// The minimiser of calibration: the response surface's objective minimised within a box of
// unit coordinates (the bounds, or the trust region) by a grid scan of about 400 points and
// then NLopt's Nelder-Mead from the scan's best. It costs no simulation.
#include <vector>

#include "libanalysis/calibration/ResponseSurface.h"

namespace powdertwin::calibration {

std::vector<double> minimiseSurface(const ResponseSurface& s, const CalibrationProblem& p, std::vector<double> lo,
                                    std::vector<double> hi, const std::vector<double>& from);

}  // namespace powdertwin::calibration
