// SPDX-License-Identifier: Apache-2.0
#include "libdem/sim/Simulation.h"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <sstream>
#include <thread>
#include <variant>

#include "libdem/contact/ContactLaw.h"
#include "libdem/core/Errors.h"
#include "libdem/core/RayleighTimeStep.h"
#include "libdem/neighbour/CellGrid.h"
#include "libdem/sim/PairForces.h"

namespace powdertwin::dem {

void WallContacts::resize(std::size_t particles) {
  const std::size_t n = particles * static_cast<std::size_t>(perParticle);
  tangential.resize(n, Vec3::Zero());
  state.resize(n, 0);
  rolling.resize(n, Vec3::Zero());
  if (perParticle > 1) feature.resize(n, 0);
}

void WallContacts::forget(std::size_t particle) {
  const auto k = static_cast<std::size_t>(perParticle);
  std::fill_n(state.begin() + static_cast<std::ptrdiff_t>(particle * k), k, std::uint8_t{0});
}

std::size_t WallContacts::memoryBytes() const {
  return (tangential.capacity() + rolling.capacity()) * sizeof(Vec3) + state.capacity() +
         feature.capacity() * sizeof(MeshFeatureKey);
}

Simulation::Simulation(MaterialTable materials, SimulationSettings settings)
    : materials_(std::move(materials)), settings_(std::move(settings)) {
  const auto& s = settings_;
  if (!std::isfinite(s.timeStep) || !(s.timeStep > 0.0))
    throw ParameterError("time step must be a positive number of seconds");
  if (!std::isfinite(s.maxRayleighFraction) || !(s.maxRayleighFraction > 0.0))
    throw ParameterError("allowed fraction of the Rayleigh time must be positive");
  if (!s.gravity.allFinite()) throw ParameterError("gravity is not finite");
  if (!std::isfinite(s.skin) || !(s.skin > 0.0)) throw ParameterError("neighbour skin must be positive (m)");
  if (s.threads < 1) throw ParameterError("thread count must be at least 1");
  if (!(s.maxSpeed > 0.0)) throw ParameterError("runaway speed limit must be positive (m/s)");
  validate(s.drag);
}

std::int64_t Simulation::addParticle(const Vec3& x, double r, int material, const Vec3& v, const Vec3& w) {
  if (!x.allFinite() || !v.allFinite() || !w.allFinite())
    throw ParameterError("particle " + std::to_string(particles_.size()) + ": position or velocity is not finite");
  if (!std::isfinite(r) || !(r > 0.0))
    throw ParameterError("particle " + std::to_string(particles_.size()) + ": radius must be positive");
  if (material < 0 || material >= materials_.size())
    throw ParameterError("particle " + std::to_string(particles_.size()) + ": unknown material index " +
                         std::to_string(material));
  const auto pid = static_cast<std::int64_t>(particles_.size());
  particles_.add(pid, material, r, materials_.material(material).density, x, v, w);
  for (auto& c : wallContacts_) c.resize(particles_.size());
  ready_ = false;
  needRebuild_ = true;
  return pid;
}

int Simulation::addWall(Wall w) {
  if (w.material < 0 || w.material >= materials_.size())
    throw ParameterError("wall '" + w.name + "': unknown material index " + std::to_string(w.material));
  validate(w);
  WallContacts contacts;
  contacts.perParticle = std::holds_alternative<TriangleMesh>(w.geometry) ? kMaxMeshContacts : 1;
  contacts.resize(particles_.size());
  walls_.push_back(std::move(w));
  loads_.emplace_back();
  wallContacts_.push_back(std::move(contacts));
  wallSweep_.push_back(-1.0);
  nearWalls_.clear();
  ready_ = false;
  return static_cast<int>(walls_.size()) - 1;
}

void Simulation::setWallMotion(int index, const WallMotion& motion) {
  Wall& w = walls_.at(static_cast<std::size_t>(index));
  Wall probe = w;
  probe.motion = motion;
  validate(probe);
  w.motion = motion;
  wallSweep_[static_cast<std::size_t>(index)] = -1.0;  // the origin may have moved
}

void Simulation::setWallControl(int index, const ForceControl& control) {
  Wall& w = walls_.at(static_cast<std::size_t>(index));
  Wall probe = w;
  probe.control = control;
  validate(probe);
  w.control = control;
}

namespace {
// Moves a wall's geometry and its motion origin by d (a mesh keeps its frame and only changes pose).
void shiftGeometry(Wall& w, const Vec3& d) {
  w.motion.origin += d;
  std::visit(
      [&](auto& geo) {
        using G = std::decay_t<decltype(geo)>;
        if constexpr (std::is_same_v<G, PlaneWall>) geo.point += d;
        else if constexpr (std::is_same_v<G, CylinderWall>) geo.axisPoint += d;
        else geo.pose.shift(d);
      },
      w.geometry);
}
}  // namespace

void Simulation::shiftWall(int index, const Vec3& d) {
  if (!d.allFinite()) throw ParameterError("shiftWall: the displacement must be finite");
  Wall& w = walls_.at(static_cast<std::size_t>(index));
  shiftGeometry(w, d);
  resetWallHistory(index);
  wallSweep_[static_cast<std::size_t>(index)] = -1.0;
  needRebuild_ = true;
  ready_ = false;  // forces and loads of the new position before the next step
}

void Simulation::resetWallHistory(int index) {
  WallContacts& c = wallContacts_.at(static_cast<std::size_t>(index));
  std::fill(c.tangential.begin(), c.tangential.end(), Vec3::Zero());
  std::fill(c.state.begin(), c.state.end(), 0);
  std::fill(c.rolling.begin(), c.rolling.end(), Vec3::Zero());
}

int Simulation::wallContactCount(int index, std::int64_t id) const {
  const WallContacts& c = wallContacts_.at(static_cast<std::size_t>(index));
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (particles_.id[i] == id) {
      int live = 0;
      const auto width = static_cast<std::size_t>(c.perParticle);
      for (std::size_t k = 0; k < width; ++k) live += c.state[i * width + k] != 0;
      return live;
    }
  throw ParameterError("no particle with id " + std::to_string(id));
}

void Simulation::setAirDrag(const AirDrag& drag) {
  validate(drag);
  settings_.drag = drag;
}

void Simulation::setThreads(int threads) {
  if (threads < 1) throw ParameterError("thread count must be at least 1");
  settings_.threads = threads;
  if (ready_) balanceThreads();
}

void Simulation::setParticleState(std::int64_t id, const Vec3& x, const Vec3& v, const Vec3& w) {
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (particles_.id[i] == id) {
      particles_.position[i] = x;
      particles_.velocity[i] = v;
      particles_.angularVelocity[i] = w;
      ready_ = false;
      needRebuild_ = true;
      return;
    }
  throw ParameterError("no particle with id " + std::to_string(id));
}

void Simulation::lockRotation(std::int64_t id) {
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (particles_.id[i] == id) {
      particles_.invInertia[i] = 0.0;
      particles_.angularVelocity[i].setZero();
      return;
    }
  throw ParameterError("no particle with id " + std::to_string(id));
}

void Simulation::prepare() {
  if (!ready_) setup();
}

double Simulation::rayleighTimeStep() const {
  double best = 1e300;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const Material& m = materials_.material(particles_.material[i]);
    best = std::min(best, dem::rayleighTimeStep(particles_.radius[i], m.density, m.youngsModulus, m.poissonRatio));
  }
  return best;
}

