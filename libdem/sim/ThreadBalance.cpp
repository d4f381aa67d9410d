// SPDX-License-Identifier: Apache-2.0
// The threads' share of the force pass: one contiguous range of particles (and their list rows)
// per thread, of about equal cost by the cost model of ForceLoopCost.h.
#include "libdem/sim/Simulation.h"

#include <bit>

#include "libdem/sim/ForceLoopCost.h"

namespace powdertwin::dem {

namespace {

// Boundaries (t + 1 of them) splitting the items [0, n) into t contiguous chunks of about equal
// total cost.
template <class Cost>
std::vector<std::uint32_t> splitByCost(std::uint32_t n, int t, Cost cost) {
  std::vector<std::uint32_t> bounds(static_cast<std::size_t>(t) + 1, n);
  bounds[0] = 0;
  if (t == 1) return bounds;
  double total = 0.0;
  for (std::uint32_t i = 0; i < n; ++i) total += cost(i);
  double sum = 0.0;
  std::uint32_t i = 0;
  for (int k = 1; k < t; ++k) {
    const double target = total * k / t;
    while (i < n && sum < target) sum += cost(i++);
    bounds[static_cast<std::size_t>(k)] = i;
  }
  return bounds;
}

}  // namespace

void Simulation::balanceThreads() {
  const int t = settings_.threads;
  const auto tu = static_cast<std::size_t>(t);
  const auto n = static_cast<std::uint32_t>(particles_.size());
  const bool listed = list_.start.size() == n + 1;
  const bool candidates = nearWalls_.size() == n;
  // One split serves the pairs and the per-particle pass, so that a thread's surplus in one
  // makes up for a shortfall in the other. Costs are in units of one listed pair: a particle's
  // own pass (sums, body forces, kick) and each wall it may reach cost a few of them.
  chunk_ = splitByCost(n, t, [&](std::uint32_t i) {
    return kParticleCost + (listed ? list_.start[i + 1] - list_.start[i] : 0.0) +
           (candidates ? kWallCost * std::popcount(nearWalls_[i]) : 0.0);
  });
  reach_.assign(tu, 0);
  for (std::size_t k = 0; k < tu; ++k) {
    std::uint32_t r = chunk_[k + 1];
    if (listed)
      for (std::uint32_t p = list_.start[chunk_[k]]; p < list_.start[chunk_[k + 1]]; ++p)
        r = std::max(r, list_.neighbour[p] + 1);
    reach_[k] = r;
  }
  if (pairsDone_.size() != tu) pairsDone_.assign(tu, PairsDone{});
  bufForce_.resize(tu);
  bufTorque_.resize(tu);
  bufLoads_.resize(tu);
  pairScratch_.resize(tu);
  // Thread 0 adds its pair forces straight into the particles' force arrays; the others get
  // buffers of their own.
  for (std::size_t k = 0; k < tu; ++k) {
    const std::size_t size = k == 0 ? 0 : n;
    bufForce_[k].resize(size, Quad{});
    bufTorque_[k].resize(size, Quad{});
    bufLoads_[k].resize(walls_.size());
  }
}

}  // namespace powdertwin::dem
