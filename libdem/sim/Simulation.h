// SPDX-License-Identifier: Apache-2.0
#pragma once
// The DEM engine: spheres, walls, contact laws, neighbour search, velocity-Verlet, OpenMP.
//
// One step (velocity Verlet, as LIGGGHTS' nve/sphere):
//   v += dt/2 F/m, w += dt/2 T/I, x += dt v          (then walls move, list rebuilt if needed)
//   F, T from pairs, walls, gravity and air drag at the new positions
//   v += dt/2 F/m, w += dt/2 T/I                     (NaN / runaway speed checked here)
//
// Parallel and deterministic: the half list's rows are split into one contiguous chunk per
// thread (balanced by pair count); each thread adds pair forces into its own buffer and the
// buffers are summed in thread order, so a run is bit-identical for a fixed thread count.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "libdem/body/AirDrag.h"
#include "libdem/core/Material.h"
#include "libdem/core/ParticleSet.h"
#include "libdem/core/Vec3.h"
#include "libdem/neighbour/NeighbourList.h"
#include "libdem/sim/PairForces.h"
#include "libdem/sim/WallContacts.h"
#include "libdem/walls/Wall.h"

namespace powdertwin::dem {

struct SimulationSettings {
  double timeStep = 2e-5;              // s
  double maxRayleighFraction = 0.2;    // dt above this fraction of the Rayleigh time is refused
  bool forceTimeStep = false;          // accept any dt (the check becomes a no-op)
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);
  AirDrag drag;
  double skin = 1e-3;                  // Verlet skin, m
  int threads = 1;
  double maxSpeed = 100.0;             // m/s; a faster particle means the run has blown up
  // Two particles overlapping by more than this fraction of the smaller radius before the first
  // step are refused: the stored Hertz energy would throw them apart at once. 0: no check.
  double maxInitialOverlap = 0.25;
};

// Everything a viewer needs, in particle-id order, copied out in one go.
struct Snapshot {
  std::int64_t step = 0;
  double time = 0.0;
  std::vector<Vec3> position, velocity, angularVelocity;
  std::vector<double> radius;
  std::vector<WallLoad> walls;
};

struct RunControl {
  std::function<void(std::int64_t done, std::int64_t total)> progress;  // on the run's thread
  std::int64_t progressInterval = 100;                                  // steps
  const std::atomic<bool>* cancel = nullptr;                            // checked every step
};

struct RunResult {
  std::int64_t steps = 0;
  bool cancelled = false;
};

class Simulation {
 public:
  Simulation(MaterialTable materials, SimulationSettings settings);

  // Adds a sphere and returns its id (ids are 0, 1, 2, ... in order of addition).
  std::int64_t addParticle(const Vec3& position, double radius, int material,
                           const Vec3& velocity = Vec3::Zero(), const Vec3& angularVelocity = Vec3::Zero());
  int addWall(Wall wall);

  const Wall& wall(int index) const { return walls_.at(static_cast<std::size_t>(index)); }
  int wallCount() const { return static_cast<int>(walls_.size()); }
  // The force and torque the particles exerted on the wall in the last step.
  const WallLoad& wallLoad(int index) const { return loads_.at(static_cast<std::size_t>(index)); }
  void setWallMotion(int index, const WallMotion& motion);
  void setWallControl(int index, const ForceControl& control);
  // Forgets the tangential and rolling springs of every particle-wall contact of a wall.
  void resetWallHistory(int index);
  // Moves a wall by d at once (its geometry and its motion origin), between runs: a lid put
  // down just above a settled bed. Its contact springs are forgotten and the neighbour search
  // starts afresh.
  void shiftWall(int index, const Vec3& d);
  // Live contacts between a particle (by id) and a wall: 0 or 1 for a plane or cylinder, up to
  // kMaxMeshContacts for a mesh (one per face, edge or vertex touched).
  int wallContactCount(int index, std::int64_t id) const;

  // Validates the set-up (materials, walls, time step) and evaluates the forces of the current
  // state without advancing any contact history; the first step does it anyway.
  void prepare();
  void step();
  RunResult run(std::int64_t steps, const RunControl& control = {});

  std::int64_t stepCount() const { return step_; }
  double time() const { return time_; }
  double timeStep() const { return settings_.timeStep; }
  const SimulationSettings& settings() const { return settings_; }
  const MaterialTable& materials() const { return materials_; }
  void setThreads(int threads);
  // Changing the air between runs (e.g. air turning with a drum once it rotates) is allowed.
  void setAirDrag(const AirDrag& drag);
  // Changing gravity between runs (e.g. settle then tilt) is allowed.
  void setGravity(const Vec3& g) { settings_.gravity = g; }

