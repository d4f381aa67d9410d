// SPDX-License-Identifier: Apache-2.0
#pragma once
// Triangle-mesh walls read from STL (ASCII or binary).
//
// The triangles are kept in the mesh's own frame; a rigid pose (rotation + translation, see
// MeshPose) places them in the world, so a moving mesh only changes its pose and its search
// grid stays valid. Queries transform the sphere centre into the mesh frame and the contact
// points and normals back.
//
// Contacts: a sphere touches a mesh at every point of the surface that is locally nearest to
// its centre (a local minimum of the distance over the surface): one contact on a face, on an
// edge or on a vertex. A point on an edge or a vertex is such a minimum only when every facet
// around it has its own nearest point there, so a sphere on a flat triangulated floor or over a
// convex edge has one contact (no double counting where facets meet), while a sphere in a
// concave corner (a bar standing on a floor) has one contact on each face. Where a concave
// crease is shallow (facets of a curved surface, normals within kMeshSmoothAngle) the two
// minima are one contact with a faceted smooth surface and only the deeper is kept. Each
// contact is named by its feature (MeshFeatureKey), so the engine keeps a tangential spring per
// contact and hands it over when the contact moves on (meshContactMovesOn: face -> shared edge
// -> next face, or to the next facet of a smooth surface). At most kMaxMeshContacts contacts per
// sphere are reported (the deepest).
// Facets of a closed surface (every edge shared by exactly two consistently wound facets) are
// one-sided: a sphere whose centre is behind such a facet (against its normal, right-hand
// winding) does not touch it. Open surfaces (a plate, a tube without caps) touch on both sides.
//
// prepareMesh welds the vertices (exact coordinates), builds the edge and vertex adjacency and
// a uniform grid of facet bounding boxes that makes the queries local.
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "libdem/core/Vec3.h"

namespace powdertwin::dem {

struct Triangle {
  Vec3 a, b, c;
};

struct MeshGrid {
  Vec3 lower = Vec3::Zero();
  double cell = 0.0;
  double reach = 0.0;  // queries farther than this from the mesh are not answered
  int nx = 0, ny = 0, nz = 0;
  std::vector<std::uint32_t> start;  // CSR over cells
  std::vector<std::uint32_t> facets;
};

// Welded vertices and who touches whom, in the mesh frame.
struct MeshTopology {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> faceVertices;  // a, b, c of each facet
  std::vector<std::array<std::uint32_t, 3>> faceEdges;     // edges ab, bc, ca of each facet
  std::vector<std::array<std::uint32_t, 2>> edgeVertices;
  std::vector<std::uint32_t> edgeFaceStart, edgeFaces;      // CSR: the facets sharing each edge
  std::vector<std::uint32_t> vertexFaceStart, vertexFaces;  // CSR: the facets around each vertex
  std::vector<Vec3> faceNormal;                             // unit, right-hand winding
  std::vector<std::uint8_t> oneSided;                       // facet of a closed surface
};

// A rotation as a unit quaternion, unaligned: libdem may be compiled for wider vector units than
// the code calling it, and an aligned Eigen::Quaterniond would then differ between the two (an
// Eigen::Quaterniond converts to it implicitly).
using MeshRotation = Eigen::Quaternion<double, Eigen::DontAlign>;

// Where the mesh is: world = rotation * mesh + translation. The rotation is kept as a unit
// quaternion (composed step by step) and as the matrix the queries use.
class MeshPose {
 public:
  MeshPose() = default;
  MeshPose(const MeshRotation& rotation, const Vec3& translation);

  const MeshRotation& rotation() const { return rotation_; }
  const Vec3& translation() const { return translation_; }
  const Eigen::Matrix3d& matrix() const { return matrix_; }

  Vec3 toWorld(const Vec3& meshPoint) const { return matrix_ * meshPoint + translation_; }
  Vec3 toMesh(const Vec3& worldPoint) const { return matrix_.transpose() * (worldPoint - translation_); }
  Vec3 directionToWorld(const Vec3& meshDirection) const { return matrix_ * meshDirection; }

  // Turns the mesh by `angle` (rad) about the unit axis through the world point pivot.
  void turn(const Vec3& unitAxis, double angle, const Vec3& pivot);
  void shift(const Vec3& d) { translation_ += d; }

