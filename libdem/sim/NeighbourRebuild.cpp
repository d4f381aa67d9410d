// SPDX-License-Identifier: Apache-2.0
// The neighbour rebuild: particles re-sorted by cell (their wall springs permuted with them),
// the half list built with its contact history carried over, the walls each particle may reach
// before the next build, and the threads' split of the new list.
#include "libdem/sim/Simulation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "libdem/core/Errors.h"
#include "libdem/neighbour/CellGrid.h"

namespace powdertwin::dem {

namespace {

// permuteArray for `width` consecutive entries per particle.
template <class T>
void permuteBlocks(std::vector<T>& a, const std::vector<std::uint32_t>& newToOld, std::size_t width,
                   std::vector<T>& scratch) {
  if (width == 1) {
    permuteArray(a, newToOld, scratch);
    return;
  }
  scratch.resize(a.size());
  for (std::size_t k = 0; k < newToOld.size(); ++k)
    std::copy_n(a.begin() + static_cast<std::ptrdiff_t>(newToOld[k] * width), width,
                scratch.begin() + static_cast<std::ptrdiff_t>(k * width));
  a.swap(scratch);
}


}  // namespace

void Simulation::rebuild() {
  double rmax = 0.0;
  for (const Quad& q : particles_.positionRadius) rmax = std::max(rmax, q.w());
  // The cell grid spans every particle: one that is nowhere (NaN) or astronomically far (a state
  // read from a corrupt checkpoint, a blow-up below the speed limit's notice) would make a grid
  // of no finite size. Stop the run and name it instead.
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (!(particles_.position(i).cwiseAbs().maxCoeff() < 1e150)) {
      std::ostringstream s;
      s.precision(4);
      const Vec3& x = particles_.position(i);
      s << "run stopped at step " << step_ << " (t = " << time_ << " s): particle " << particles_.id[i]
        << " is at (" << x.x() << ", " << x.y() << ", " << x.z() << ") m, outside any geometry";
      throw DivergenceError(s.str(), step_, particles_.id[i]);
    }
  std::vector<std::uint32_t> newToOld;
  const CellGrid grid = makeCellGrid(particles_.positionRadius, 2.0 * rmax + settings_.skin, newToOld);
  bool identity = true;
  for (std::size_t k = 0; k < newToOld.size() && identity; ++k) identity = newToOld[k] == k;
  if (!identity) {
    particles_.permute(newToOld);
    std::vector<Vec3> sv;
    std::vector<std::uint8_t> sb;
    std::vector<MeshFeatureKey> sk;
    for (WallContacts& c : wallContacts_) {
      const auto k = static_cast<std::size_t>(c.perParticle);
      permuteBlocks(c.tangential, newToOld, k, sv);
      permuteBlocks(c.state, newToOld, k, sb);
      permuteBlocks(c.rolling, newToOld, k, sv);
      if (!c.feature.empty()) permuteBlocks(c.feature, newToOld, k, sk);
    }
  }
  list_ = buildNeighbourList(grid, particles_.positionRadius, settings_.skin, settings_.threads,
                             list_, newToOld, anyEpsd2_);
  reference_.resize(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) reference_[i] = particles_.position(i);
  ++builds_;
  findWallCandidates();
  balanceThreads();
}

void Simulation::findWallCandidates() {
  const std::size_t n = particles_.size();
  nearWalls_.assign(n, 0);
  wallTravel_.assign(walls_.size(), 0.0);
  const double reach = settings_.skin;
  for (std::size_t w = 0; w < walls_.size() && w < kCandidateWalls; ++w) {
    const auto bit = static_cast<std::uint8_t>(1u << w);
    for (std::size_t i = 0; i < n; ++i) {
      if (touchWall(walls_[w], particles_.position(i), particles_.radius(i) + reach).hit) {
        nearWalls_[i] |= bit;
      } else {
        wallContacts_[w].forget(i);  // out of reach: no live spring
      }
    }
  }
}

}  // namespace powdertwin::dem
