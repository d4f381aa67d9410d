// SPDX-License-Identifier: Apache-2.0
#pragma once
// Uniform cell grid for the neighbour search. Particles are sorted by cell (linear cell index,
// stable), so the particles of a cell are one contiguous index range: this gives the pair loop
// memory locality and makes the half list's j > i ordering free. The longest axis varies
// slowest in the index, so that the threads' contiguous index ranges meet across the smallest
// cross-section of the packing (few particles shared between two threads' pairs).
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "libdem/core/Quad.h"
#include "libdem/core/Vec3.h"

namespace powdertwin::dem {

struct CellGrid {
  Vec3 lower = Vec3::Zero();
  double cell = 0.0;
  std::array<int, 3> count{};           // cells along x, y, z
  std::array<int, 3> major{2, 1, 0};    // the axes from the slowest- to the fastest-varying
  std::array<std::size_t, 3> stride{};  // index step of one cell along x, y, z
  std::vector<std::uint32_t> cellStart;  // size cells + 1, over the sorted particles

  std::size_t cells() const {
    return static_cast<std::size_t>(count[0]) * static_cast<std::size_t>(count[1]) *
           static_cast<std::size_t>(count[2]);
  }
  // Cell coordinates of a point inside the grid's box (clamped at the upper faces).
  std::array<int, 3> cellOf(const Vec3& x) const {
    const Vec3 r = (x - lower) / cell;
    return {std::min(static_cast<int>(r.x()), count[0] - 1), std::min(static_cast<int>(r.y()), count[1] - 1),
            std::min(static_cast<int>(r.z()), count[2] - 1)};
  }
  std::size_t index(const std::array<int, 3>& c) const {
    return static_cast<std::size_t>(c[0]) * stride[0] + static_cast<std::size_t>(c[1]) * stride[1] +
           static_cast<std::size_t>(c[2]) * stride[2];
  }
};

// Builds the grid around the positions (the first three entries of each Quad; cells at least minCell wide; widened when the cloud is
// sparse so the grid never has more than a few cells per particle) and returns in newToOld the
// stable order sorting the particles by cell.
CellGrid makeCellGrid(const std::vector<Quad>& positions, double minCell, std::vector<std::uint32_t>& newToOld);

}  // namespace powdertwin::dem
