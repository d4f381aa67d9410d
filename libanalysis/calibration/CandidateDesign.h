// SPDX-License-Identifier: Apache-2.0
#pragma once
// Where calibration simulates (unit coordinates): the start design, and each step's batch
// around the response surface's minimum.
#include <vector>

namespace powdertwin::calibration {

// The start u0 and 2n axial points at +-0.3 of each range (a point beyond the box is reflected to
// the other side, or put on the bound), distinct points only (a start at a bound folds two
// together), trimmed to what the budget allows but never below n + 1 points.
std::vector<std::vector<double>> startDesign(const std::vector<double>& u0, int budget, int perCandidate);

// The design beside earlier trials (CalibrationOptions::prior): around their best, +-0.3 along
// each parameter they did not vary (reflected as in startDesign), within the budget.
std::vector<std::vector<double>> priorDesign(const std::vector<double>& best, const std::vector<bool>& varied, int budget,
                                             int perCandidate);

// A batch of at most `size` points: the surface's minimum, then axial points around it at half
// and a quarter of the trust radius that keep the surface well posed. Common random numbers
// make a candidate's simulation repeatable, so a point within 0.005 (max norm) of one already
// simulated is not proposed again.
std::vector<std::vector<double>> batchAround(const std::vector<double>& optimum, double radius, int size,
                                             const std::vector<std::vector<double>>& simulated);

}  // namespace powdertwin::calibration
