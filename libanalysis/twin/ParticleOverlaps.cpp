// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/twin/ParticleOverlaps.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "libdem/core/Quad.h"
#include "libdem/neighbour/CellGrid.h"

namespace powdertwin::twin {

OverlapStatistics particleOverlaps(const dem::Snapshot& s) {
  OverlapStatistics out;
  const std::size_t n = s.position.size();
  if (n < 2 || s.radius.size() != n) return out;
  const double widest = 2.0 * *std::max_element(s.radius.begin(), s.radius.end());
  std::vector<dem::Quad> positionRadius(n);
  for (std::size_t i = 0; i < n; ++i) positionRadius[i] = dem::makeQuad(s.position[i], s.radius[i]);
  std::vector<std::uint32_t> order;
  const dem::CellGrid grid = dem::makeCellGrid(positionRadius, widest, order);
  // Each cell's particles against those of the cell and its 26 neighbours, every pair once.
  double sum = 0.0;
  for (std::size_t a = 0; a < n; ++a) {
    const std::uint32_t i = order[a];
    const auto c = grid.cellOf(s.position[i]);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const std::array<int, 3> q{c[0] + dx, c[1] + dy, c[2] + dz};
          if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= grid.count[0] || q[1] >= grid.count[1] ||
              q[2] >= grid.count[2])
            continue;
          const std::size_t cell = grid.index(q);
          for (std::uint32_t b = grid.cellStart[cell]; b < grid.cellStart[cell + 1]; ++b) {
            if (b <= a) continue;
            const std::uint32_t j = order[b];
            const double reach = s.radius[i] + s.radius[j];
            const double overlap = reach - (s.position[i] - s.position[j]).norm();
            if (!(overlap > 0.0)) continue;
            const double fraction = overlap / reach;
            sum += fraction;
            out.largest = std::max(out.largest, fraction);
            ++out.contacts;
          }
        }
  }
  out.mean = out.contacts ? sum / static_cast<double>(out.contacts) : 0.0;
  return out;
}

OverlapStatistics combined(const OverlapStatistics& a, const OverlapStatistics& b) {
  OverlapStatistics out;
  out.contacts = a.contacts + b.contacts;
  out.mean = out.contacts ? (a.mean * static_cast<double>(a.contacts) + b.mean * static_cast<double>(b.contacts)) /
                                static_cast<double>(out.contacts)
                          : 0.0;
  out.largest = std::max(a.largest, b.largest);
  return out;
}

}  // namespace powdertwin::twin