void Simulation::validateTimeStep() const {
  if (settings_.forceTimeStep || particles_.size() == 0) return;
  const double tr = rayleighTimeStep();
  const double frac = settings_.timeStep / tr;
  if (frac > settings_.maxRayleighFraction) {
    std::ostringstream s;
    s.precision(4);
    s << "time step " << settings_.timeStep << " s is " << 100.0 * frac << " % of the Rayleigh time "
      << tr << " s (eq. 17, smallest particle); the limit is " << 100.0 * settings_.maxRayleighFraction
      << " %: use a time step of at most " << settings_.maxRayleighFraction * tr
      << " s, or force it (--force-dt) if you know the run is stable";
    throw ParameterError(s.str());
  }
}

void Simulation::setup() {
  resolveModel();
  if (anyEpsd2_ && list_.rolling.size() != list_.neighbour.size()) needRebuild_ = true;
  if (needRebuild_ || list_.start.size() != particles_.size() + 1) rebuild();
  needRebuild_ = false;
  if (step_ == 0) checkInitialOverlaps();
  balanceThreads();
  ready_ = true;
  // Forces of the current state; histories are not advanced by this evaluation.
  computeForces<false>();
}

void Simulation::resolveModel() {
  coeff_ = materials_.resolve();
  nMaterials_ = materials_.size();
  anyRolling_ = anyEpsd2_ = anyCohesion_ = false;
  for (const auto& c : coeff_) {
    anyRolling_ = anyRolling_ || c.rolling != RollingModel::None;
    anyEpsd2_ = anyEpsd2_ || c.rolling == RollingModel::EPSD2;
    anyCohesion_ = anyCohesion_ || c.cohesionEnergyDensity > 0.0;
  }
  validateTimeStep();
  // One particle material: the pair loop takes its coefficients as constants.
  const auto& mats = particles_.material;
  uniformPair_ = -1;
  if (!mats.empty() && std::all_of(mats.begin(), mats.end(), [&](std::uint16_t k) { return k == mats.front(); }))
    uniformPair_ = mats.front() * nMaterials_ + mats.front();
  double rmax = 0.0;
  for (double r : particles_.radius) rmax = std::max(rmax, r);
  // A mesh answers the candidate test (r + skin) as well as the contacts.
  for (auto& w : walls_)
    if (auto* m = std::get_if<TriangleMesh>(&w.geometry)) prepareMesh(*m, std::max(rmax, 1e-6) + settings_.skin);
}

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
  for (double r : particles_.radius) rmax = std::max(rmax, r);
  // The cell grid spans every particle: one that is nowhere (NaN) or astronomically far (a state
  // read from a corrupt checkpoint, a blow-up below the speed limit's notice) would make a grid
  // of no finite size. Stop the run and name it instead.
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (!(particles_.position[i].cwiseAbs().maxCoeff() < 1e150)) {
      std::ostringstream s;
      s.precision(4);
      const Vec3& x = particles_.position[i];
      s << "run stopped at step " << step_ << " (t = " << time_ << " s): particle " << particles_.id[i]
        << " is at (" << x.x() << ", " << x.y() << ", " << x.z() << ") m, outside any geometry";
      throw DivergenceError(s.str(), step_, particles_.id[i]);
    }
  std::vector<std::uint32_t> newToOld;
  const CellGrid grid = makeCellGrid(particles_.position, 2.0 * rmax + settings_.skin, newToOld);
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
  list_ = buildNeighbourList(grid, particles_.position, particles_.radius, settings_.skin, settings_.threads,
                             list_, newToOld, anyEpsd2_);
  reference_ = particles_.position;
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
      if (touchWall(walls_[w], particles_.position[i], particles_.radius[i] + reach).hit) {
        nearWalls_[i] |= bit;
      } else {
        wallContacts_[w].forget(i);  // out of reach: no live spring
      }
    }
  }
}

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