  // Particle arrays in the engine's current (cell-sorted) order.
  const ParticleSet& particles() const { return particles_; }
  std::size_t particleCount() const { return particles_.size(); }
  // Sets a particle's state by id (e.g. to launch it in a test); forces are recomputed.
  void setParticleState(std::int64_t id, const Vec3& position, const Vec3& velocity, const Vec3& angularVelocity);

  // Makes a particle unable to rotate (infinite inertia): a sliding block in tests and checks.
  void lockRotation(std::int64_t id);

  Snapshot snapshot() const;
  void snapshotInto(Snapshot& out) const;  // reuses out's storage

  double kineticEnergy() const;            // translational, J
  double rotationalEnergy() const;         // J
  // Elastic energy stored in the Hertz normal springs (2/5 kn delta^2 per contact), J.
  double normalElasticEnergy() const;
  // Smallest Rayleigh time step over the particles (eq. 17).
  double rayleighTimeStep() const;
  // Contacts (overlapping pairs) and the mean coordination number (walls excluded).
  std::size_t contactCount() const;
  std::size_t memoryBytes() const;
  std::size_t neighbourBuilds() const { return builds_; }

  // Checkpoint: the complete dynamic state (particles in engine order, contact histories,
  // neighbour list, wall positions and loads, step and time) so that a run continued from it
  // is bit-identical to one that never stopped. The simulation loading it must have been set
  // up identically (materials, settings, walls, particles in the same order of addition).
  // metadata is free text stored alongside (the CLI puts its parameters there).
  void saveCheckpoint(const std::filesystem::path& path, const std::string& metadata) const;
  void loadCheckpoint(const std::filesystem::path& path);
  static std::string readCheckpointMetadata(const std::filesystem::path& path);

 private:
  MaterialTable materials_;
  SimulationSettings settings_;
  std::vector<PairCoefficients> coeff_;
  int nMaterials_ = 0;
  bool anyRolling_ = false, anyEpsd2_ = false, anyCohesion_ = false;

  ParticleSet particles_;
  std::vector<Wall> walls_;
  std::vector<WallLoad> loads_;
  // Per wall, the particles' contact history.
  std::vector<WallContacts> wallContacts_;

  // Per particle, bit w set: the particle may reach wall w (w < kCandidateWalls) before the
  // next list build; no point of a wall moves more than skin/2 between builds.
  static constexpr std::size_t kCandidateWalls = 8;
  std::vector<std::uint8_t> nearWalls_;
  std::vector<double> wallTravel_;       // farthest a point of each wall has moved since the last build
  std::vector<double> wallSweep_;        // a mesh's farthest vertex from its motion origin (< 0: not known)

  NeighbourList list_;
  std::vector<Vec3> reference_;          // positions at the last build
  // Thread t owns rows, and then particles, [chunk_[t], chunk_[t+1]). Its pairs reach particles
  // below reach_[t]; a particle below an earlier thread's reach waits for that thread's pairs.
  std::vector<std::uint32_t> chunk_, reach_;
  // Per thread, the number of the force pass whose pairs it has finished (read atomically).
  struct alignas(64) PairsDone {
    std::uint64_t pass = 0;
  };
  std::vector<PairsDone> pairsDone_;
  std::uint64_t forcePass_ = 0;
  std::vector<std::vector<Quad>> bufForce_, bufTorque_;
  std::vector<std::vector<WallLoad>> bufLoads_;
  std::vector<PairScratch> pairScratch_;  // per thread
  int uniformPair_ = -1;  // index into coeff_ when all particles share one material

  std::int64_t step_ = 0;
  double time_ = 0.0;
  bool ready_ = false;
  bool needRebuild_ = true;
  std::size_t builds_ = 0;

  void setup();
  void resolveModel();
  void validateTimeStep() const;
  void checkInitialOverlaps() const;  // before the first step (maxInitialOverlap)
  void rebuild();
  void balanceThreads();
  void findWallCandidates();
  template <bool Update>
  void computeForces();
  template <bool Rolling, bool Cohesion, bool Update>
  void forcesImpl();
  void updateWallControl();
  void moveWalls(double& travel);
  [[noreturn]] void reportDivergence(std::size_t index) const;
};

}  // namespace powdertwin::dem
