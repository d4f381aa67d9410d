// SPDX-License-Identifier: Apache-2.0
#include "libdem/neighbour/NeighbourList.h"

#include <algorithm>
#include <array>

namespace powdertwin::dem {

std::size_t NeighbourList::memoryBytes() const {
  return start.capacity() * 4 + neighbour.capacity() * 4 + tangential.capacity() * sizeof(Vec3) +
         state.capacity() + rolling.capacity() * sizeof(Vec3);
}

namespace {

// Visits the candidates j > i of particle i: later particles of its own cell, then every
// particle of the 13 "forward" neighbour cells (positive linear offset: the offsets are walked
// from the slowest- to the fastest-varying axis of the cell index).
template <class F>
void forEachForwardCandidate(const CellGrid& g, const Vec3& xi, std::uint32_t i, F&& f) {
  const std::array<int, 3> own = g.cellOf(xi);
  const std::size_t ownIndex = g.index(own);
  for (std::uint32_t j = i + 1; j < g.cellStart[ownIndex + 1]; ++j) f(j);
  const auto a = static_cast<std::size_t>(g.major[0]), b = static_cast<std::size_t>(g.major[1]),
             c = static_cast<std::size_t>(g.major[2]);
  for (int da = 0; da <= 1; ++da)
    for (int db = (da == 0 ? 0 : -1); db <= 1; ++db)
      for (int dc = (da == 0 && db == 0 ? 1 : -1); dc <= 1; ++dc) {
        std::array<int, 3> cell = own;
        cell[a] += da;
        cell[b] += db;
        cell[c] += dc;
        bool inside = true;
        for (std::size_t k = 0; k < 3; ++k) inside = inside && cell[k] >= 0 && cell[k] < g.count[k];
        if (!inside) continue;
        const std::size_t ci = g.index(cell);
        for (std::uint32_t j = g.cellStart[ci]; j < g.cellStart[ci + 1]; ++j) f(j);
      }
}

}  // namespace

NeighbourList buildNeighbourList(const CellGrid& g, const std::vector<Quad>& x, double skin, int threads, const NeighbourList& old,
                                 const std::vector<std::uint32_t>& newToOld, bool withRolling) {
  const auto n = static_cast<std::uint32_t>(x.size());
  NeighbourList list;
  list.start.assign(n + 1, 0);
  const auto near = [&](std::uint32_t i, std::uint32_t j) {
    const double cut = x[i].w() + x[j].w() + skin;
    return (x[i].xyz() - x[j].xyz()).squaredNorm() < cut * cut;
  };
  // Pass 1 counts, pass 2 fills: both parallel over rows and independent of the thread count.
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::int64_t ii = 0; ii < static_cast<std::int64_t>(n); ++ii) {
    const auto i = static_cast<std::uint32_t>(ii);
    std::uint32_t count = 0;
    forEachForwardCandidate(g, x[i].xyz(), i, [&](std::uint32_t j) { count += near(i, j) ? 1u : 0u; });
    list.start[i + 1] = count;
  }
  for (std::uint32_t i = 0; i < n; ++i) list.start[i + 1] += list.start[i];
  const std::size_t total = list.start[n];
  list.neighbour.resize(total);
  list.tangential.assign(total, Vec3::Zero());
  list.state.assign(total, 0);
  if (withRolling) list.rolling.assign(total, Vec3::Zero());
  const bool carry = !newToOld.empty() && !old.start.empty();
  // Particles added since the old build have no history.
  const std::uint32_t oldN = old.start.empty() ? 0 : static_cast<std::uint32_t>(old.start.size() - 1);
  const bool oldRolling = !old.rolling.empty();
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::int64_t ii = 0; ii < static_cast<std::int64_t>(n); ++ii) {
    const auto i = static_cast<std::uint32_t>(ii);
    std::uint32_t k = list.start[i];
    forEachForwardCandidate(g, x[i].xyz(), i, [&](std::uint32_t j) {
      if (!near(i, j)) return;
      list.neighbour[k] = j;
      if (carry) {
        const std::uint32_t oi = newToOld[i], oj = newToOld[j];
        const std::uint32_t a = std::min(oi, oj), b = std::max(oi, oj);
        if (b >= oldN) {
          ++k;
          return;
        }
        for (std::uint32_t m = old.start[a]; m < old.start[a + 1]; ++m) {
          if (old.neighbour[m] != b) continue;
          if (old.state[m] != 0) {
            const double sign = (oi == a) ? 1.0 : -1.0;
            list.tangential[k] = sign * old.tangential[m];
            list.state[k] = old.state[m];
            if (withRolling && oldRolling) list.rolling[k] = sign * old.rolling[m];
          }
          break;
        }
      }
      ++k;
    });
  }
  return list;
}

}  // namespace powdertwin::dem