// Costs of the force pass in units of one listed pair (measured on the drum with a profiler).
constexpr double kParticleCost = 1.5;
constexpr double kWallCost = 3.0;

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
    bufForce_[k].resize(size, Vec3::Zero());
    bufTorque_[k].resize(size, Vec3::Zero());
    bufLoads_[k].resize(walls_.size());
  }
}

namespace {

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
  const Vec3* x = P.position.data();
  const Vec3* v = P.velocity.data();
  const Vec3* w = P.angularVelocity.data();
  const double* rad = P.radius.data();
  const double* mass = P.mass.data();
  const std::uint16_t* mat = P.material.data();
  std::vector<std::int64_t> bad(static_cast<std::size_t>(nt), -1);
  const PairModel pairModel{coeff, nMaterials_, uniformPair_ >= 0 ? coeff + uniformPair_ : nullptr, dt};
  if (nearWalls_.size() != n) {
    findWallCandidates();
    balanceThreads();
  }
  if constexpr (!Update) {
    std::fill(P.force.begin(), P.force.end(), Vec3::Zero());
    std::fill(P.torque.begin(), P.torque.end(), Vec3::Zero());
  }

  const std::uint64_t pass = ++forcePass_;

#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num();
    const auto tu = static_cast<std::size_t>(t);
    Vec3* F = t == 0 ? P.force.data() : bufForce_[tu].data();
    Vec3* M = t == 0 ? P.torque.data() : bufTorque_[tu].data();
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
    const double* invI = P.invInertia.data();
    Vec3* vv = P.velocity.data();
    Vec3* ww = P.angularVelocity.data();
    std::int64_t firstBad = -1;
    auto finish = [&](std::size_t i) {
      Vec3 f = P.force[i], m = P.torque[i];
      // Buffers of thread s hold entries below reach_[s] only (and this thread's particles all
      // lie at or above chunk_[s] for s <= t).
      for (std::size_t s = 1; s <= tu; ++s) {
        if (i < reach_[s]) {
          Vec3& bf = bufForce_[s][i];
          Vec3& bm = bufTorque_[s][i];
          f += bf;
          m += bm;
          bf.setZero();  // ready for the next step
          bm.setZero();
        }
      }
      f += mass[i] * g;
      if (withDrag) f += airDragForce(drag, v[i], x[i], 2.0 * rad[i]);
      const double r = rad[i];
      const std::uint8_t near = nearWalls_[i];
      for (std::size_t wi = 0; wi < nw; ++wi) {
        // Walls this particle cannot reach before the next list build are skipped (their
        // springs were cleared when the list was built).
        if (wi < kCandidateWalls && (near & (1u << wi)) == 0) continue;
        const Wall& wall = walls_[wi];
        if (const auto* mesh = std::get_if<TriangleMesh>(&wall.geometry)) {
          meshWallForces<Rolling, Cohesion, Update>(wall, *mesh, wallContacts_[wi], i, x[i], v[i], w[i], r, mass[i],
                                                    coeff[mat[i] * nm + static_cast<std::size_t>(wall.material)], dt,
                                                    f, m, L[wi]);
          continue;
        }
        const WallHit contact = touchWall(wall, x[i], r);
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
              cf, wall.motion, contact.normal, contact.distance, contact.point, v[i], w[i], r, mass[i], h, dt);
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
      P.force[i] = f;
      P.torque[i] = m;
      if constexpr (Update) {
        vv[i] += (half * invM[i]) * f;
        ww[i] += (half * invI[i]) * m;
        if (!(vv[i].squaredNorm() <= vmax2) || !ww[i].allFinite()) {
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

void Simulation::reportDivergence(std::size_t i) const {
  const ParticleSet& P = particles_;
  std::ostringstream s;
  s.precision(4);
  const Vec3 v = P.velocity[i];
  s << "run stopped at step " << step_ << " (t = " << time_ << " s): particle " << P.id[i];
  if (!v.allFinite() || !P.angularVelocity[i].allFinite() || !P.position[i].allFinite()) {
    s << " has a non-finite (NaN) velocity";
  } else {
    s << " moves at " << v.norm() << " m/s, above the runaway limit of " << settings_.maxSpeed << " m/s";
  }
  s << " (position " << P.position[i].x() << ", " << P.position[i].y() << ", " << P.position[i].z()
    << " m); the time step is " << 100.0 * settings_.timeStep / rayleighTimeStep()
    << " % of the Rayleigh time";
  throw DivergenceError(s.str(), step_, P.id[i]);
}

void Simulation::updateWallControl() {
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    Wall& w = walls_[k];
    if (!w.control.enabled) continue;
    const Vec3 axis = controlAxis(w);
    const double pushed = -loads_[k].force.dot(axis);
    const double err = w.control.gain * (w.control.targetForce - pushed) / w.control.targetForce;
    w.motion.velocity = std::clamp(err, -1.0, 1.0) * w.control.maxSpeed * axis;
  }
}

void Simulation::moveWalls(double& travel) {
  const double dt = settings_.timeStep;
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    Wall& w = walls_[k];
    const Vec3 dx = dt * w.motion.velocity;
    auto* mesh = std::get_if<TriangleMesh>(&w.geometry);
    const double spin = mesh ? w.motion.angularVelocity.norm() : 0.0;
    if (dx.isZero(0.0) && spin == 0.0) continue;
    double moved = dx.norm();
    if (spin > 0.0) {
      // Turn about the axis through origin, then translate with it.
      if (wallSweep_[k] < 0.0) {
        double far = 0.0;
        for (const Triangle& t : mesh->triangles)
          for (const Vec3* p : {&t.a, &t.b, &t.c})
            far = std::max(far, (mesh->pose.toWorld(*p) - w.motion.origin).norm());
        wallSweep_[k] = far;  // unchanged by the motion: the mesh turns about origin and moves with it
      }
      mesh->pose.turn(w.motion.angularVelocity / spin, spin * dt, w.motion.origin);
      moved += spin * dt * wallSweep_[k];
    }
    if (k < wallTravel_.size()) travel = std::max(travel, wallTravel_[k] += moved);
    shiftGeometry(w, dx);
  }
}

void Simulation::step() {
  if (!ready_) setup();
  const int nt = settings_.threads;
  const double dt = settings_.timeStep;
  const double half = 0.5 * dt;
  ParticleSet& P = particles_;
  const auto n = static_cast<std::int64_t>(P.size());
  double maxd2 = 0.0;
  // Each thread moves the particles whose pairs and walls it computes next, so they are still
  // in its cache then (an even split until the first list build).
  const auto nu = static_cast<std::size_t>(n);
  const bool owned = chunk_.size() == static_cast<std::size_t>(nt) + 1 && chunk_.back() == nu;
#pragma omp parallel num_threads(nt) reduction(max : maxd2)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto ntu = static_cast<std::size_t>(nt);
    const std::size_t i0 = owned ? chunk_[t] : nu * t / ntu, i1 = owned ? chunk_[t + 1] : nu * (t + 1) / ntu;
    for (std::size_t i = i0; i < i1; ++i) {
      P.velocity[i] += (half * P.invMass[i]) * P.force[i];
      P.angularVelocity[i] += (half * P.invInertia[i]) * P.torque[i];
      P.force[i].setZero();  // the pair loop adds into it next
      P.torque[i].setZero();
      P.position[i] += dt * P.velocity[i];
      maxd2 = std::max(maxd2, (P.position[i] - reference_[i]).squaredNorm());
    }
  }
  ++step_;
  time_ += dt;
  double wallTravel = 0.0;
  moveWalls(wallTravel);
  const double halfSkin = 0.5 * settings_.skin;
  if (needRebuild_ || maxd2 > halfSkin * halfSkin || wallTravel > halfSkin) {
    rebuild();
    needRebuild_ = false;
  }
  computeForces<true>();
  updateWallControl();
}

RunResult Simulation::run(std::int64_t steps, const RunControl& control) {
  RunResult result;
  const std::int64_t every = std::max<std::int64_t>(1, control.progressInterval);
  for (std::int64_t s = 0; s < steps; ++s) {
    if (control.cancel && control.cancel->load(std::memory_order_relaxed)) {
      result.cancelled = true;
      break;
    }
    step();
    ++result.steps;
    if (control.progress && (result.steps % every == 0 || result.steps == steps)) control.progress(result.steps, steps);
  }
  return result;
}

void Simulation::snapshotInto(Snapshot& out) const {
  const ParticleSet& P = particles_;
  const std::size_t n = P.size();
  out.step = step_;
  out.time = time_;
  out.position.resize(n);
  out.velocity.resize(n);
  out.angularVelocity.resize(n);
  out.radius.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(P.id[i]);
    out.position[k] = P.position[i];
    out.velocity[k] = P.velocity[i];
    out.angularVelocity[k] = P.angularVelocity[i];
    out.radius[k] = P.radius[i];
  }
  out.walls = loads_;
}

