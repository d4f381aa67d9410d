// SPDX-License-Identifier: Apache-2.0
#pragma once
// The force of a wall on a particle: one contact with a plane or cylinder, and every contact
// with a mesh (each with its own springs). Used by the force pass (ForceLoop.cpp).
#include <algorithm>

#include "libdem/contact/ContactLaw.h"
#include "libdem/sim/WallContacts.h"
#include "libdem/walls/Wall.h"

namespace powdertwin::dem {

// One particle-wall contact at wall point c (normal nrm from the wall to the centre, centre at
// distance dist); the wall moves at v + omega x (c - origin) there.
template <bool Rolling, bool Cohesion, bool Update>
inline ContactOutput wallContact(const PairCoefficients& cf, const WallMotion& motion, const Vec3& nrm, double dist,
                                 const Vec3& c, const Vec3& v, const Vec3& w, double r, double mass,
                                 const ContactHistory& h, double dt) {
  const Vec3 vw = motion.velocity + motion.angularVelocity.cross(c - motion.origin);
  // The lever is r - delta/2 as for a pair (LIGGGHTS 3.8 takes it so at walls too).
  const double overlap = r - dist, lever = r - 0.5 * overlap;
  ContactInput in{toContact(nrm), overlap, r, mass, lever, 0.0, toContact(v - vw), toContact(w), CVec3{}, 0.0, 1.0};
  if constexpr (Cohesion) in.cohesionArea = wallContactArea(r, dist);
  if constexpr (Rolling) in.rollingSpinScale = lever / dist;
  return evaluateContact<Rolling, Cohesion, Update>(cf, in, h, dt);
}

inline void addToLoad(WallLoad& load, const WallMotion& motion, const Vec3& c, const Vec3& force, const Vec3& torqueJ) {
  load.force -= force;
  load.torque += (c - motion.origin).cross(-force) + torqueJ;
}

// Every contact of particle i with a mesh wall, each with its own springs. A contact keeps the
// slot history of the same face, edge or vertex from the last step, or else of one it may have
// moved on from (e.g. over an edge onto the next face), so its spring does not jump.
// Kept out of line: the fast path (planes and cylinders) does not carry its code.
template <bool Rolling, bool Cohesion, bool Update>
[[gnu::noinline]] void meshWallForces(const Wall& wall, const TriangleMesh& mesh, WallContacts& wc, std::size_t i,
                                      const Vec3& x, const Vec3& v, const Vec3& w, double r, double mass,
                                      const PairCoefficients& cf, double dt, Vec3& f, Vec3& m, WallLoad& load) {
  constexpr int K = kMaxMeshContacts;
  const std::size_t base = i * static_cast<std::size_t>(K);
  std::uint8_t* state = wc.state.data() + base;
  MeshContact hit[K];
  const int nh = meshContacts(mesh, x, r, hit);
  if (nh == 0) {
    if constexpr (Update) std::fill_n(state, K, std::uint8_t{0});
    return;
  }
  const MeshFeatureKey* key = wc.feature.data() + base;
  Vec3* tangential = wc.tangential.data() + base;
  Vec3* rolling = wc.rolling.data() + base;
  int from[K];
  bool taken[K] = {};
  for (int h = 0; h < nh; ++h) {
    from[h] = -1;
    for (int k = 0; k < K && from[h] < 0; ++k)
      if (state[k] != 0 && !taken[k] && key[k] == hit[h].feature) from[h] = k;
    if (from[h] >= 0) taken[from[h]] = true;
  }
  for (int h = 0; h < nh; ++h) {
    for (int k = 0; k < K && from[h] < 0; ++k)
      if (state[k] != 0 && !taken[k] && meshContactMovesOn(*mesh.topology, key[k], hit[h].feature)) from[h] = k;
    if (from[h] >= 0) taken[from[h]] = true;
  }
  ContactHistory next[K];
  for (int h = 0; h < nh; ++h) {
    const int k = from[h];
    const ContactHistory hist = k >= 0 ? ContactHistory{toContact(tangential[k]), (state[k] & kContactSliding) != 0,
                                                        toContact(rolling[k])}
                                       : ContactHistory{};
    const ContactOutput out = wallContact<Rolling, Cohesion, Update>(cf, wall.motion, hit[h].normal,
                                                                     hit[h].distance, hit[h].point, v, w, r, mass,
                                                                     hist, dt);
    const Vec3 force = toVec3(out.force);
    f += force;
    m += toVec3(out.torqueI);
    addToLoad(load, wall.motion, hit[h].point, force, toVec3(out.torqueJ));
    next[h] = out.next;
  }
  if constexpr (Update) {
    MeshFeatureKey* slotKey = wc.feature.data() + base;
    for (int h = 0; h < nh; ++h) {
      slotKey[h] = hit[h].feature;
      tangential[h] = toVec3(next[h].tangential);
      rolling[h] = toVec3(next[h].rolling);
      state[h] = next[h].sliding ? (kContactActive | kContactSliding) : kContactActive;
    }
    std::fill(state + nh, state + K, std::uint8_t{0});
  }
}


}  // namespace powdertwin::dem
