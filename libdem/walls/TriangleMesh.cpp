// SPDX-License-Identifier: Apache-2.0
#include "libdem/walls/TriangleMesh.h"

#include <algorithm>
#include <numeric>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "libdem/core/Errors.h"

namespace powdertwin::dem {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& where, const std::string& what) {
  throw FileFormatError(source + ":" + where + ": " + what);
}

TriangleMesh readAsciiStl(const std::string& path, std::string_view text, double scale) {
  TriangleMesh mesh;
  std::istringstream in{std::string(text)};
  std::string line;
  int lineNo = 0;
  std::vector<Vec3> vertices;
  bool inFacet = false;
  while (std::getline(in, line)) {
    ++lineNo;
    std::istringstream ls(line);
    std::string word;
    if (!(ls >> word)) continue;
    const auto col = [&] { return std::to_string(lineNo) + ":" + std::to_string(line.find(word) + 1); };
    if (word == "facet") {
      if (inFacet) fail(path, col(), "'facet' inside a facet (missing 'endfacet')");
      inFacet = true;
      vertices.clear();
    } else if (word == "vertex") {
      if (!inFacet) fail(path, col(), "'vertex' outside a facet");
      double x, y, z;
      if (!(ls >> x >> y >> z)) {
        // What stood there instead, so that the user sees "nan" or "1,5" and not only where.
        std::string rest = line.substr(std::min(line.size(), line.find(word) + word.size()));
        rest.erase(0, rest.find_first_not_of(" \t"));
        while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t' || rest.back() == '\r')) rest.pop_back();
        fail(path, col(), "expected three numbers after 'vertex', found '" + rest.substr(0, 60) + "'");
      }
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
        fail(path, col(), "vertex coordinate is not finite");
      vertices.emplace_back(x * scale, y * scale, z * scale);
    } else if (word == "endfacet") {
      if (vertices.size() != 3)
        fail(path, col(), "facet has " + std::to_string(vertices.size()) + " vertices, expected 3");
      mesh.triangles.push_back({vertices[0], vertices[1], vertices[2]});
      inFacet = false;
    }
  }
  if (inFacet) fail(path, std::to_string(lineNo), "file ends inside a facet (truncated?)");
  if (mesh.triangles.empty()) fail(path, "1", "no facets found");
  return mesh;
}

TriangleMesh readBinaryStl(const std::string& path, std::string_view data, double scale) {
  if (data.size() < 84) fail(path, "byte 0", "binary STL shorter than its 84-byte header");
  std::uint32_t count;
  std::memcpy(&count, data.data() + 80, 4);
  const std::size_t need = 84 + static_cast<std::size_t>(count) * 50;
  if (data.size() < need)
    fail(path, "byte " + std::to_string(data.size()),
         "binary STL truncated: header says " + std::to_string(count) + " facets (" +
             std::to_string(need) + " bytes), file has " + std::to_string(data.size()));
  TriangleMesh mesh;
  mesh.triangles.reserve(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    const char* p = data.data() + 84 + static_cast<std::size_t>(i) * 50 + 12;
    float v[9];
    std::memcpy(v, p, sizeof v);
    for (float f : v)
      if (!std::isfinite(f))
        fail(path, "byte " + std::to_string(84 + i * 50), "facet " + std::to_string(i) + " has a non-finite vertex");
    mesh.triangles.push_back({Vec3(v[0], v[1], v[2]) * scale, Vec3(v[3], v[4], v[5]) * scale,
                              Vec3(v[6], v[7], v[8]) * scale});
  }
  if (mesh.triangles.empty()) fail(path, "byte 80", "no facets");
  return mesh;
}

}  // namespace

void writeStl(const fs::path& path, const TriangleMesh& mesh) {
  std::ofstream out(path);
  if (!out) throw FileFormatError(path.string() + ": cannot write STL file");
  char line[160];
  out << "solid powdertwin\n";
  for (const Triangle& t : mesh.triangles) {
    const Vec3 a = mesh.pose.toWorld(t.a), b = mesh.pose.toWorld(t.b), c = mesh.pose.toWorld(t.c);
    const Vec3 n = (b - a).cross(c - a).normalized();
    std::snprintf(line, sizeof line, "facet normal %.9e %.9e %.9e\n outer loop\n", n.x(), n.y(), n.z());
    out << line;
    for (const Vec3* v : {&a, &b, &c}) {
      std::snprintf(line, sizeof line, "  vertex %.15e %.15e %.15e\n", v->x(), v->y(), v->z());
      out << line;
    }
    out << " endloop\nendfacet\n";
  }
  out << "endsolid powdertwin\n";
  if (!out) throw FileFormatError(path.string() + ": writing the STL file failed (disk full?)");
}

