// SPDX-License-Identifier: Apache-2.0
// Checkpoints of a Simulation: a small binary file (little-endian doubles and integers in a
// fixed order behind a magic tag) holding the complete dynamic state, written atomically.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <type_traits>
#include <variant>

#include "libdem/contact/TangentialHistory.h"
#include "libdem/core/Errors.h"
#include "libdem/io/AtomicFile.h"
#include "libdem/sim/Simulation.h"

namespace powdertwin::dem {
namespace fs = std::filesystem;

namespace {

// Version 2 added the walls' travel since the last list build and the wall candidates; version 3
// the meshes' poses (rotation and translation) and their several contacts per particle.
constexpr char kMagic[8] = {'P', 'T', 'D', 'E', 'M', 'C', 'K', '3'};

struct Out {
  std::string bytes;
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void array(const std::vector<T>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void vecs(const std::vector<Vec3>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    for (const auto& x : v) put3(x);
  }
  // The first three entries of each Quad as a 3-vector array, the fourth as a scalar array.
  void vecs(const std::vector<Quad>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    for (const auto& q : v) put3(q.xyz());
  }
  void scalars(const std::vector<Quad>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    for (const auto& q : v) put(q.w());
  }
  void put3(const Vec3& x) {
    put(x.x());
    put(x.y());
    put(x.z());
  }
  void text(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    bytes += s;
  }
};

struct In {
  fs::path path;
  std::string bytes;
  std::size_t pos = 0;
  [[noreturn]] void fail(const std::string& what) const {
    throw FileFormatError(path.string() + ": byte " + std::to_string(pos) + ": " + what);
  }
  void need(std::size_t n, const char* what) const {
    if (bytes.size() - pos < n) fail(std::string("checkpoint truncated while reading ") + what);
  }
  template <class T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, bytes.data() + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  std::uint64_t count(const char* what, std::uint64_t expected) {
    const auto n = get<std::uint64_t>(what);
    if (expected != ~0ULL && n != expected)
      fail(std::string(what) + ": " + std::to_string(n) + " entries, this simulation has " + std::to_string(expected));
    return n;
  }
  template <class T>
  void array(std::vector<T>& v, const char* what, std::uint64_t expected = ~0ULL) {
    const std::uint64_t n = count(what, expected);
    if (n > bytes.size()) fail(std::string(what) + ": impossible entry count");
    need(n * sizeof(T), what);
    v.resize(n);
    if (n > 0) std::memcpy(v.data(), bytes.data() + pos, n * sizeof(T));  // an empty vector has no data()
    pos += n * sizeof(T);
  }
  Vec3 get3(const char* what) {
    const double a = get<double>(what), b = get<double>(what), c = get<double>(what);
    return {a, b, c};
  }
  void vecs(std::vector<Vec3>& v, const char* what, std::uint64_t expected = ~0ULL) {
    const std::uint64_t n = count(what, expected);
    if (n > bytes.size()) fail(std::string(what) + ": impossible entry count");
    need(n * 24, what);
    v.resize(n);
    for (auto& x : v) x = get3(what);
  }
  // Into the first three entries of Quads already sized n, or the fourth.
  void vecs(std::vector<Quad>& v, const char* what, std::uint64_t n) {
    count(what, n);
    need(n * 24, what);
    for (auto& q : v) q.xyz() = get3(what);
  }
  void scalars(std::vector<Quad>& v, const char* what, std::uint64_t n) {
    count(what, n);
    need(n * 8, what);
    for (auto& q : v) q.w() = get<double>(what);
  }
  std::string text(const char* what) {
    const auto n = get<std::uint64_t>(what);
    need(n, what);
    std::string s = bytes.substr(pos, n);
    pos += n;
    return s;
  }
};

bool allFinite(const std::vector<Vec3>& v) {
  return std::all_of(v.begin(), v.end(), [](const Vec3& x) { return x.allFinite(); });
}

In openCheckpoint(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw FileFormatError(path.string() + ": cannot open checkpoint");
  std::ostringstream s;
  s << f.rdbuf();
  In in{path, s.str(), 0};
  in.need(sizeof kMagic, "the header");
  if (std::memcmp(in.bytes.data(), kMagic, sizeof kMagic) != 0) in.fail("not a PowderTwin DEM checkpoint of this version (bad magic)");
  in.pos = sizeof kMagic;
  return in;
}

}  // namespace

void Simulation::saveCheckpoint(const fs::path& path, const std::string& metadata) const {
  Out o;
  o.bytes.append(kMagic, sizeof kMagic);
  o.text(metadata);
  o.put(step_);
  o.put(time_);
  const ParticleSet& P = particles_;
  o.array(P.id);
  o.array(P.material);
  // One array per quantity, as the format has always held them.
  o.scalars(P.positionRadius);
  o.scalars(P.velocityMass);
  o.array(P.invMass);
  o.scalars(P.spinInverseInertia);
  o.vecs(P.positionRadius);
  o.vecs(P.velocityMass);
  o.vecs(P.spinInverseInertia);
  o.vecs(P.forceQuad);
  o.vecs(P.torqueQuad);
  o.put(static_cast<std::uint64_t>(walls_.size()));
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const Wall& wall = walls_[w];
    std::visit(
        [&](const auto& g) {
          using G = std::decay_t<decltype(g)>;
          if constexpr (std::is_same_v<G, PlaneWall>) {
            o.put3(g.point);
          } else if constexpr (std::is_same_v<G, CylinderWall>) {
            o.put3(g.axisPoint);
          } else {
            const MeshRotation& q = g.pose.rotation();
            for (double c : {q.w(), q.x(), q.y(), q.z()}) o.put(c);
            o.put3(g.pose.translation());
          }
        },
        wall.geometry);
    o.put3(wall.motion.velocity);
    o.put3(wall.motion.angularVelocity);
    o.put3(wall.motion.origin);
    o.put3(loads_[w].force);
    o.put3(loads_[w].torque);
    const WallContacts& c = wallContacts_[w];
    o.put(static_cast<std::uint64_t>(c.perParticle));
    o.vecs(c.tangential);
    o.array(c.state);
    o.vecs(c.rolling);
    o.array(c.feature);
    o.put(w < wallTravel_.size() ? wallTravel_[w] : 0.0);
  }
  o.array(nearWalls_);
  o.array(list_.start);
  o.array(list_.neighbour);
  o.vecs(list_.tangential);
  o.array(list_.state);
  o.vecs(list_.rolling);
  o.vecs(reference_);
  o.put(static_cast<std::uint64_t>(builds_));
  o.bytes.append(kMagic, sizeof kMagic);  // trailer: a cut file fails here at the latest
  writeTextAtomically(path, o.bytes);
}

std::string Simulation::readCheckpointMetadata(const fs::path& path) {
  In in = openCheckpoint(path);
  return in.text("metadata");
}

void Simulation::loadCheckpoint(const fs::path& path) {
  In in = openCheckpoint(path);
  in.text("metadata");
  const auto step = in.get<std::int64_t>("step");
  const auto time = in.get<double>("time");
  const std::uint64_t n = particles_.size();
  ParticleSet P;
  in.array(P.id, "particle ids", n);
  in.array(P.material, "materials", n);
  P.positionRadius.resize(n);
  P.velocityMass.resize(n);
  P.spinInverseInertia.resize(n);
  P.forceQuad.resize(n);
  P.torqueQuad.resize(n);
  in.scalars(P.positionRadius, "radii", n);
  in.scalars(P.velocityMass, "masses", n);
  in.array(P.invMass, "inverse masses", n);
  in.scalars(P.spinInverseInertia, "inverse inertias", n);
  in.vecs(P.positionRadius, "positions", n);
  in.vecs(P.velocityMass, "velocities", n);
  in.vecs(P.spinInverseInertia, "angular velocities", n);
  in.vecs(P.forceQuad, "forces", n);
  in.vecs(P.torqueQuad, "torques", n);
  std::vector<std::uint8_t> seen(n, 0);
  for (auto id : P.id) {
    if (id < 0 || static_cast<std::uint64_t>(id) >= n || seen[static_cast<std::size_t>(id)])
      in.fail("particle ids are not a permutation of this simulation's particles");
    seen[static_cast<std::size_t>(id)] = 1;
  }
  if (step < 0 || !(std::isfinite(time) && time >= 0.0)) in.fail("the step and time must be non-negative");
  // The checkpoint continues this set-up: each particle keeps its material and radius.
  std::vector<std::size_t> setupIndex(n);
  for (std::size_t j = 0; j < n; ++j) {
    const auto id = particles_.id[j];
    if (id >= 0 && static_cast<std::uint64_t>(id) < n) setupIndex[static_cast<std::size_t>(id)] = j;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t j = setupIndex[static_cast<std::size_t>(P.id[k])];
    if (P.material[k] != particles_.material[j] || P.radius(k) != particles_.radius(j))
      in.fail("particle " + std::to_string(P.id[k]) +
              ": material or radius differs from this simulation's (a checkpoint of another set-up?)");
    const auto finite = [](const Vec3& v) { return v.allFinite(); };
    if (!finite(P.position(k)) || !finite(P.velocity(k)) || !finite(P.angularVelocity(k)) || !finite(P.force(k)) ||
        !finite(P.torque(k)) || !(P.mass(k) > 0.0) || !std::isfinite(P.mass(k)) || !(P.invMass[k] >= 0.0) ||
        !std::isfinite(P.invMass[k]) || !(P.invInertia(k) >= 0.0) || !std::isfinite(P.invInertia(k)))
      in.fail("particle " + std::to_string(P.id[k]) + ": a position, velocity, force or mass is not finite");
  }
  const std::uint64_t nw = in.count("walls", walls_.size());
  std::vector<Wall> walls = walls_;
  std::vector<WallLoad> loads(nw);
  std::vector<WallContacts> contacts(nw);
  std::vector<double> travel(nw, 0.0);
  for (std::size_t w = 0; w < nw; ++w) {
    std::visit(
        [&](auto& g) {
          using G = std::decay_t<decltype(g)>;
          if constexpr (std::is_same_v<G, PlaneWall>) {
            g.point = in.get3("wall position");
            if (!g.point.allFinite()) in.fail("wall '" + walls[w].name + "': its position is not finite");
          } else if constexpr (std::is_same_v<G, CylinderWall>) {
            g.axisPoint = in.get3("wall position");
            if (!g.axisPoint.allFinite()) in.fail("wall '" + walls[w].name + "': its position is not finite");
          } else {
            double q[4];
            for (double& c : q) c = in.get<double>("mesh rotation");
            const MeshRotation rotation(q[0], q[1], q[2], q[3]);
            if (!(std::fabs(rotation.norm() - 1.0) <= 1e-9)) in.fail("mesh rotation is not a unit quaternion");
            const Vec3 translation = in.get3("mesh translation");
            if (!translation.allFinite()) in.fail("wall '" + walls[w].name + "': its position is not finite");
            g.pose = MeshPose(rotation, translation);
          }
        },
        walls[w].geometry);
    walls[w].motion.velocity = in.get3("wall velocity");
    walls[w].motion.angularVelocity = in.get3("wall angular velocity");
    walls[w].motion.origin = in.get3("wall origin");
    loads[w].force = in.get3("wall force");
    loads[w].torque = in.get3("wall torque");
    WallContacts& c = contacts[w];
    c.perParticle = wallContacts_[w].perParticle;
    if (in.get<std::uint64_t>("wall contact slots") != static_cast<std::uint64_t>(c.perParticle))
      in.fail("wall '" + walls[w].name + "' has a different kind of geometry in this simulation");
    const std::uint64_t entries = n * static_cast<std::uint64_t>(c.perParticle);
    in.vecs(c.tangential, "wall tangential history", entries);
    in.array(c.state, "wall contact state", entries);
    in.vecs(c.rolling, "wall rolling history", entries);
    in.array(c.feature, "wall contact features", c.perParticle > 1 ? entries : 0);
    for (std::uint8_t st : c.state)
      if (st & ~(kContactActive | kContactSliding)) in.fail("wall '" + walls[w].name + "': a contact state other than free, active or sliding");
    if (auto* mesh = std::get_if<TriangleMesh>(&walls[w].geometry); mesh && !c.feature.empty()) {
      if (!mesh->topology) prepareMesh(*mesh, settings_.skin);  // the features' counts; rebuilt with the reach below
      const MeshTopology& t = *mesh->topology;
      for (MeshFeatureKey key : c.feature) {
        const std::uint32_t i = meshFeatureIndex(key);
        const bool ok = (meshFeatureKind(key) == MeshFeature::Face && i < t.faceVertices.size()) ||
                        (meshFeatureKind(key) == MeshFeature::Edge && i < t.edgeVertices.size()) ||
                        (meshFeatureKind(key) == MeshFeature::Vertex && i < t.vertices.size());
        if (!ok) in.fail("wall '" + walls[w].name + "': a contact names a face, edge or vertex the mesh does not have");
      }
    }
    travel[w] = in.get<double>("wall travel");
    const Vec3 motion[] = {walls[w].motion.velocity, walls[w].motion.angularVelocity, walls[w].motion.origin,
                           loads[w].force, loads[w].torque};
    if (!std::all_of(std::begin(motion), std::end(motion), [](const Vec3& x) { return x.allFinite(); }) ||
        !allFinite(c.tangential) || !allFinite(c.rolling) || !std::isfinite(travel[w]))
      in.fail("wall '" + walls[w].name + "': a motion, load or contact history is not finite");
  }
  std::vector<std::uint8_t> nearWalls;
  in.array(nearWalls, "wall candidates");
  if (!nearWalls.empty() && nearWalls.size() != n) in.fail("wall candidates do not match the particle count");
  NeighbourList list;
  in.array(list.start, "neighbour rows", n + 1);
  in.array(list.neighbour, "neighbours");
  if (list.start.front() != 0 || list.start.back() != list.neighbour.size() ||
      !std::is_sorted(list.start.begin(), list.start.end()))
    in.fail("neighbour rows do not match the neighbour count");
  for (auto j : list.neighbour)
    if (j >= n) in.fail("neighbour index out of range");
  in.vecs(list.tangential, "pair tangential history", list.neighbour.size());
  in.array(list.state, "pair contact state", list.neighbour.size());
  in.vecs(list.rolling, "pair rolling history");
  if (!list.rolling.empty() && list.rolling.size() != list.neighbour.size())
    in.fail("pair rolling history does not match the neighbour count");
  for (std::uint8_t st : list.state)
    if (st & ~(kContactActive | kContactSliding)) in.fail("a pair contact state other than free, active or sliding");
  if (!allFinite(list.tangential) || !allFinite(list.rolling)) in.fail("a pair contact history is not finite");
  std::vector<Vec3> reference;
  in.vecs(reference, "reference positions", n);
  if (!allFinite(reference)) in.fail("a reference position is not finite");
  const auto builds = in.get<std::uint64_t>("build count");
  in.need(sizeof kMagic, "the trailer");
  if (std::memcmp(in.bytes.data() + in.pos, kMagic, sizeof kMagic) != 0) in.fail("bad trailer (corrupt checkpoint)");
  in.pos += sizeof kMagic;
  if (in.pos != in.bytes.size()) in.fail("unexpected data after the trailer");

  particles_ = std::move(P);
  walls_ = std::move(walls);
  loads_ = std::move(loads);
  wallContacts_ = std::move(contacts);
  std::fill(wallSweep_.begin(), wallSweep_.end(), -1.0);
  list_ = std::move(list);
  reference_ = std::move(reference);
  builds_ = builds;
  step_ = step;
  time_ = time;
  nearWalls_ = std::move(nearWalls);
  wallTravel_ = std::move(travel);
  resolveModel();
  if (anyEpsd2_ && list_.rolling.size() != list_.neighbour.size())
    throw FileFormatError(path.string() + ": checkpoint lacks the rolling springs this model needs");
  balanceThreads();
  needRebuild_ = false;
  ready_ = true;
}

}  // namespace powdertwin::dem
