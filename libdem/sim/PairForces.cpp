// SPDX-License-Identifier: Apache-2.0
#include "libdem/sim/PairForces.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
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

// x where mask is all ones, +0 where it is zero.
inline double masked(double x, std::uint64_t mask) { return std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) & mask); }

// Four doubles as one value (the GCC and Clang vector extension): one 256-bit register where the
// target has AVX, two SSE2 registers or four scalars elsewhere. Only loads, stores, shuffles and
// lane-wise + and - are used, so every target computes the same numbers.
using D4 = double __attribute__((vector_size(32)));

[[gnu::always_inline]] inline D4 load(const double* p) {
  D4 r;
  std::memcpy(&r, p, sizeof r);
  return r;
}
[[gnu::always_inline]] inline void store(double* p, const D4& r) { std::memcpy(p, &r, sizeof r); }

// Rows to columns: a, b, c, d hold four Quads; afterwards a holds their first entries, b their
// second, c their third, d their fourth.
[[gnu::always_inline]] inline void transpose(D4& a, D4& b, D4& c, D4& d) {
  const D4 ab0 = __builtin_shufflevector(a, b, 0, 4, 2, 6);  // a0 b0 a2 b2
  const D4 ab1 = __builtin_shufflevector(a, b, 1, 5, 3, 7);  // a1 b1 a3 b3
  const D4 cd0 = __builtin_shufflevector(c, d, 0, 4, 2, 6);
  const D4 cd1 = __builtin_shufflevector(c, d, 1, 5, 3, 7);
  a = __builtin_shufflevector(ab0, cd0, 0, 1, 4, 5);
  b = __builtin_shufflevector(ab1, cd1, 0, 1, 4, 5);
  c = __builtin_shufflevector(ab0, cd0, 2, 3, 6, 7);
  d = __builtin_shufflevector(ab1, cd1, 2, 3, 6, 7);
}

// The Quads q[idx[0..3]] transposed: out[0] their x, out[1] y, out[2] z, out[3] w.
[[gnu::always_inline]] inline void gather4(const Quad* q, const std::uint32_t* idx, D4 out[4]) {
  out[0] = load(q[idx[0]].v);
  out[1] = load(q[idx[1]].v);
  out[2] = load(q[idx[2]].v);
  out[3] = load(q[idx[3]].v);
  transpose(out[0], out[1], out[2], out[3]);
}

}  // namespace

void PairScratch::reserve() {
  if (!lanes_.empty()) return;
  lanes_.assign(kLanes * kStride, 0.0);
  index_.assign(3 * kBlockPairs, 0);
}

