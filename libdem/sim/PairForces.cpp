// SPDX-License-Identifier: Apache-2.0
#include "libdem/sim/PairForces.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "libdem/contact/ContactLaw.h"

namespace powdertwin::dem {

namespace {

// One lane per quantity a contact needs or produces.
enum Lane : std::size_t {
  // inputs
  kDx, kDy, kDz, kRi, kRj, kMi, kMj, kVx, kVy, kVz, kWix, kWiy, kWiz, kWjx, kWjy, kWjz,
  kTx, kTy, kTz, kSliding, kRx, kRy, kRz,
  kYoung, kShear, kDamping, kDampingRatio, kMuS, kMuD, kMuR, kRollModel, kCohesion,
  // outputs
  kFx, kFy, kFz, kMix, kMiy, kMiz, kMjx, kMjy, kMjz, kNx, kNy, kNz, kNewSliding, kNrx, kNry, kNrz,
  kLanes
};

// Listed pairs per block: about a hundred contacts, whose lanes (~45 kB) stay in L1/L2.
constexpr std::size_t kBlockPairs = 256;
constexpr std::size_t kStride = kBlockPairs + 8;  // a cache line of padding: lanes must not share L1 sets

// The coefficients of one contact as the vector loop sees them: doubles only, so that the
// compiler keeps them in registers (the rolling model travels as a number).
struct LanePair {
  double effectiveYoung, effectiveShear, dampingFactor, tangentialDampingRatio, staticFriction, dynamicFriction;
  double rollingFriction, rollingCode, cohesionEnergyDensity;
};

// The coordinates of a vector of Vec3 as one array of doubles (nullptr when empty: no element
// to take the address of).
template <class V>
auto flatCoordinates(V& v) -> decltype(v.data()->data()) {
  return v.empty() ? nullptr : v.data()->data();
}

inline RollingModel rollingModel(const LanePair& c) { return static_cast<RollingModel>(static_cast<int>(c.rollingCode)); }

}  // namespace

void PairScratch::reserve() {
  if (!lanes_.empty()) return;
  lanes_.assign(kLanes * kStride, 0.0);
  index_.assign(3 * kBlockPairs, 0);
}

template <bool Rolling, bool Cohesion, bool Update>
void addPairForces(const ParticleSet& P, NeighbourList& list, const PairModel& model, std::uint32_t rowBegin,
                   std::uint32_t rowEnd, Vec3* F, Vec3* M, PairScratch& scratch) {
  const double* X = flatCoordinates(P.position);
  const double* V = flatCoordinates(P.velocity);
  const double* W = flatCoordinates(P.angularVelocity);
  const double* rad = P.radius.data();
  const double* mass = P.mass.data();
  const std::uint16_t* mat = P.material.data();
  const std::uint32_t* start = list.start.data();
  const std::uint32_t* nb = list.neighbour.data();
  double* T = flatCoordinates(list.tangential);
  double* R = flatCoordinates(list.rolling);
  std::uint8_t* state = list.state.data();
  const PairCoefficients* coeff = model.table;
  const auto nm = static_cast<std::size_t>(model.materials);
  const double dt = model.timeStep;
  const bool uniform = model.uniform != nullptr;
  LanePair lanePair{};
  if (uniform) {
    const PairCoefficients& u = *model.uniform;
    lanePair = {u.effectiveYoung, u.effectiveShear, u.dampingFactor, u.tangentialDampingRatio, u.staticFriction,
                u.dynamicFriction, u.rollingFriction, static_cast<double>(u.rolling), u.cohesionEnergyDensity};
  }
  scratch.reserve();
  std::uint32_t* cK = scratch.index_.data();
  std::uint32_t* cI = cK + kBlockPairs;
  std::uint32_t* cJ = cI + kBlockPairs;
  double* L = scratch.lanes_.data();
  const auto lane = [L](Lane l) { return L + l * kStride; };

  std::uint32_t i = rowBegin;
  std::uint32_t k = start[rowBegin];
  const std::uint32_t kStop = start[rowEnd];
  while (k < kStop) {
    // 1. scan the next kBlockPairs listed pairs (a long row may span blocks)
    const std::uint32_t kBlockEnd = std::min<std::uint32_t>(kStop, k + static_cast<std::uint32_t>(kBlockPairs));
    int nc = 0;
    while (k < kBlockEnd) {
      while (start[i + 1] <= k) ++i;
      const double xi = X[3 * i], yi = X[3 * i + 1], zi = X[3 * i + 2], ri = rad[i];
      const std::uint32_t kEnd = std::min(start[i + 1], kBlockEnd);
      for (; k < kEnd; ++k) {
        const std::uint32_t j = nb[k];
        const double dx = xi - X[3 * j], dy = yi - X[3 * j + 1], dz = zi - X[3 * j + 2];
        const double rs = ri + rad[j];
        const int touch = dx * dx + dy * dy + dz * dz < rs * rs;
        cK[nc] = k;
        cI[nc] = i;
        cJ[nc] = j;
        nc += touch;
        // The spring of a touching pair is read in the gather below: ask for it now.
        __builtin_prefetch(T + 3 * k);
        // A pair that came apart forgets its springs: the cleared state says so, and the stale
        // spring values are never read again.
        if constexpr (Update) state[k] = static_cast<std::uint8_t>(state[k] & -touch);
      }
    }

    // 2a. gather
    for (int c = 0; c < nc; ++c) {
      const std::uint32_t q = cK[c], a = cI[c], b = cJ[c];
      const bool live = state[q] != 0;
      lane(kDx)[c] = X[3 * a] - X[3 * b];
      lane(kDy)[c] = X[3 * a + 1] - X[3 * b + 1];
      lane(kDz)[c] = X[3 * a + 2] - X[3 * b + 2];
      lane(kRi)[c] = rad[a];
      lane(kRj)[c] = rad[b];
      lane(kMi)[c] = mass[a];
      lane(kMj)[c] = mass[b];
      lane(kVx)[c] = V[3 * a] - V[3 * b];
      lane(kVy)[c] = V[3 * a + 1] - V[3 * b + 1];
      lane(kVz)[c] = V[3 * a + 2] - V[3 * b + 2];
      lane(kWix)[c] = W[3 * a];
      lane(kWiy)[c] = W[3 * a + 1];
      lane(kWiz)[c] = W[3 * a + 2];
      lane(kWjx)[c] = W[3 * b];
      lane(kWjy)[c] = W[3 * b + 1];
      lane(kWjz)[c] = W[3 * b + 2];
      lane(kTx)[c] = live ? T[3 * q] : 0.0;
      lane(kTy)[c] = live ? T[3 * q + 1] : 0.0;
      lane(kTz)[c] = live ? T[3 * q + 2] : 0.0;
      lane(kSliding)[c] = (state[q] & kContactSliding) != 0 ? 1.0 : 0.0;
      if constexpr (Rolling) {
        lane(kRx)[c] = live && R ? R[3 * q] : 0.0;
        lane(kRy)[c] = live && R ? R[3 * q + 1] : 0.0;
        lane(kRz)[c] = live && R ? R[3 * q + 2] : 0.0;
      }
      if (uniform) continue;  // the coefficients are constants of the vector loop
      const PairCoefficients& cf = coeff[mat[a] * nm + mat[b]];
      lane(kYoung)[c] = cf.effectiveYoung;
      lane(kShear)[c] = cf.effectiveShear;
      lane(kDamping)[c] = cf.dampingFactor;
      lane(kDampingRatio)[c] = cf.tangentialDampingRatio;
      lane(kMuS)[c] = cf.staticFriction;
      lane(kMuD)[c] = cf.dynamicFriction;
      if constexpr (Rolling) {
        lane(kMuR)[c] = cf.rollingFriction;
        lane(kRollModel)[c] = static_cast<double>(cf.rolling);
      }
      if constexpr (Cohesion) lane(kCohesion)[c] = cf.cohesionEnergyDensity;
    }

    // 2b. evaluate, one contact per lane
    const auto v3 = [&](Lane x, int c) { return CVec3{lane(x)[c], lane(static_cast<Lane>(x + 1))[c], lane(static_cast<Lane>(x + 2))[c]}; };
    const auto put = [&](Lane x, int c, CVec3 v) {
      lane(x)[c] = v.x;
      lane(static_cast<Lane>(x + 1))[c] = v.y;
      lane(static_cast<Lane>(x + 2))[c] = v.z;
    };
    const auto evaluate = [&](auto uniformTag) {
      constexpr bool kUniform = decltype(uniformTag)::value;
#pragma GCC ivdep
      for (int c = 0; c < nc; ++c) {
        const CVec3 d = v3(kDx, c);
        const double ri = lane(kRi)[c], rj = lane(kRj)[c], mi = lane(kMi)[c], mj = lane(kMj)[c];
        const double dist = std::sqrt(squaredNorm(d));
        const double rs = ri + rj;
        const double overlap = rs - dist;
        LanePair cf = lanePair;
        if constexpr (!kUniform) {
          cf = {lane(kYoung)[c], lane(kShear)[c], lane(kDamping)[c], lane(kDampingRatio)[c], lane(kMuS)[c],
                lane(kMuD)[c], 0.0, 0.0, 0.0};
          if constexpr (Rolling) {
            cf.rollingFriction = lane(kMuR)[c];
            cf.rollingCode = lane(kRollModel)[c];
          }
          if constexpr (Cohesion) cf.cohesionEnergyDensity = lane(kCohesion)[c];
        }
        const double effRadius = ri * rj / rs;
        ContactInput in{(1.0 / dist) * d,
                        overlap,
                        effRadius,
                        mi * mj / (mi + mj),
                        ri - 0.5 * overlap,
                        rj - 0.5 * overlap,
                        v3(kVx, c),
                        v3(kWix, c),
                        v3(kWjx, c),
                        0.0,
                        1.0};
        if constexpr (Cohesion) in.cohesionArea = pairContactArea(dist, ri, rj);
        const ContactHistory h{v3(kTx, c), lane(kSliding)[c] != 0.0, Rolling ? v3(kRx, c) : CVec3{}};
        const ContactOutput out = evaluateContact<Rolling, Cohesion, Update>(cf, in, h, dt);
        put(kFx, c, out.force);
        put(kMix, c, out.torqueI);
        put(kMjx, c, out.torqueJ);
        put(kNx, c, out.next.tangential);
        lane(kNewSliding)[c] = out.next.sliding ? 1.0 : 0.0;
        if constexpr (Rolling) put(kNrx, c, out.next.rolling);
      }
    };
    if (uniform) evaluate(std::true_type{});
    else evaluate(std::false_type{});

    // 3. scatter, in contact order
    for (int c = 0; c < nc; ++c) {
      const std::uint32_t q = cK[c], a = cI[c], b = cJ[c];
      const Vec3 f(lane(kFx)[c], lane(kFy)[c], lane(kFz)[c]);
      F[a] += f;
      F[b] -= f;
      M[a] += Vec3(lane(kMix)[c], lane(kMiy)[c], lane(kMiz)[c]);
      M[b] += Vec3(lane(kMjx)[c], lane(kMjy)[c], lane(kMjz)[c]);
      if constexpr (Update) {
        T[3 * q] = lane(kNx)[c];
        T[3 * q + 1] = lane(kNy)[c];
        T[3 * q + 2] = lane(kNz)[c];
        state[q] = lane(kNewSliding)[c] != 0.0 ? (kContactActive | kContactSliding) : kContactActive;
        if constexpr (Rolling) {
          if (R) {
            R[3 * q] = lane(kNrx)[c];
            R[3 * q + 1] = lane(kNry)[c];
            R[3 * q + 2] = lane(kNrz)[c];
          }
        }
      }
    }
  }
}

#define POWDERTWIN_PAIR_FORCES(R, C, U)                                                                            \
  template void addPairForces<R, C, U>(const ParticleSet&, NeighbourList&, const PairModel&, std::uint32_t,    \
                                       std::uint32_t, Vec3*, Vec3*, PairScratch&);
POWDERTWIN_PAIR_FORCES(false, false, false)
POWDERTWIN_PAIR_FORCES(false, false, true)
POWDERTWIN_PAIR_FORCES(false, true, false)
POWDERTWIN_PAIR_FORCES(false, true, true)
POWDERTWIN_PAIR_FORCES(true, false, false)
POWDERTWIN_PAIR_FORCES(true, false, true)
POWDERTWIN_PAIR_FORCES(true, true, false)
POWDERTWIN_PAIR_FORCES(true, true, true)
#undef POWDERTWIN_PAIR_FORCES

}  // namespace powdertwin::dem
