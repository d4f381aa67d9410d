#pragma once
// Uniform cell grid for the neighbour search. Particles are sorted by cell (z-major linear
// cell index, stable), so the particles of a cell are one contiguous index range: this gives
// the pair loop memory locality and makes the half list's j > i ordering free.
#include <cstdint>
#include <vector>

#include "libdem/core/Vec3.h"

namespace powdertwin::dem {

struct CellGrid {
  Vec3 lower = Vec3::Zero();
  double cell = 0.0;
  int nx = 0, ny = 0, nz = 0;
  std::vector<std::uint32_t> cellStart;  // size cells + 1, over the sorted particles

  std::size_t cells() const {
    return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) * static_cast<std::size_t>(nz);
  }
};

// Builds the grid around the positions (cells at least minCell wide; widened when the cloud is
// sparse so the grid never has more than a few cells per particle) and returns in newToOld the
// stable order sorting the particles by cell.
CellGrid makeCellGrid(const std::vector<Vec3>& positions, double minCell, std::vector<std::uint32_t>& newToOld);

}  // namespace powdertwin::dem