TriangleMesh parseStl(std::string_view data, const std::string& source, double scale) {
  // "solid" starts ASCII files, but some binary exporters write it too: trust the size check.
  bool binary = true;
  if (data.rfind("solid", 0) == 0) {
    binary = false;
    if (data.size() >= 84) {
      std::uint32_t count;
      std::memcpy(&count, data.data() + 80, 4);
      if (84 + static_cast<std::size_t>(count) * 50 == data.size()) binary = true;
    }
  }
  return binary ? readBinaryStl(source, data, scale) : readAsciiStl(source, data, scale);
}

TriangleMesh readStl(const fs::path& path, double scale) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileFormatError(path.string() + ": cannot open STL file");
  std::ostringstream s;
  s << in.rdbuf();
  return parseStl(s.str(), path.string(), scale);
}

MeshPose::MeshPose(const MeshRotation& rotation, const Vec3& translation)
    // A unit quaternion is taken as it is, so that a pose read back from a checkpoint is
    // bit-identical to the one written.
    : rotation_(std::fabs(rotation.norm() - 1.0) <= 1e-12 ? rotation : MeshRotation(rotation.normalized())),
      translation_(translation),
      matrix_(rotation_.toRotationMatrix()) {}

void MeshPose::turn(const Vec3& unitAxis, double angle, const Vec3& pivot) {
  const Eigen::Quaterniond step(Eigen::AngleAxisd(angle, unitAxis));
  // x' = S (x - p) + p for every world point x = R m + t.
  rotation_ = (step * Eigen::Quaterniond(rotation_)).normalized();
  translation_ = step * (translation_ - pivot) + pivot;
  matrix_ = rotation_.toRotationMatrix();
}

