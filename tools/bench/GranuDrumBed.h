// SPDX-License-Identifier: Apache-2.0
#pragma once
// The GranuDrum bed of the benchmarks: the instrument of data/granudrum/ built with libdem's drum
// scene. Inner radius 42 mm, depth 20 mm, end caps turning with the mantle at 45 rpm; 29,000
// spheres with the deck's ten size classes (1.05-1.50 mm; granudrum.sim gives number fractions,
// the scene takes mass fractions); MCC 1580 kg/m^3, E 5 MPa, nu 0.3, e 0.3, sliding friction 0.6
// and CDT rolling friction 0.5 on every contact, no cohesion; dt 1e-5 s, skin 0.8 mm (the deck's
// `neighbor 0.0008`). The deck's template friction values, as published.
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <utility>
#include <vector>

#include "libdem/scenes/DrumScene.h"

namespace powdertwin::benchbeds {

inline constexpr std::int64_t kGranuDrumParticles = 29000;
inline constexpr double kGranuDrumRpm = 45.0;

inline dem::DrumParameters granuDrumBed(int threads, std::uint64_t seed) {
  // granudrum.sim: diameters and number fractions F0..F9.
  constexpr std::array<double, 10> diameter{1.05e-3, 1.10e-3, 1.15e-3, 1.20e-3, 1.25e-3,
                                            1.30e-3, 1.35e-3, 1.40e-3, 1.45e-3, 1.50e-3};
  constexpr std::array<double, 10> number{0.0064659, 0.07387693, 0.26249571, 0.25249525, 0.17012964,
                                          0.10530736, 0.06885834, 0.03662696, 0.01861549, 0.00512842};
  dem::DrumParameters p;
  p.radius = 0.042;
  p.length = 0.020;
  double volume = 0.0;
  for (std::size_t k = 0; k < diameter.size(); ++k) volume += number[k] * std::pow(diameter[k], 3);
  for (std::size_t k = 0; k < diameter.size(); ++k)
    p.sizeClasses.emplace_back(diameter[k], number[k] * std::pow(diameter[k], 3) / volume);
  p.density = 1580.0;
  p.youngsModulus = 5e6;
  p.poissonRatio = 0.3;
  const dem::PairProperties contact{0.3, 0.6, 0.6, 0.5, dem::RollingModel::CDT, 0.0};
  p.particle = p.cylinder = p.endWalls = contact;
  p.timeStep = 1e-5;
  p.skin = 0.8e-3;
  p.threads = threads;
  p.seed = seed;
  p.settleTime = 0.3;
  // The fill that gives the count: N = fill pi R^2 L phi / v_mean (drumParticleCount).
  const double bulk = std::numbers::pi * p.radius * p.radius * p.length * p.packingFraction;
  p.fill = static_cast<double>(kGranuDrumParticles) * dem::drumMeanParticleVolume(p) / bulk;
  return p;
}

}  // namespace powdertwin::benchbeds
