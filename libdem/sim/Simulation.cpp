// SPDX-License-Identifier: Apache-2.0
// The engine's life cycle: adding particles and walls, set-up, the time step, runs and
// snapshots. The force pass is in ForceLoop.cpp, the neighbour rebuild in NeighbourRebuild.cpp,
// the threads' split in ThreadBalance.cpp, moving walls in MovingWalls.cpp.
#include "libdem/sim/Simulation.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include "libdem/core/Errors.h"
#include "libdem/walls/TriangleMesh.h"

namespace powdertwin::dem {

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
      particles_.position(i) = x;
      particles_.velocity(i) = v;
      particles_.angularVelocity(i) = w;
      ready_ = false;
      needRebuild_ = true;
      return;
    }
  throw ParameterError("no particle with id " + std::to_string(id));
}

void Simulation::lockRotation(std::int64_t id) {
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (particles_.id[i] == id) {
      particles_.invInertia(i) = 0.0;
      particles_.angularVelocity(i).setZero();
      return;
    }
  throw ParameterError("no particle with id " + std::to_string(id));
}

void Simulation::prepare() {
  if (!ready_) setup();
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
  for (const Quad& q : particles_.positionRadius) rmax = std::max(rmax, q.w());
  // A mesh answers the candidate test (r + skin) as well as the contacts.
  for (auto& w : walls_)
    if (auto* m = std::get_if<TriangleMesh>(&w.geometry)) prepareMesh(*m, std::max(rmax, 1e-6) + settings_.skin);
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
      P.velocity(i) += (half * P.invMass[i]) * P.force(i);
      P.angularVelocity(i) += (half * P.invInertia(i)) * P.torque(i);
      P.force(i).setZero();  // the pair loop adds into it next
      P.torque(i).setZero();
      P.position(i) += dt * P.velocity(i);
      maxd2 = std::max(maxd2, (P.position(i) - reference_[i]).squaredNorm());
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
    out.position[k] = P.position(i);
    out.velocity[k] = P.velocity(i);
    out.angularVelocity[k] = P.angularVelocity(i);
    out.radius[k] = P.radius(i);
  }
  out.walls = loads_;
}

Snapshot Simulation::snapshot() const {
  Snapshot s;
  snapshotInto(s);
  return s;
}

std::size_t Simulation::memoryBytes() const {
  std::size_t b = particles_.memoryBytes() + list_.memoryBytes() + reference_.capacity() * sizeof(Vec3);
  for (const auto& a : bufForce_) b += a.capacity() * sizeof(Quad);
  for (const auto& a : bufTorque_) b += a.capacity() * sizeof(Quad);
  for (const auto& a : pairScratch_) b += a.memoryBytes();
  for (const auto& c : wallContacts_) b += c.memoryBytes();
  return b;
}

}  // namespace powdertwin::dem