Vec3 closestPointOnTriangle(const Vec3& p, const Triangle& t, TriangleRegion* region) {
  // Region tests on the barycentric coordinates (Ericson, Real-Time Collision Detection 5.1.5).
  const auto at = [region](TriangleRegion r, const Vec3& q) {
    if (region) *region = r;
    return q;
  };
  const Vec3 ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return at(TriangleRegion::VertexA, t.a);
  const Vec3 bp = p - t.b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return at(TriangleRegion::VertexB, t.b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return at(TriangleRegion::EdgeAB, t.a + (d1 / (d1 - d3)) * ab);
  const Vec3 cp = p - t.c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return at(TriangleRegion::VertexC, t.c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return at(TriangleRegion::EdgeCA, t.a + (d2 / (d2 - d6)) * ac);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return at(TriangleRegion::EdgeBC, t.b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (t.c - t.b));
  const double denom = 1.0 / (va + vb + vc);
  return at(TriangleRegion::Face, t.a + ab * (vb * denom) + ac * (vc * denom));
}

long degenerateFacet(const TriangleMesh& mesh) {
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    const Vec3 u = t.b - t.a, v = t.c - t.a;
    // Zero area up to round-off of the longest edge.
    const double scale = std::max({u.squaredNorm(), v.squaredNorm(), (t.c - t.b).squaredNorm()});
    if (!(u.cross(v).norm() > 1e-12 * scale)) return static_cast<long>(f);
  }
  return -1;
}

namespace {

std::shared_ptr<MeshTopology> buildTopology(const std::vector<Triangle>& tris) {
  auto topo = std::make_shared<MeshTopology>();
  MeshTopology& t = *topo;
  const auto nf = static_cast<std::uint32_t>(tris.size());
  // Weld corners with exactly equal coordinates (shared vertices repeat exactly in STL files).
  std::vector<Vec3> corners;
  corners.reserve(3 * tris.size());
  for (const Triangle& tr : tris) {
    corners.push_back(tr.a);
    corners.push_back(tr.b);
    corners.push_back(tr.c);
  }
  std::vector<std::uint32_t> order(corners.size());
  std::iota(order.begin(), order.end(), 0u);
  const auto less = [&](std::uint32_t l, std::uint32_t r) {
    const Vec3 &p = corners[l], &q = corners[r];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return l < r;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<std::uint32_t> vertexOf(corners.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k == 0 || corners[order[k]] != corners[order[k - 1]]) t.vertices.push_back(corners[order[k]]);
    vertexOf[order[k]] = static_cast<std::uint32_t>(t.vertices.size() - 1);
  }
  t.faceVertices.resize(nf);
  t.faceNormal.resize(nf);
  for (std::uint32_t f = 0; f < nf; ++f) {
    t.faceVertices[f] = {vertexOf[3 * f], vertexOf[3 * f + 1], vertexOf[3 * f + 2]};
    const Triangle& tr = tris[f];
    const Vec3 n = (tr.b - tr.a).cross(tr.c - tr.a);
    t.faceNormal[f] = n.norm() > 0.0 ? Vec3(n.normalized()) : Vec3::Zero();
  }
  // Edges: the undirected vertex pairs, each facet side pointing at its edge.
  struct Side {
    std::uint32_t lo, hi, face, slot;
  };
  std::vector<Side> sides;
  sides.reserve(3 * tris.size());
  for (std::uint32_t f = 0; f < nf; ++f)
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t a = t.faceVertices[f][k], b = t.faceVertices[f][(k + 1) % 3];
      sides.push_back({std::min(a, b), std::max(a, b), f, k});
    }
  std::sort(sides.begin(), sides.end(), [](const Side& l, const Side& r) {
    if (l.lo != r.lo) return l.lo < r.lo;
    if (l.hi != r.hi) return l.hi < r.hi;
    return l.face != r.face ? l.face < r.face : l.slot < r.slot;
  });
  t.faceEdges.resize(nf);
  t.edgeFaceStart.push_back(0);
  std::vector<std::uint8_t> closedEdge;  // two facets, wound in opposite directions
  for (std::size_t k = 0; k < sides.size();) {
    std::size_t end = k;
    while (end < sides.size() && sides[end].lo == sides[k].lo && sides[end].hi == sides[k].hi) ++end;
    const auto e = static_cast<std::uint32_t>(t.edgeVertices.size());
    t.edgeVertices.push_back({sides[k].lo, sides[k].hi});
    for (std::size_t q = k; q < end; ++q) {
      t.faceEdges[sides[q].face][sides[q].slot] = e;
      t.edgeFaces.push_back(sides[q].face);
    }
    t.edgeFaceStart.push_back(static_cast<std::uint32_t>(t.edgeFaces.size()));
    bool closed = end - k == 2;
    if (closed) {
      const auto from = [&](const Side& sd) { return t.faceVertices[sd.face][sd.slot]; };
      closed = from(sides[k]) != from(sides[k + 1]);
    }
    closedEdge.push_back(closed ? 1 : 0);
    k = end;
  }
  // Facets around each vertex.
  std::vector<std::uint32_t> count(t.vertices.size() + 1, 0);
  for (const auto& fv : t.faceVertices)
    for (std::uint32_t v : fv) ++count[v + 1];
  t.vertexFaceStart.assign(t.vertices.size() + 1, 0);
  for (std::size_t v = 0; v < t.vertices.size(); ++v) t.vertexFaceStart[v + 1] = t.vertexFaceStart[v] + count[v + 1];
  t.vertexFaces.resize(t.vertexFaceStart.back());
  std::vector<std::uint32_t> fill(t.vertexFaceStart.begin(), t.vertexFaceStart.end() - 1);
  for (std::uint32_t f = 0; f < nf; ++f)
    for (std::uint32_t v : t.faceVertices[f]) t.vertexFaces[fill[v]++] = f;
  // Closed surfaces: connected facets whose every edge is closed.
  std::vector<std::uint32_t> parent(nf);
  std::iota(parent.begin(), parent.end(), 0u);
  const auto root = [&](std::uint32_t f) {
    while (parent[f] != f) f = parent[f] = parent[parent[f]];
    return f;
  };
  for (std::size_t e = 0; e < t.edgeVertices.size(); ++e)
    for (std::uint32_t q = t.edgeFaceStart[e] + 1; q < t.edgeFaceStart[e + 1]; ++q)
      parent[root(t.edgeFaces[q])] = root(t.edgeFaces[t.edgeFaceStart[e]]);
  std::vector<std::uint8_t> open(nf, 0);
  for (std::uint32_t f = 0; f < nf; ++f)
    for (std::uint32_t e : t.faceEdges[f])
      if (!closedEdge[e] || t.faceNormal[f].isZero(0.0)) open[root(f)] = 1;
  t.oneSided.resize(nf);
  for (std::uint32_t f = 0; f < nf; ++f) t.oneSided[f] = open[root(f)] ? 0 : 1;
  return topo;
}

std::shared_ptr<MeshGrid> buildGrid(const std::vector<Triangle>& triangles, double maxReach) {
  auto g = std::make_shared<MeshGrid>();
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const auto& t : triangles)
    for (const Vec3* v : {&t.a, &t.b, &t.c}) {
      lo = lo.cwiseMin(*v);
      hi = hi.cwiseMax(*v);
    }
  g->reach = maxReach;
  const double pad = maxReach * 1.01;
  lo.array() -= pad;
  hi.array() += pad;
  const Vec3 ext = hi - lo;
  double cell = std::max(2.0 * maxReach, 1e-9);
  // Keep the grid to a few cells per facet.
  while ((ext.x() / cell + 1) * (ext.y() / cell + 1) * (ext.z() / cell + 1) >
         8.0 * static_cast<double>(triangles.size()) + 64.0)
    cell *= 1.5;
  g->lower = lo;
  g->cell = cell;
  g->nx = static_cast<int>(ext.x() / cell) + 1;
  g->ny = static_cast<int>(ext.y() / cell) + 1;
  g->nz = static_cast<int>(ext.z() / cell) + 1;
  const std::size_t ncell = static_cast<std::size_t>(g->nx) * static_cast<std::size_t>(g->ny) *
                            static_cast<std::size_t>(g->nz);
  std::vector<std::vector<std::uint32_t>> bins(ncell);
  for (std::uint32_t f = 0; f < triangles.size(); ++f) {
    const auto& t = triangles[f];
    const Vec3 tlo = t.a.cwiseMin(t.b).cwiseMin(t.c).array() - pad;
    const Vec3 thi = t.a.cwiseMax(t.b).cwiseMax(t.c).array() + pad;
    const auto idx = [&](double v, double l, int n) {
      return std::clamp(static_cast<int>((v - l) / cell), 0, n - 1);
    };
    for (int z = idx(tlo.z(), lo.z(), g->nz); z <= idx(thi.z(), lo.z(), g->nz); ++z)
      for (int y = idx(tlo.y(), lo.y(), g->ny); y <= idx(thi.y(), lo.y(), g->ny); ++y)
        for (int x = idx(tlo.x(), lo.x(), g->nx); x <= idx(thi.x(), lo.x(), g->nx); ++x)
          bins[(static_cast<std::size_t>(z) * static_cast<std::size_t>(g->ny) + static_cast<std::size_t>(y)) *
                   static_cast<std::size_t>(g->nx) + static_cast<std::size_t>(x)]
              .push_back(f);
  }
  g->start.assign(ncell + 1, 0);
  for (std::size_t c = 0; c < ncell; ++c) g->start[c + 1] = g->start[c] + static_cast<std::uint32_t>(bins[c].size());
  g->facets.reserve(g->start[ncell]);
  for (const auto& b : bins) g->facets.insert(g->facets.end(), b.begin(), b.end());
  return g;
}

