#pragma once
// Triangle-mesh walls read from STL (ASCII or binary). A particle's contact with a mesh is
// taken at the closest point of the nearest facet (one contact per particle and mesh, so a
// smooth mesh such as a faceted cylinder behaves as one surface). A uniform grid of facet
// bounding boxes makes the nearest-facet query local.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "libdem/core/Vec3.h"

namespace powdertwin::dem {

struct Triangle {
  Vec3 a, b, c;
};

struct MeshGrid {
  Vec3 lower = Vec3::Zero();
  double cell = 0.0;
  int nx = 0, ny = 0, nz = 0;
  std::vector<std::uint32_t> start;  // CSR over cells
  std::vector<std::uint32_t> facets;
};

struct TriangleMesh {
  std::vector<Triangle> triangles;
  Vec3 offset = Vec3::Zero();        // translation applied since the mesh was read
  std::shared_ptr<const MeshGrid> grid;  // built by prepareMesh; shared by copies
};

// Reads an ASCII or binary STL (scale converts the file's unit to metres, e.g. 1e-3 for mm).
// Throws FileFormatError naming the file, line (ASCII) or byte offset (binary) and the problem.
TriangleMesh readStl(const std::filesystem::path& path, double scale = 1.0);

// Builds the search grid for particles of radius up to maxRadius.
void prepareMesh(TriangleMesh& mesh, double maxRadius);

Vec3 closestPointOnTriangle(const Vec3& p, const Triangle& t);

// Closest point of the mesh to x within distance r; false when none is that close.
bool nearestMeshPoint(const TriangleMesh& mesh, const Vec3& x, double r, Vec3& closest);

}  // namespace powdertwin::dem
