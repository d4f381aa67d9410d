// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <cstdint>
#include <vector>

#include "libdem/core/Vec3.h"
#include "libdem/walls/TriangleMesh.h"

namespace powdertwin::dem {

// The contact springs between the particles and one wall: perParticle slots per particle (1 for
// a plane or a cylinder, kMaxMeshContacts for a mesh, whose slots also name the face, edge or
// vertex they belong to), at particle * perParticle + slot in engine order.
struct WallContacts {
  int perParticle = 1;
  std::vector<Vec3> tangential;
  std::vector<std::uint8_t> state;  // kContactActive / kContactSliding; 0 = free slot
  std::vector<Vec3> rolling;
  std::vector<MeshFeatureKey> feature;  // meshes only

  void resize(std::size_t particles);
  void forget(std::size_t particle);  // clears the particle's slots
  std::size_t memoryBytes() const;
};

}  // namespace powdertwin::dem
