// SPDX-License-Identifier: Apache-2.0
// The force pass of one step, the engine's hot loop (its cost model: ForceLoopCost.h). Each
// thread takes its rows of the half list (PairForces), then finishes its own particles: pair
// buffers summed in thread order, gravity, air drag, walls (WallForces.h) and the final kick.
#include <omp.h>

#include <atomic>
#include <thread>
#include <variant>

#include "libdem/sim/ForceLoopCost.h"
#include "libdem/sim/PairForces.h"
#include "libdem/sim/Simulation.h"
#include "libdem/sim/WallForces.h"

namespace powdertwin::dem {

namespace {

// Spins until another thread has published `pass` (its pairs are done); yields now and then so
// that more threads than cores still make progress.
void awaitPass(const std::uint64_t& flag, std::uint64_t pass) {
  for (int spins = 0; std::atomic_ref<const std::uint64_t>(flag).load(std::memory_order_acquire) != pass; ++spins) {
    if (spins % 256 == 255) {
      std::this_thread::yield();
    } else {
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();  // lets the core's other thread run while this one spins
#endif
    }
  }
}

}  // namespace

template <bool Update>
void Simulation::computeForces() {
  if (anyRolling_) {
    if (anyCohesion_) forcesImpl<true, true, Update>();
    else forcesImpl<true, false, Update>();
  } else {
    if (anyCohesion_) forcesImpl<false, true, Update>();
    else forcesImpl<false, false, Update>();
  }
}

template <bool Rolling, bool Cohesion, bool Update>
void Simulation::forcesImpl() {
  const int nt = settings_.threads;
  const std::size_t n = particles_.size();
  ParticleSet& P = particles_;
  const double dt = settings_.timeStep;
  const double half = 0.5 * dt;
  const Vec3 g = settings_.gravity;
  const AirDrag drag = settings_.drag;
  const bool withDrag = drag.enabled();
  const double vmax2 = settings_.maxSpeed * settings_.maxSpeed;
  const auto nm = static_cast<std::size_t>(nMaterials_);
  const PairCoefficients* coeff = coeff_.data();
  const std::uint16_t* mat = P.material.data();
  std::vector<std::int64_t> bad(static_cast<std::size_t>(nt), -1);
  const PairModel pairModel{coeff, nMaterials_, uniformPair_ >= 0 ? coeff + uniformPair_ : nullptr, dt};
  if (nearWalls_.size() != n) {
    findWallCandidates();
    balanceThreads();
  }
  if constexpr (!Update) {
    std::fill(P.forceQuad.begin(), P.forceQuad.end(), Quad{});
    std::fill(P.torqueQuad.begin(), P.torqueQuad.end(), Quad{});
  }

  const std::uint64_t pass = ++forcePass_;

#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num();
    const auto tu = static_cast<std::size_t>(t);
    Quad* F = t == 0 ? P.forceQuad.data() : bufForce_[tu].data();
    Quad* M = t == 0 ? P.torqueQuad.data() : bufTorque_[tu].data();
    const std::uint32_t c0 = chunk_[tu], c1 = chunk_[tu + 1];
    // Everything is zero here: the first kick of step() clears the particles' forces as it
    // uses them, the per-particle pass below clears the other threads' buffers.

    // --- particle pairs (half list, this thread's rows) ---
    addPairForces<Rolling, Cohesion, Update>(P, list_, pairModel, c0, c1, F, M, pairScratch_[tu]);
    std::atomic_ref<std::uint64_t>(pairsDone_[tu].pass).store(pass, std::memory_order_release);

    // --- one pass per particle: sum (and clear) the pair buffers in thread order, body
    // forces, every wall, final kick ---
    std::vector<WallLoad>& L = bufLoads_[tu];
    for (auto& l : L) l = WallLoad{};
    const std::size_t nw = walls_.size();
    const double* invM = P.invMass.data();
    std::int64_t firstBad = -1;
    auto finish = [&](std::size_t i) {
      Vec3 f = P.force(i), m = P.torque(i);
      const Vec3 x = P.position(i), v = P.velocity(i), w = P.angularVelocity(i);
      const double r = P.radius(i), mass = P.mass(i);
      // Buffers of thread s hold entries below reach_[s] only (and this thread's particles all
      // lie at or above chunk_[s] for s <= t).
      for (std::size_t s = 1; s <= tu; ++s) {
        if (i < reach_[s]) {
          Quad& bf = bufForce_[s][i];
          Quad& bm = bufTorque_[s][i];
          f += bf.xyz();
          m += bm.xyz();
          bf = Quad{};  // ready for the next step
          bm = Quad{};
        }
      }
      f += mass * g;
      if (withDrag) f += airDragForce(drag, v, x, 2.0 * r);
      const std::uint8_t near = nearWalls_[i];
      for (std::size_t wi = 0; wi < nw; ++wi) {
        // Walls this particle cannot reach before the next list build are skipped (their
        // springs were cleared when the list was built).
        if (wi < kCandidateWalls && (near & (1u << wi)) == 0) continue;
        const Wall& wall = walls_[wi];
        if (const auto* mesh = std::get_if<TriangleMesh>(&wall.geometry)) {
          meshWallForces<Rolling, Cohesion, Update>(wall, *mesh, wallContacts_[wi], i, x, v, w, r, mass,
                                                    coeff[mat[i] * nm + static_cast<std::size_t>(wall.material)], dt,
                                                    f, m, L[wi]);
          continue;
        }
        const WallHit contact = touchWall(wall, x, r);
        WallContacts& store = wallContacts_[wi];
        Vec3& wt = store.tangential[i];
        std::uint8_t& ws = store.state[i];
        Vec3& wr = store.rolling[i];
        if (contact.hit) {
          const PairCoefficients& cf = coeff[mat[i] * nm + static_cast<std::size_t>(wall.material)];
          const bool live = ws != 0;
          const ContactHistory h{live ? toContact(wt) : CVec3{}, (ws & kContactSliding) != 0,
                                 live ? toContact(wr) : CVec3{}};
          const ContactOutput out = wallContact<Rolling, Cohesion, Update>(
              cf, wall.motion, contact.normal, contact.distance, contact.point, v, w, r, mass, h, dt);
          const Vec3 force = toVec3(out.force);
          f += force;
          m += toVec3(out.torqueI);
          addToLoad(L[wi], wall.motion, contact.point, force, toVec3(out.torqueJ));
          if constexpr (Update) {
            wt = toVec3(out.next.tangential);
            ws = out.next.sliding ? (kContactActive | kContactSliding) : kContactActive;
            wr = toVec3(out.next.rolling);
          }
        } else if constexpr (Update) {
          ws = 0;  // the springs are forgotten; their stale values are never read again
        }
      }
      P.force(i) = f;
      P.torque(i) = m;
      if constexpr (Update) {
        auto vel = P.velocity(i);
        auto spin = P.angularVelocity(i);
        vel += (half * invM[i]) * f;
        spin += (half * P.invInertia(i)) * m;
        if (!(vel.squaredNorm() <= vmax2) || !spin.allFinite()) {
          if (firstBad < 0 || static_cast<std::int64_t>(i) < firstBad) firstBad = static_cast<std::int64_t>(i);
        }
      }
    };
    // Particles that earlier threads' pairs reach come last, after those threads have
    // published their pairs; the rest need only this thread's own. Nothing here waits on a
    // later thread, so the waits cannot deadlock.
    std::uint32_t shared = c0;
    for (std::size_t s = 0; s < tu; ++s) shared = std::max(shared, std::min(reach_[s], c1));
    for (std::size_t i = shared; i < c1; ++i) finish(i);
    for (std::size_t s = 0; s < tu; ++s)
      if (reach_[s] > c0) awaitPass(pairsDone_[s].pass, pass);
    for (std::size_t i = c0; i < shared; ++i) finish(i);
    bad[tu] = firstBad;
  }

  for (std::size_t k = 0; k < walls_.size(); ++k) {
    WallLoad sum;
    for (int t = 0; t < nt; ++t) {
      sum.force += bufLoads_[static_cast<std::size_t>(t)][k].force;
      sum.torque += bufLoads_[static_cast<std::size_t>(t)][k].torque;
    }
    loads_[k] = sum;
  }
  for (std::int64_t b : bad)
    if (b >= 0) reportDivergence(static_cast<std::size_t>(b));
}

template void Simulation::computeForces<false>();
template void Simulation::computeForces<true>();

}  // namespace powdertwin::dem
