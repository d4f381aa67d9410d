// SPDX-License-Identifier: Apache-2.0
// The bundled exports in data/shear: every file reads and evaluates to the construction the
// recipe recorded in truth.json, within what the sensor noise allows.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "libanalysis/shear/ShearEvaluation.h"
#include "libanalysis/shear/ShearExportReader.h"

using namespace powdertwin::shear;
namespace fs = std::filesystem;

TEST(BundledShearData, EveryFileEvaluatesToItsTruth) {
  const fs::path folder = fs::path(POWDERTWIN_SOURCE_DIR) / "data" / "shear";
  std::ifstream in(folder / "truth.json");
  ASSERT_TRUE(in) << "missing " << (folder / "truth.json");
  const nlohmann::json truth = nlohmann::json::parse(in);
  std::size_t files = 0, loci = 0;
  for (const auto& [name, entry] : truth.at("files").items()) {
    SCOPED_TRACE(name);
    const ShearExport ex = readShearExport(folder / name);
    EXPECT_EQ(ex.metadata.sample, entry.at("sample").get<std::string>());
    const auto evaluated = evaluateShearExport(ex);
    const auto& expected = entry.at("loci");
    ASSERT_EQ(evaluated.size(), expected.size());
    for (std::size_t i = 0; i < evaluated.size(); ++i) {
      const auto& r = evaluated[i].result;
      const auto& t = expected[i];
      ASSERT_TRUE(r.valid()) << r.problem;
      const double sigma1 = t.at("sigma1"), sigmaC = t.at("sigma_c"), ffc = t.at("ffc"), phiLin = t.at("phi_lin_deg");
      EXPECT_NEAR(r.points.preshear.sigma, t.at("sigma_pre").get<double>(), 0.002 * sigma1);
      EXPECT_NEAR(r.sigma1, sigma1, 0.02 * sigma1);
      EXPECT_NEAR(r.phiLin * 180 / M_PI, phiLin, 0.02 * phiLin);
      EXPECT_NEAR(r.sigmaC, sigmaC, 0.08 * sigmaC);
      EXPECT_NEAR(r.ffc, ffc, 0.08 * ffc);
      EXPECT_NEAR(r.friction.staticMean, t.at("mu_static").get<double>(), 0.02);
      EXPECT_NEAR(r.friction.dynamicMean, t.at("mu_dynamic").get<double>(), 0.02);
      EXPECT_EQ(r.ffcClass, FlowabilityClass::EasyFlowing);
      ++loci;
    }
    ++files;
  }
  EXPECT_GE(files, 30u);
  EXPECT_GE(loci, 30u);
}

TEST(BundledShearData, AgedPowderHasTheHigherFrictionAtEveryStress) {
  const fs::path folder = fs::path(POWDERTWIN_SOURCE_DIR) / "data" / "shear";
  std::vector<EvaluatedLocus> all;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const auto ext = entry.path().extension();
    if (ext != ".txt" && ext != ".csv") continue;
    const auto loci = evaluateShearExport(readShearExport(entry.path()));
    all.insert(all.end(), loci.begin(), loci.end());
  }
  const auto repeats = summarizeRepeats(all);
  std::map<double, double> oldStatic, newStatic;
  for (const auto& r : repeats) {
    EXPECT_GE(r.repeats, 3u) << r.sample << " " << r.nominalPreshear;
    (r.sample == "NMC-622 old" ? oldStatic : newStatic)[r.nominalPreshear] = r.staticFriction.mean;
  }
  ASSERT_EQ(oldStatic.size(), 5u);
  ASSERT_EQ(newStatic.size(), 5u);
  double previous = 10;
  for (const auto& [stress, mu] : oldStatic) {
    EXPECT_GT(mu, newStatic.at(stress)) << stress;
    EXPECT_GT(mu, 0.6);
    EXPECT_LT(mu, 0.95);
    EXPECT_LT(mu, previous + 0.01) << "friction should fall with normal stress";
    previous = mu;
  }
}
