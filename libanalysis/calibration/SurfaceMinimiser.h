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

// The estimate the response surface fitted to these trials gives over the whole box (physical
// units), from the best successful trial: what a calibration on these conditions would take
// from the same simulations (a held-out check fits on all conditions but one this way).
std::vector<double> surfaceOptimum(const CalibrationProblem& p, const std::vector<Trial>& trials);

}  // namespace powdertwin::calibration