Snapshot Simulation::snapshot() const {
  Snapshot s;
  snapshotInto(s);
  return s;
}

double Simulation::kineticEnergy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i)
    e += 0.5 * particles_.mass[i] * particles_.velocity[i].squaredNorm();
  return e;
}

double Simulation::rotationalEnergy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (particles_.invInertia[i] > 0.0)
      e += 0.5 * particles_.angularVelocity[i].squaredNorm() / particles_.invInertia[i];
  return e;
}

double Simulation::normalElasticEnergy() const {
  // Hertz: F = 4/3 Y* sqrt(R*) delta^1.5, U = 8/15 Y* sqrt(R*) delta^2.5.
  const ParticleSet& P = particles_;
  const auto resolved = materials_.resolve();
  const auto nm = static_cast<std::size_t>(materials_.size());
  double e = 0.0;
  const auto hertz = [](double y, double reff, double delta) {
    return 8.0 / 15.0 * y * std::sqrt(reff) * std::pow(delta, 2.5);
  };
  if (list_.start.size() == P.size() + 1)
    for (std::size_t i = 0; i < P.size(); ++i)
      for (std::uint32_t k = list_.start[i]; k < list_.start[i + 1]; ++k) {
        const std::uint32_t j = list_.neighbour[k];
        const double rs = P.radius[i] + P.radius[j];
        const double dist = (P.position[i] - P.position[j]).norm();
        if (dist < rs)
          e += hertz(resolved[P.material[i] * nm + P.material[j]].effectiveYoung,
                     P.radius[i] * P.radius[j] / rs, rs - dist);
      }
  for (const auto& w : walls_) {
    const auto* mesh = std::get_if<TriangleMesh>(&w.geometry);
    for (std::size_t i = 0; i < P.size(); ++i) {
      const double y = resolved[P.material[i] * nm + static_cast<std::size_t>(w.material)].effectiveYoung;
      if (mesh) {
        MeshContact c[kMaxMeshContacts];
        const int k = mesh->grid ? meshContacts(*mesh, P.position[i], P.radius[i], c) : 0;
        for (int q = 0; q < k; ++q) e += hertz(y, P.radius[i], P.radius[i] - c[q].distance);
      } else if (const WallHit h = touchWall(w, P.position[i], P.radius[i]); h.hit) {
        e += hertz(y, P.radius[i], P.radius[i] - h.distance);
      }
    }
  }
  return e;
}

