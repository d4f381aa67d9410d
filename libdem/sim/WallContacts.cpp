// SPDX-License-Identifier: Apache-2.0
#include "libdem/sim/WallContacts.h"

#include <algorithm>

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

}  // namespace powdertwin::dem