// The facets that may lie within the grid's reach of x (mesh frame): a CSR range, empty outside.
std::pair<const std::uint32_t*, const std::uint32_t*> facetsNear(const MeshGrid& g, const Vec3& x) {
  const Vec3 rel = (x - g.lower) / g.cell;
  const double fx = std::floor(rel.x()), fy = std::floor(rel.y()), fz = std::floor(rel.z());
  if (!(fx >= 0 && fy >= 0 && fz >= 0 && fx < g.nx && fy < g.ny && fz < g.nz)) return {nullptr, nullptr};
  const std::size_t c = (static_cast<std::size_t>(fz) * static_cast<std::size_t>(g.ny) + static_cast<std::size_t>(fy)) *
                            static_cast<std::size_t>(g.nx) + static_cast<std::size_t>(fx);
  return {g.facets.data() + g.start[c], g.facets.data() + g.start[c + 1]};
}

MeshFeatureKey featureOf(const MeshTopology& t, std::uint32_t f, TriangleRegion region) {
  switch (region) {
    case TriangleRegion::Face: return meshFeatureKey(MeshFeature::Face, f);
    case TriangleRegion::VertexA: return meshFeatureKey(MeshFeature::Vertex, t.faceVertices[f][0]);
    case TriangleRegion::VertexB: return meshFeatureKey(MeshFeature::Vertex, t.faceVertices[f][1]);
    case TriangleRegion::VertexC: return meshFeatureKey(MeshFeature::Vertex, t.faceVertices[f][2]);
    case TriangleRegion::EdgeAB: return meshFeatureKey(MeshFeature::Edge, t.faceEdges[f][0]);
    case TriangleRegion::EdgeBC: return meshFeatureKey(MeshFeature::Edge, t.faceEdges[f][1]);
    case TriangleRegion::EdgeCA: return meshFeatureKey(MeshFeature::Edge, t.faceEdges[f][2]);
  }
  return 0;
}

