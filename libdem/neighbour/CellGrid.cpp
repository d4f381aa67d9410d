// SPDX-License-Identifier: Apache-2.0
#include "libdem/neighbour/CellGrid.h"

#include <algorithm>
#include <cmath>

namespace powdertwin::dem {

CellGrid makeCellGrid(const std::vector<Quad>& x, double minCell, std::vector<std::uint32_t>& newToOld) {
  CellGrid g;
  const std::size_t n = x.size();
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const auto& p : x) {
    lo = lo.cwiseMin(p.xyz());
    hi = hi.cwiseMax(p.xyz());
  }
  if (n == 0) lo = hi = Vec3::Zero();
  const Vec3 ext = hi - lo;
  double cell = minCell;
  const double maxCells = 4.0 * static_cast<double>(n) + 64.0;
  while ((std::floor(ext.x() / cell) + 1) * (std::floor(ext.y() / cell) + 1) * (std::floor(ext.z() / cell) + 1) > maxCells)
    cell *= 1.25;
  g.lower = lo;
  g.cell = cell;
  for (int k = 0; k < 3; ++k) g.count[static_cast<std::size_t>(k)] = static_cast<int>(ext[k] / cell) + 1;
  // Longest axis slowest; ties keep z before y before x.
  std::stable_sort(g.major.begin(), g.major.end(), [&](int a, int b) {
    return g.count[static_cast<std::size_t>(a)] > g.count[static_cast<std::size_t>(b)];
  });
  std::size_t step = 1;
  for (int k = 2; k >= 0; --k) {
    const auto axis = static_cast<std::size_t>(g.major[static_cast<std::size_t>(k)]);
    g.stride[axis] = step;
    step *= static_cast<std::size_t>(g.count[axis]);
  }
  const std::size_t nc = g.cells();
  std::vector<std::uint32_t> cellOf(n);
  for (std::size_t i = 0; i < n; ++i) cellOf[i] = static_cast<std::uint32_t>(g.index(g.cellOf(x[i].xyz())));
  // Counting sort: stable, so the order is a pure function of the positions and the old order.
  g.cellStart.assign(nc + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++g.cellStart[cellOf[i] + 1];
  for (std::size_t c = 0; c < nc; ++c) g.cellStart[c + 1] += g.cellStart[c];
  std::vector<std::uint32_t> fill(g.cellStart.begin(), g.cellStart.end() - 1);
  newToOld.resize(n);
  for (std::size_t i = 0; i < n; ++i) newToOld[fill[cellOf[i]]++] = static_cast<std::uint32_t>(i);
  return g;
}

}  // namespace powdertwin::dem
