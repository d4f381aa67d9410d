// SPDX-License-Identifier: Apache-2.0
// The batched pair loop reads a material pair's coefficients either per contact (several
// particle materials) or as constants (one particle material). Both must give the same run,
// for every feature set the loop is compiled for: a pile settling on a floor with one
// material must match the same pile split between two materials of the same properties. Not
// bit for bit: the two paths may be vectorised differently, and a pile amplifies round-off
// (with CDT's spin threshold to a fraction of a micrometre here); a lost spring
// moves grains by a tenth of a millimetre.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "tests/libdem/DemTestSupport.h"

using namespace powdertwin::dem;
using namespace powdertwin::dem::testing;

namespace {

Snapshot settlePile(const PairProperties& p, bool twoMaterials) {
  MaterialTable table;
  const Material grain{"grain", 5e6, 0.3, 4700.0};
  const int a = table.add(grain);
  const int b = twoMaterials ? table.add({"same grain", grain.youngsModulus, grain.poissonRatio, grain.density}) : a;
  const int floorMat = table.add({"floor", 5e6, 0.3, 4700.0});
  table.setDefaultPair(p);
  SimulationSettings s = quiet(2e-6);
  s.gravity = Vec3(0, 0, -9.81);
  Simulation sim(table, s);
  std::mt19937_64 rng(5);
  const auto jitter = [&rng] { return 0.2e-3 * (static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5); };
  int k = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int l = 0; l < 5; ++l, ++k)
        sim.addParticle(Vec3(i * 2.1e-3 + jitter(), j * 2.1e-3 + jitter(), 1.1e-3 + l * 2.1e-3), 1e-3,
                        k % 2 == 0 ? a : b, Vec3::Zero(), Vec3(0.0, 0.0, 50.0 * jitter() / 1e-3));
  sim.addWall(floorWall(floorMat));
  sim.run(10000);
  EXPECT_GT(sim.contactCount(), 60u);  // the pile has landed and packed
  return sim.snapshot();
}

void expectSameRun(const PairProperties& p) {
  const Snapshot one = settlePile(p, false), two = settlePile(p, true);
  ASSERT_EQ(one.position.size(), two.position.size());
  for (std::size_t i = 0; i < one.position.size(); ++i) {
    ASSERT_LT((one.position[i] - two.position[i]).norm(), 1e-5) << "particle " << i;
  }
}

}  // namespace

TEST(PairLoop, FrictionOnly) { expectSameRun(props(0.5, 0.5, 0.4)); }

TEST(PairLoop, RollingCdt) {
  PairProperties p = props(0.5, 0.5);
  p.rolling = RollingModel::CDT;
  p.rollingFriction = 0.2;
  expectSameRun(p);
}

TEST(PairLoop, RollingEpsd2AndCohesion) {
  PairProperties p = props(0.5, 0.5);
  p.rolling = RollingModel::EPSD2;
  p.rollingFriction = 0.2;
  p.cohesionEnergyDensity = 2e4;
  expectSameRun(p);
}
