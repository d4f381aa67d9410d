#include "libdem/walls/TriangleMesh.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "libdem/core/Errors.h"

namespace powdertwin::dem {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& path, const std::string& where, const std::string& what) {
  throw FileFormatError(path.string() + ":" + where + ": " + what);
}

TriangleMesh readAsciiStl(const fs::path& path, const std::string& text, double scale) {
  TriangleMesh mesh;
  std::istringstream in(text);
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
      if (!(ls >> x >> y >> z)) fail(path, col(), "expected three numbers after 'vertex'");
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

TriangleMesh readBinaryStl(const fs::path& path, const std::string& data, double scale) {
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

TriangleMesh readStl(const fs::path& path, double scale) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileFormatError(path.string() + ": cannot open STL file");
  std::ostringstream s;
  s << in.rdbuf();
  const std::string data = s.str();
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
  return binary ? readBinaryStl(path, data, scale) : readAsciiStl(path, data, scale);
}

Vec3 closestPointOnTriangle(const Vec3& p, const Triangle& t) {
  // Region tests on the barycentric coordinates (Ericson, Real-Time Collision Detection 5.1.5).
  const Vec3 ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return t.a;
  const Vec3 bp = p - t.b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return t.b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return t.a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - t.c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return t.c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return t.a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return t.b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (t.c - t.b);
  const double denom = 1.0 / (va + vb + vc);
  return t.a + ab * (vb * denom) + ac * (vc * denom);
}

void prepareMesh(TriangleMesh& mesh, double maxRadius) {
  auto g = std::make_shared<MeshGrid>();
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const auto& t : mesh.triangles)
    for (const Vec3* v : {&t.a, &t.b, &t.c}) {
      lo = lo.cwiseMin(*v);
      hi = hi.cwiseMax(*v);
    }
  const double pad = maxRadius * 1.01;
  lo.array() -= pad;
  hi.array() += pad;
  const Vec3 ext = hi - lo;
  double cell = std::max(2.0 * maxRadius, 1e-9);
  // Keep the grid to a few cells per facet.
  while ((ext.x() / cell + 1) * (ext.y() / cell + 1) * (ext.z() / cell + 1) >
         8.0 * static_cast<double>(mesh.triangles.size()) + 64.0)
    cell *= 1.5;
  g->lower = lo;
  g->cell = cell;
  g->nx = static_cast<int>(ext.x() / cell) + 1;
  g->ny = static_cast<int>(ext.y() / cell) + 1;
  g->nz = static_cast<int>(ext.z() / cell) + 1;
  const std::size_t ncell = static_cast<std::size_t>(g->nx) * static_cast<std::size_t>(g->ny) *
                            static_cast<std::size_t>(g->nz);
  std::vector<std::vector<std::uint32_t>> bins(ncell);
  for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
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
  mesh.grid = std::move(g);
}

bool nearestMeshPoint(const TriangleMesh& mesh, const Vec3& xWorld, double r, Vec3& closest) {
  const Vec3 x = xWorld - mesh.offset;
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
    const Vec3 rel = (x - g->lower) / g->cell;
    const int cx = static_cast<int>(std::floor(rel.x())), cy = static_cast<int>(std::floor(rel.y())),
              cz = static_cast<int>(std::floor(rel.z()));
    if (cx < 0 || cy < 0 || cz < 0 || cx >= g->nx || cy >= g->ny || cz >= g->nz) return false;
    const std::size_t c = (static_cast<std::size_t>(cz) * static_cast<std::size_t>(g->ny) + static_cast<std::size_t>(cy)) *
                              static_cast<std::size_t>(g->nx) + static_cast<std::size_t>(cx);
    for (std::uint32_t k = g->start[c]; k < g->start[c + 1]; ++k) consider(g->facets[k]);
  } else {
    for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) consider(f);
  }
  if (found) closest += mesh.offset;
  return found;
}

}  // namespace powdertwin::dem