void Simulation::checkInitialOverlaps() const {
  const double limit = settings_.maxInitialOverlap;
  const ParticleSet& P = particles_;
  if (!(limit > 0.0) || list_.start.size() != P.size() + 1) return;
  double worst = limit;
  std::size_t a = 0, b = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    for (std::uint32_t k = list_.start[i]; k < list_.start[i + 1]; ++k) {
      const std::uint32_t j = list_.neighbour[k];
      const double overlap = P.radius[i] + P.radius[j] - (P.position[i] - P.position[j]).norm();
      const double fraction = overlap / std::min(P.radius[i], P.radius[j]);
      if (fraction > worst) worst = fraction, a = i, b = j;
    }
  if (worst <= limit) return;
  const Vec3 at = 0.5 * (P.position[a] + P.position[b]);
  std::ostringstream s;
  s.precision(3);
  s << "particles " << P.id[a] << " and " << P.id[b] << " overlap by " << 100.0 * worst
    << " % of the smaller radius before the first step, at (" << at.x() << ", " << at.y() << ", " << at.z()
    << ") m; the limit is " << 100.0 * limit
    << " %: the stored elastic energy would throw them apart. Place the particles further apart (a looser "
       "lattice, fewer particles or a smaller fill)";
  throw ParameterError(s.str());
}

