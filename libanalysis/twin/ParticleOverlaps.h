// SPDX-License-Identifier: Apache-2.0
#pragma once
// How deep the spheres of a snapshot overlap, in fractions of the pair's mean diameter
// (δ / (r_i + r_j)). Hertz contacts hold for small overlaps only: a soft set (E = 5 MPa) at
// 50-150 kPa presses the spheres into each other far beyond that, and the twin says so.
#include <cstddef>

#include "libdem/sim/Simulation.h"

namespace powdertwin::twin {

// Above this fraction of d an overlap is past where Hertz contacts are valid.
inline constexpr double kHertzOverlapLimit = 0.05;

struct OverlapStatistics {
  std::size_t contacts = 0;  // overlapping particle pairs (walls not counted)
  double mean = 0.0;         // mean δ / d over them
  double largest = 0.0;      // largest δ / d
};

// Particle-particle contacts of one snapshot.
OverlapStatistics particleOverlaps(const dem::Snapshot& snapshot);

// Two sets of contacts taken together (the mean weighted by their contacts, the larger largest).
OverlapStatistics combined(const OverlapStatistics& a, const OverlapStatistics& b);

}  // namespace powdertwin::twin
