// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: any bytes as an STL mesh (ASCII or binary), and when they read, through what
// a mesh wall does with it before the first step: welding, adjacency, the search grid, and a
// contact query at its centre. A bad file may only end in dem::FileFormatError.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "libdem/core/Errors.h"
#include "libdem/walls/TriangleMesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace powdertwin::dem;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    TriangleMesh mesh = parseStl(bytes, "fuzz.stl", 1e-3);
    (void)degenerateFacet(mesh);
    prepareMesh(mesh, 1e-3);
    const Triangle& t = mesh.triangles.front();
    const Vec3 centre = (t.a + t.b + t.c) / 3.0 + Vec3(0.0, 0.0, 5e-4);
    MeshContact contacts[kMaxMeshContacts];
    (void)meshContacts(mesh, centre, 1e-3, contacts);
  } catch (const FileFormatError&) {
    // The documented outcome for a file that cannot be used.
  }
  return 0;
}