// The facets containing a feature.
std::pair<const std::uint32_t*, const std::uint32_t*> facetsOf(const MeshTopology& t, const MeshFeatureKey& key,
                                                              const std::uint32_t* self) {
  const std::uint32_t i = meshFeatureIndex(key);
  switch (meshFeatureKind(key)) {
    case MeshFeature::Edge:
      return {t.edgeFaces.data() + t.edgeFaceStart[i], t.edgeFaces.data() + t.edgeFaceStart[i + 1]};
    case MeshFeature::Vertex:
      return {t.vertexFaces.data() + t.vertexFaceStart[i], t.vertexFaces.data() + t.vertexFaceStart[i + 1]};
    case MeshFeature::Face: break;
  }
  return {self, self + 1};
}

int featureVertices(const MeshTopology& t, MeshFeatureKey key, std::uint32_t* out) {
  const std::uint32_t i = meshFeatureIndex(key);
  switch (meshFeatureKind(key)) {
    case MeshFeature::Face:
      for (int k = 0; k < 3; ++k) out[k] = t.faceVertices[i][static_cast<std::size_t>(k)];
      return 3;
    case MeshFeature::Edge:
      out[0] = t.edgeVertices[i][0];
      out[1] = t.edgeVertices[i][1];
      return 2;
    case MeshFeature::Vertex: out[0] = i; return 1;
  }
  return 0;
}

}  // namespace

void prepareMesh(TriangleMesh& mesh, double maxReach) {
  mesh.topology = buildTopology(mesh.triangles);
  mesh.grid = buildGrid(mesh.triangles, maxReach);
}

namespace {

bool shareVertex(const MeshTopology& topology, MeshFeatureKey a, MeshFeatureKey b) {
  std::uint32_t va[3], vb[3];
  const int na = featureVertices(topology, a, va), nb = featureVertices(topology, b, vb);
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nb; ++j)
      if (va[i] == vb[j]) return true;
  return false;
}

}  // namespace

bool meshContactMovesOn(const MeshTopology& topology, MeshFeatureKey a, MeshFeatureKey b) {
  if (!shareVertex(topology, a, b)) return false;
  if (meshFeatureKind(a) != MeshFeature::Face || meshFeatureKind(b) != MeshFeature::Face) return true;
  return topology.faceNormal[meshFeatureIndex(a)].dot(topology.faceNormal[meshFeatureIndex(b)]) >
         std::cos(kMeshSmoothAngle);
}

bool nearestMeshPoint(const TriangleMesh& mesh, const Vec3& xWorld, double r, Vec3& closest) {
  const Vec3 x = mesh.pose.toMesh(xWorld);
  double best = r * r;
  bool found = false;
  const auto consider = [&](std::uint32_t f) {
    const Vec3 q = closestPointOnTriangle(x, mesh.triangles[f]);
    const double d2 = (q - x).squaredNorm();
    if (d2 < best) {
      best = d2;
      closest = q;
      found = true;
    }
  };
  if (const MeshGrid* g = mesh.grid.get()) {
    const auto [first, last] = facetsNear(*g, x);
    for (const std::uint32_t* f = first; f != last; ++f) consider(*f);
  } else {
    for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) consider(f);
  }
  if (found) closest = mesh.pose.toWorld(closest);
  return found;
}

