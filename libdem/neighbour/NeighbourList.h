// SPDX-License-Identifier: Apache-2.0
#pragma once
// Verlet half list (each pair once, j > i) in compressed rows, with the contact history of
// every pair stored beside it. Pairs closer than r_i + r_j + skin are listed; the list is
// rebuilt when some particle has moved more than skin/2 since the last build. On a rebuild the
// history of pairs that were already listed is carried over (sign-flipped when the pair's
// orientation changes), so sorting the particles never loses a contact spring.
#include <cstdint>
#include <vector>

#include "libdem/core/Quad.h"
#include "libdem/core/Vec3.h"
#include "libdem/neighbour/CellGrid.h"

namespace powdertwin::dem {

struct NeighbourList {
  std::vector<std::uint32_t> start;  // size N + 1
  std::vector<std::uint32_t> neighbour;
  std::vector<Vec3> tangential;      // tangential spring displacement per pair
  std::vector<std::uint8_t> state;   // kContactActive / kContactSliding bits
  std::vector<Vec3> rolling;         // EPSD2 spring torque per pair (empty when unused)

  std::size_t pairs() const { return neighbour.size(); }
  std::size_t memoryBytes() const;
};

// Builds the list for particles already sorted by grid (positions and radii, x y z r, in sorted
// order).
// old is the previous list in the previous order, newToOld maps the order change (empty on
// the first build: no history).
NeighbourList buildNeighbourList(const CellGrid& grid, const std::vector<Quad>& positionRadius, double skin, int threads,
                                 const NeighbourList& old, const std::vector<std::uint32_t>& newToOld,
                                 bool withRolling);

}  // namespace powdertwin::dem
