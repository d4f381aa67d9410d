// SPDX-License-Identifier: Apache-2.0
// The overlap statistics the shear twin reports (ParticleOverlaps.h), against closed forms: pairs
// at known distances, a chain across cells of the search grid, spheres that do not touch.
#include <gtest/gtest.h>

#include "libanalysis/twin/ParticleOverlaps.h"

using namespace powdertwin;
using dem::Vec3;

namespace {
dem::Snapshot spheres(const std::vector<Vec3>& x, const std::vector<double>& r) {
  dem::Snapshot s;
  s.position = x;
  s.radius = r;
  return s;
}
}  // namespace

TEST(ParticleOverlaps, PairsAtKnownDistances) {
  // Two pairs far apart: 1 mm spheres at 1.9 mm (5 % of d = 2 mm) and a 1 mm and a 2 mm sphere
  // at 2.97 mm (1 % of r_i + r_j = 3 mm); a fifth sphere touches nothing.
  const auto s = spheres({Vec3(0, 0, 0), Vec3(0.0019, 0, 0), Vec3(0.05, 0, 0), Vec3(0.05, 0.00297, 0), Vec3(0, 0.05, 0)},
                         {0.001, 0.001, 0.001, 0.002, 0.001});
  const twin::OverlapStatistics o = twin::particleOverlaps(s);
  EXPECT_EQ(o.contacts, 2u);
  EXPECT_NEAR(o.largest, 0.05, 1e-12);
  EXPECT_NEAR(o.mean, 0.03, 1e-12);
}

TEST(ParticleOverlaps, AChainAcrossTheSearchCellsCountsEveryContactOnce) {
  // 50 spheres of 1 mm in a line, 1.98 mm apart (1 % overlap), along a diagonal so the chain
  // crosses cells in every direction.
  std::vector<Vec3> x;
  const Vec3 step = Vec3(1, 1, 1).normalized() * 0.00198;
  for (int i = 0; i < 50; ++i) x.push_back(step * i);
  const twin::OverlapStatistics o = twin::particleOverlaps(spheres(x, std::vector<double>(50, 0.001)));
  EXPECT_EQ(o.contacts, 49u);
  EXPECT_NEAR(o.mean, 0.01, 1e-9);
  EXPECT_NEAR(o.largest, 0.01, 1e-9);
  // Two snapshots together: the mean weighted by contacts, the larger largest.
  const twin::OverlapStatistics one = twin::particleOverlaps(spheres({Vec3(0, 0, 0), Vec3(0.0018, 0, 0)}, {0.001, 0.001}));
  const twin::OverlapStatistics both = twin::combined(o, one);
  EXPECT_EQ(both.contacts, 50u);
  EXPECT_NEAR(both.mean, (49 * 0.01 + 0.1) / 50, 1e-9);
  EXPECT_NEAR(both.largest, 0.1, 1e-12);
}

TEST(ParticleOverlaps, NoContactsNoOverlap) {
  const twin::OverlapStatistics o = twin::particleOverlaps(spheres({Vec3(0, 0, 0), Vec3(0.003, 0, 0)}, {0.001, 0.001}));
  EXPECT_EQ(o.contacts, 0u);
  EXPECT_EQ(o.mean, 0.0);
  EXPECT_EQ(o.largest, 0.0);
  EXPECT_EQ(twin::particleOverlaps(dem::Snapshot{}).contacts, 0u);
}