std::size_t Simulation::contactCount() const {
  const ParticleSet& P = particles_;
  std::size_t c = 0;
  if (list_.start.size() != P.size() + 1) return 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    for (std::uint32_t k = list_.start[i]; k < list_.start[i + 1]; ++k) {
      const std::uint32_t j = list_.neighbour[k];
      const double rs = P.radius[i] + P.radius[j];
      if ((P.position[i] - P.position[j]).squaredNorm() < rs * rs) ++c;
    }
  return c;
}

std::size_t Simulation::memoryBytes() const {
  std::size_t b = particles_.memoryBytes() + list_.memoryBytes() + reference_.capacity() * sizeof(Vec3);
  for (const auto& a : bufForce_) b += a.capacity() * sizeof(Vec3);
  for (const auto& a : bufTorque_) b += a.capacity() * sizeof(Vec3);
  for (const auto& a : pairScratch_) b += a.memoryBytes();
  for (const auto& c : wallContacts_) b += c.memoryBytes();
  return b;
}

std::int64_t settleUntilAtRest(Simulation& sim, double maxTime, double energyPerParticle, const RunControl& control,
                               std::int64_t alreadyDone) {
  constexpr std::int64_t kChunk = 500;
  const double dt = sim.timeStep();
  const auto total = static_cast<std::int64_t>(std::ceil(maxTime / dt));
  const double threshold = energyPerParticle * static_cast<double>(sim.particleCount());
  std::int64_t done = std::max<std::int64_t>(0, alreadyDone);
  RunControl inner;
  inner.cancel = control.cancel;
  while (done < total) {
    // The test at the top sees the state a chunk ended with, which a checkpoint may have kept.
    if (done % kChunk == 0 && static_cast<double>(done) * dt >= 0.05 &&
        sim.kineticEnergy() + sim.rotationalEnergy() < threshold)
      break;
    const RunResult r = sim.run(std::min(kChunk - done % kChunk, total - done), inner);
    done += r.steps;
    if (control.progress) control.progress(done, total);
    if (r.cancelled) break;
  }
  return done - std::max<std::int64_t>(0, alreadyDone);
}

}  // namespace powdertwin::dem
