// SPDX-License-Identifier: Apache-2.0
#pragma once
// The particle-pair part of a force evaluation over a range of the half list's rows.
//
// Done in blocks of rows, in three passes per block, because the straightforward loop (test
// a listed pair, evaluate it if it touches) is dominated by mispredicted jumps: whether a
// listed pair touches is close to a coin toss (about 40 % do in a packed bed).
//   1. scan: every listed pair of the block is tested without a jump; the touching ones are
//      appended to a contact list, pairs that came apart get their state cleared.
//   2. gather + evaluate: the contacts' inputs are copied into lanes (one array per quantity)
//      and the contact law runs over them in one vector loop. Four contacts at a time, each
//      particle's Quads (x y z r, v m, w 1/I) are read with one load each and transposed into
//      the lanes in registers.
//   3. scatter: forces and torques are added to both particles in contact order (again four
//      contacts' lanes transposed back into Quads, added with one vector operation each), and
//      the new history is stored (so the result is the same for any block size).
// The transposes only move values: the numbers are the same as with one contact at a time,
// which the remainder of each block (and a compiler without vector types) takes.
#include <cstdint>
#include <vector>

#include "libdem/core/Material.h"
#include "libdem/core/ParticleSet.h"
#include "libdem/core/Vec3.h"
#include "libdem/neighbour/NeighbourList.h"

namespace powdertwin::dem {

// The contact coefficients the pair loop reads.
struct PairModel {
  const PairCoefficients* table = nullptr;    // materials x materials, row-major
  int materials = 0;
  const PairCoefficients* uniform = nullptr;  // set when every particle has the same material
  double timeStep = 0.0;
};

// Per-thread working memory of the pair loop, kept between steps.
class PairScratch {
 public:
  std::size_t memoryBytes() const { return lanes_.capacity() * sizeof(double) + index_.capacity() * 4; }

 private:
  template <bool, bool, bool>
  friend void addPairForces(const ParticleSet&, NeighbourList&, const PairModel&, std::uint32_t, std::uint32_t, Quad*,
                            Quad*, PairScratch&);
  std::vector<double> lanes_;
  std::vector<std::uint32_t> index_;
  void reserve();
};

// Adds the pair forces and torques of rows [rowBegin, rowEnd) to force/torque (indexed like the
// particles; the fourth entries stay zero) and, if Update, advances the pairs' contact history.
template <bool Rolling, bool Cohesion, bool Update>
void addPairForces(const ParticleSet& particles, NeighbourList& list, const PairModel& model, std::uint32_t rowBegin,
                   std::uint32_t rowEnd, Quad* force, Quad* torque, PairScratch& scratch);

}  // namespace powdertwin::dem