int meshContacts(const TriangleMesh& mesh, const Vec3& xWorld, double r, MeshContact* out) {
  const MeshGrid* g = mesh.grid.get();
  const MeshTopology* topo = mesh.topology.get();
  if (!g || !topo) return 0;
  const Vec3 x = mesh.pose.toMesh(xWorld);
  const auto [first, last] = facetsNear(*g, x);
  if (first == last) return 0;
  // Every facet within r: its nearest point and the feature that holds it. A facet around a
  // touched feature is itself within r, so the checks below find all of them here.
  struct Hit {
    std::uint32_t face;
    MeshFeatureKey key;
    Vec3 q;
    double d2;
  };
  constexpr int kMaxHits = 64;
  std::array<Hit, kMaxHits> hits;
  int nh = 0;
  const double r2 = r * r;
  for (const std::uint32_t* f = first; f != last; ++f) {
    TriangleRegion region;
    const Vec3 q = closestPointOnTriangle(x, mesh.triangles[*f], &region);
    const double d2 = (q - x).squaredNorm();
    if (!(d2 < r2) || d2 == 0.0) continue;
    const Hit h{*f, featureOf(*topo, *f, region), q, d2};
    if (nh < kMaxHits) {
      hits[static_cast<std::size_t>(nh++)] = h;
    } else {  // an unusually fine mesh: keep the nearest
      auto worst = std::max_element(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.d2 < b.d2; });
      if (h.d2 < worst->d2) *worst = h;
    }
  }
  // Points closer than this are one point (the same edge seen from both of its facets).
  const double tol2 = 1e-18 * r2;
  const auto hitOf = [&](std::uint32_t face) -> const Hit* {
    for (int k = 0; k < nh; ++k)
      if (hits[static_cast<std::size_t>(k)].face == face) return &hits[static_cast<std::size_t>(k)];
    return nullptr;
  };
  const auto inFront = [&](std::uint32_t face) {
    return (x - mesh.triangles[face].a).dot(topo->faceNormal[face]) > 0.0;
  };
  int nc = 0;
  std::array<Hit, kMaxHits> kept;
  for (int k = 0; k < nh; ++k) {
    const Hit& h = hits[static_cast<std::size_t>(k)];
    // A local minimum of the distance: every facet around the point has its nearest point there.
    const auto [fb, fe] = facetsOf(*topo, h.key, &h.face);
    bool minimum = true, oneSided = false, front = false;
    for (const std::uint32_t* f = fb; f != fe && minimum; ++f) {
      if (*f != h.face) {
        const Hit* other = hitOf(*f);
        minimum = other && (other->q - h.q).squaredNorm() <= tol2;
      }
      if (topo->oneSided[*f]) {
        oneSided = true;
        front = front || inFront(*f);
      } else {
        front = true;
      }
    }
    if (!minimum || (oneSided && !front)) continue;
    bool seen = false;
    for (int c = 0; c < nc && !seen; ++c) {
      const Hit& other = kept[static_cast<std::size_t>(c)];
      seen = other.key == h.key || (other.q - h.q).squaredNorm() <= tol2;
    }
    if (!seen) kept[static_cast<std::size_t>(nc++)] = h;
  }
  // Two minima on neighbouring facets of a smooth surface (a shallow concave crease) are one
  // contact: keep the deeper.
  const double smooth = std::cos(kMeshSmoothAngle);
  bool dropped[kMaxHits] = {};
  for (int a = 0; a < nc; ++a)
    for (int b = a + 1; b < nc; ++b) {
      const Hit &p = kept[static_cast<std::size_t>(a)], &q = kept[static_cast<std::size_t>(b)];
      if (dropped[a] || dropped[b] || !shareVertex(*topo, p.key, q.key)) continue;
      if ((x - p.q).dot(x - q.q) > smooth * std::sqrt(p.d2 * q.d2)) dropped[q.d2 < p.d2 ? a : b] = true;
    }
  int kept2 = 0;
  for (int c = 0; c < nc; ++c)
    if (!dropped[c]) kept[static_cast<std::size_t>(kept2++)] = kept[static_cast<std::size_t>(c)];
  nc = kept2;
  if (nc > kMaxMeshContacts) {
    std::stable_sort(kept.begin(), kept.begin() + nc, [](const Hit& a, const Hit& b) { return a.d2 < b.d2; });
    nc = kMaxMeshContacts;
  }
  for (int c = 0; c < nc; ++c) {
    const Hit& h = kept[static_cast<std::size_t>(c)];
    const double d = std::sqrt(h.d2);
    MeshContact& o = out[c];
    o.feature = h.key;
    o.distance = d;
    o.normal = mesh.pose.directionToWorld((x - h.q) * (1.0 / d));
    o.point = mesh.pose.toWorld(h.q);
  }
  return nc;
}

}  // namespace powdertwin::dem