template <bool Rolling, bool Cohesion, bool Update>
void addPairForces(const ParticleSet& P, NeighbourList& list, const PairModel& model, std::uint32_t rowBegin,
                   std::uint32_t rowEnd, Quad* F, Quad* M, PairScratch& scratch) {
  const Quad* XR = P.positionRadius.data();
  const Quad* VM = P.velocityMass.data();
  const Quad* WI = P.spinInverseInertia.data();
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
      const double xi = XR[i].v[0], yi = XR[i].v[1], zi = XR[i].v[2], ri = XR[i].v[3];
      const std::uint32_t kEnd = std::min(start[i + 1], kBlockEnd);
      for (; k < kEnd; ++k) {
        const std::uint32_t j = nb[k];
        const Quad& xj = XR[j];
        const double dx = xi - xj.v[0], dy = yi - xj.v[1], dz = zi - xj.v[2];
        const double rs = ri + xj.v[3];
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

    // 2a. gather: the particles' quantities, four contacts at a time
    int c4 = 0;
    for (; c4 + 4 <= nc; c4 += 4) {
      D4 a[4], b[4];
      gather4(XR, cI + c4, a);
      gather4(XR, cJ + c4, b);
      store(lane(kDx) + c4, a[0] - b[0]);
      store(lane(kDy) + c4, a[1] - b[1]);
      store(lane(kDz) + c4, a[2] - b[2]);
      store(lane(kRi) + c4, a[3]);
      store(lane(kRj) + c4, b[3]);
      gather4(VM, cI + c4, a);
      gather4(VM, cJ + c4, b);
      store(lane(kVx) + c4, a[0] - b[0]);
      store(lane(kVy) + c4, a[1] - b[1]);
      store(lane(kVz) + c4, a[2] - b[2]);
      store(lane(kMi) + c4, a[3]);
      store(lane(kMj) + c4, b[3]);
      gather4(WI, cI + c4, a);
      gather4(WI, cJ + c4, b);
      store(lane(kWix) + c4, a[0]);
      store(lane(kWiy) + c4, a[1]);
      store(lane(kWiz) + c4, a[2]);
      store(lane(kWjx) + c4, b[0]);
      store(lane(kWjy) + c4, b[1]);
      store(lane(kWjz) + c4, b[2]);
    }
    for (int c = c4; c < nc; ++c) {
      const std::uint32_t a = cI[c], b = cJ[c];
      lane(kDx)[c] = XR[a].v[0] - XR[b].v[0];
      lane(kDy)[c] = XR[a].v[1] - XR[b].v[1];
      lane(kDz)[c] = XR[a].v[2] - XR[b].v[2];
      lane(kRi)[c] = XR[a].v[3];
      lane(kRj)[c] = XR[b].v[3];
      lane(kVx)[c] = VM[a].v[0] - VM[b].v[0];
      lane(kVy)[c] = VM[a].v[1] - VM[b].v[1];
      lane(kVz)[c] = VM[a].v[2] - VM[b].v[2];
      lane(kMi)[c] = VM[a].v[3];
      lane(kMj)[c] = VM[b].v[3];
      lane(kWix)[c] = WI[a].v[0];
      lane(kWiy)[c] = WI[a].v[1];
      lane(kWiz)[c] = WI[a].v[2];
      lane(kWjx)[c] = WI[b].v[0];
      lane(kWjy)[c] = WI[b].v[1];
      lane(kWjz)[c] = WI[b].v[2];
    }
    // ... and each contact's history and coefficients
    for (int c = 0; c < nc; ++c) {
      const std::uint32_t q = cK[c], a = cI[c], b = cJ[c];
      // Without jumps: whether a contact is new and whether it slides are close to coin
      // tosses. A new contact's springs (stale values) are masked to +0.
      const std::uint64_t live = std::uint64_t{0} - static_cast<std::uint64_t>(state[q] != 0);
      lane(kTx)[c] = masked(T[3 * q], live);
      lane(kTy)[c] = masked(T[3 * q + 1], live);
      lane(kTz)[c] = masked(T[3 * q + 2], live);
      static_assert(kContactSliding == 2);
      lane(kSliding)[c] = static_cast<double>((state[q] & kContactSliding) >> 1);
      if constexpr (Rolling) {
        lane(kRx)[c] = R ? masked(R[3 * q], live) : 0.0;
        lane(kRy)[c] = R ? masked(R[3 * q + 1], live) : 0.0;
        lane(kRz)[c] = R ? masked(R[3 * q + 2], live) : 0.0;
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

    // 3. scatter, in contact order: four contacts' lanes back into Quads (fourth entry 0)
    const D4 zero = {0.0, 0.0, 0.0, 0.0};
    for (int c = 0; c + 4 <= nc; c += 4) {
      D4 f[4] = {load(lane(kFx) + c), load(lane(kFy) + c), load(lane(kFz) + c), zero};
      D4 mi[4] = {load(lane(kMix) + c), load(lane(kMiy) + c), load(lane(kMiz) + c), zero};
      D4 mj[4] = {load(lane(kMjx) + c), load(lane(kMjy) + c), load(lane(kMjz) + c), zero};
      transpose(f[0], f[1], f[2], f[3]);
      transpose(mi[0], mi[1], mi[2], mi[3]);
      transpose(mj[0], mj[1], mj[2], mj[3]);
      for (int u = 0; u < 4; ++u) {
        double* fa = F[cI[c + u]].v;
        double* fb = F[cJ[c + u]].v;
        store(fa, load(fa) + f[u]);
        store(fb, load(fb) - f[u]);
        double* ma = M[cI[c + u]].v;
        double* mb = M[cJ[c + u]].v;
        store(ma, load(ma) + mi[u]);
        store(mb, load(mb) + mj[u]);
      }
    }
    for (int c = nc - nc % 4; c < nc; ++c) {
      double* fa = F[cI[c]].v;
      double* fb = F[cJ[c]].v;
      double* ma = M[cI[c]].v;
      double* mb = M[cJ[c]].v;
      for (int d = 0; d < 3; ++d) {
        const double fd = lane(static_cast<Lane>(kFx + d))[c];
        fa[d] += fd;
        fb[d] -= fd;
        ma[d] += lane(static_cast<Lane>(kMix + d))[c];
        mb[d] += lane(static_cast<Lane>(kMjx + d))[c];
      }
    }
    for (int c = 0; c < nc; ++c) {
      const std::uint32_t q = cK[c];
      if constexpr (Update) {
        T[3 * q] = lane(kNx)[c];
        T[3 * q + 1] = lane(kNy)[c];
        T[3 * q + 2] = lane(kNz)[c];
        // kNewSliding is exactly 0 or 1: the state byte without a jump.
        state[q] = static_cast<std::uint8_t>(kContactActive + kContactSliding * static_cast<int>(lane(kNewSliding)[c]));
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
                                       std::uint32_t, Quad*, Quad*, PairScratch&);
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
