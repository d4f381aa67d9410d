// SPDX-License-Identifier: Apache-2.0
#pragma once
// 3-vectors of the engine are Eigen's fixed-size doubles (no alignment requirement, inlined).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace powdertwin::dem {
using Vec3 = Eigen::Vector3d;
}  // namespace powdertwin::dem