 private:
  MeshRotation rotation_ = MeshRotation::Identity();
  Vec3 translation_ = Vec3::Zero();
  Eigen::Matrix3d matrix_ = Eigen::Matrix3d::Identity();
};

struct TriangleMesh {
  std::vector<Triangle> triangles;  // in the mesh frame (as read)
  MeshPose pose;                    // the motion since the mesh was read
  std::shared_ptr<const MeshGrid> grid;          // built by prepareMesh; shared by copies
  std::shared_ptr<const MeshTopology> topology;  // built by prepareMesh; shared by copies
};

// Reads an ASCII or binary STL (scale converts the file's unit to metres, e.g. 1e-3 for mm).
// Throws FileFormatError naming the file, line (ASCII) or byte offset (binary) and the problem.
TriangleMesh readStl(const std::filesystem::path& path, double scale = 1.0);
// The same from the file's bytes; `source` names them in the messages.
TriangleMesh parseStl(std::string_view data, const std::string& source, double scale = 1.0);

// Writes an ASCII STL of the triangles as the pose places them (world frame); throws
// FileFormatError when the file cannot be written.
void writeStl(const std::filesystem::path& path, const TriangleMesh& mesh);

// Builds topology and search grid for queries reaching up to maxReach from the mesh (the largest
// particle radius plus the neighbour skin).
void prepareMesh(TriangleMesh& mesh, double maxReach);

// The index of the first facet with (numerically) zero area, or -1.
long degenerateFacet(const TriangleMesh& mesh);

// Which part of a triangle holds the closest point.
enum class TriangleRegion : std::uint8_t { Face, VertexA, VertexB, VertexC, EdgeAB, EdgeBC, EdgeCA };
Vec3 closestPointOnTriangle(const Vec3& p, const Triangle& t, TriangleRegion* region = nullptr);

// Closest point of the mesh (world frame) to x within distance r (r up to the prepared reach);
// false when none is that close. Ignores sides: it answers "could touch", not "touches".
bool nearestMeshPoint(const TriangleMesh& mesh, const Vec3& x, double r, Vec3& closest);

// A feature of the welded mesh: the kind in the top two bits, the face, edge or vertex index below.
using MeshFeatureKey = std::uint32_t;
enum class MeshFeature : std::uint32_t { Face = 0, Edge = 1, Vertex = 2 };
inline MeshFeatureKey meshFeatureKey(MeshFeature kind, std::uint32_t index) {
  return (static_cast<std::uint32_t>(kind) << 30) | index;
}
inline MeshFeature meshFeatureKind(MeshFeatureKey key) { return static_cast<MeshFeature>(key >> 30); }
inline std::uint32_t meshFeatureIndex(MeshFeatureKey key) { return key & 0x3fffffffu; }

// Facets whose normals differ by less than this (rad) belong to one smooth surface.
inline constexpr double kMeshSmoothAngle = 20.0 * std::numbers::pi / 180.0;

// Whether a contact on feature a may have moved on to feature b since the last step, keeping its
// springs: the two share a welded vertex (a face and its edges and corners, an edge and its
// ends, ...), and if both are faces their normals are within kMeshSmoothAngle (a contact does
// not move from a floor onto the bar standing on it; that is a second contact).
bool meshContactMovesOn(const MeshTopology& topology, MeshFeatureKey a, MeshFeatureKey b);

inline constexpr int kMaxMeshContacts = 6;

struct MeshContact {
  MeshFeatureKey feature = 0;
  double distance = 0.0;       // from the sphere centre to the contact point, < r
  Vec3 normal = Vec3::Zero();  // world frame, unit, from the mesh towards the sphere centre
  Vec3 point = Vec3::Zero();   // world frame
};

// The contacts of a sphere (centre x in the world, radius r) with a prepared mesh, deepest kept
// when there are more than kMaxMeshContacts; returns how many were written to out (room for
// kMaxMeshContacts). The order is a function of the mesh and x only (deterministic).
int meshContacts(const TriangleMesh& mesh, const Vec3& x, double r, MeshContact* out);

}  // namespace powdertwin::dem
