// SPDX-License-Identifier: Apache-2.0
// The sizer's file read and summarised: checked against numbers Python's standard library
// computed from the same file (tools/recipes/granudrum_psd_reference.py, the fixture beside this
// file), and the reader's dialects and errors on small hand-written files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "libanalysis/common/InputError.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libanalysis/sizer/SizeDistribution.h"
#include "libanalysis/sizer/SizerFile.h"
#include "tests/support/TestFolder.h"

using namespace powdertwin;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path kSource = POWDERTWIN_SOURCE_DIR;

json reference() {
  std::ifstream in(kSource / "tests/libanalysis/sizer/solidsizer_mcc_reference.json");
  return json::parse(in);
}

// A file of the test's own folder (tests/support/TestFolder.h).
fs::path writeFile(const std::string& name, const std::string& text) {
  const fs::path file = powdertwin::testing::testFolder() / name;
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

std::string errorOf(const fs::path& file, const sizer::SizerReadOptions& o = {}) {
  try {
    sizer::readSizerFile(file, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SizeDistribution, BundledSizerFileMatchesAnIndependentComputation) {
  const json ref = reference();
  const auto m = sizer::readSizerFile(kSource / ref.at("source").get<std::string>());
  EXPECT_EQ(m.column, "xFmax");
  EXPECT_EQ(m.unit, "um");
  EXPECT_EQ(m.unitFrom, "default");  // the header names no unit
  ASSERT_EQ(m.sizes.size(), ref.at("count").get<std::size_t>());
  const auto st = sizer::sizeStatistics(m.sizes);
  const double tol = 1e-9;  // mm
  EXPECT_NEAR(st.min * 1e3, ref["min_mm"].get<double>(), tol);
  EXPECT_NEAR(st.max * 1e3, ref["max_mm"].get<double>(), tol);
  EXPECT_NEAR(st.mean * 1e3, ref["mean_mm"].get<double>(), tol);
  EXPECT_NEAR(st.d10 * 1e3, ref["number_d10_mm"].get<double>(), tol);
  EXPECT_NEAR(st.d50 * 1e3, ref["number_d50_mm"].get<double>(), tol);
  EXPECT_NEAR(st.d90 * 1e3, ref["number_d90_mm"].get<double>(), tol);
  EXPECT_NEAR(st.d10v * 1e3, ref["volume_d10_mm"].get<double>(), tol);
  EXPECT_NEAR(st.d50v * 1e3, ref["volume_d50_mm"].get<double>(), tol);
  EXPECT_NEAR(st.d90v * 1e3, ref["volume_d90_mm"].get<double>(), tol);

  for (const char* name : {"ten_classes", "deck_classes"}) {
    SCOPED_TRACE(name);
    const json& r = ref[name];
    std::vector<double> edges;
    if (std::string(name) == "ten_classes") {
      edges = sizer::equalWidthEdges(m.sizes, 10);
      ASSERT_EQ(edges.size(), r["edges_mm"].size());
      for (std::size_t k = 0; k < edges.size(); ++k) EXPECT_NEAR(edges[k] * 1e3, r["edges_mm"][k].get<double>(), tol);
    } else {
      for (const json& e : r["edges_mm"]) edges.push_back(e.get<double>() * 1e-3);
    }
    const auto t = sizer::classTable(m.sizes, edges, false);
    ASSERT_EQ(t.rows.size(), r["counts"].size());
    EXPECT_EQ(t.below, r["below"].get<std::size_t>());
    EXPECT_EQ(t.above, r["above"].get<std::size_t>());
    if (r.contains("outside_volume_fraction"))
      EXPECT_NEAR(t.outsideVolumeFraction, r["outside_volume_fraction"].get<double>(), 1e-12);
    for (std::size_t k = 0; k < t.rows.size(); ++k) {
      EXPECT_EQ(t.rows[k].count, r["counts"][k].get<std::size_t>()) << "class " << k;
      EXPECT_NEAR(t.rows[k].numberFraction, r["number_fraction"][k].get<double>(), 1e-12);
      EXPECT_NEAR(t.rows[k].massFraction, r["mass_fraction"][k].get<double>(), 1e-12);
    }
  }
}

TEST(SizeDistribution, TheDecksClassesComeOutOfTheSizerFile) {
  // The publishers' deck holds ten classes of 1.05 .. 1.50 mm with number fractions fitted to
  // this file; classes with those mid-points give them within a few tenths of a per cent.
  const double deck[] = {0.0064659, 0.07387693, 0.26249571, 0.25249525, 0.17012964,
                         0.10530736, 0.06885834, 0.03662696, 0.01861549, 0.00512842};
  const auto m = sizer::readSizerFile(kSource / "data/granudrum/solidsizer_mcc.csv");
  std::vector<double> edges;
  for (int k = 0; k <= 10; ++k) edges.push_back((1.025 + 0.05 * k) * 1e-3);
  const auto t = sizer::classTable(m.sizes, edges, false);
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(t.rows[static_cast<std::size_t>(k)].numberFraction, deck[k], 0.005) << k;
  // Written into a set by number fraction, a bed drawn by its mass fractions holds those numbers.
  const params::ParticleParameters p = sizer::withSizeClasses({}, t);
  EXPECT_TRUE(p.fractionsByNumber);
  const auto n = params::numberFractions(p);
  for (std::size_t k = 0; k < n.size(); ++k) EXPECT_NEAR(n[k], t.rows[k].numberFraction, 1e-12);
}

TEST(SizerFile, ReadsDecimalCommaUnitsAndIndexColumns) {
  // Semicolons, a decimal comma, the unit in the header; the running index is not the size.
  auto m = sizer::readSizerFile(writeFile("a.csv", "Nr;Size [mm];Shape\n1;1,25;0,8\n2;1,5;0,9\n3;2,0;0,7\n"),
                                {.column = "Size", .unit = ""});
  EXPECT_EQ(m.decimalSeparator, ',');
  EXPECT_EQ(m.unit, "mm");
  EXPECT_EQ(m.unitFrom, "header");
  ASSERT_EQ(m.sizes.size(), 3u);
  EXPECT_DOUBLE_EQ(m.sizes[0], 1.25e-3);
  // A units row under the header, tabs, and one column besides the index found alone.
  m = sizer::readSizerFile(writeFile("b.txt", "Particle\tx\n\t[µm]\n1\t900.5\n2\t1100\n"));
  EXPECT_EQ(m.column, "x");
  EXPECT_EQ(m.unit, "um");
  EXPECT_DOUBLE_EQ(m.sizes[1], 1.1e-3);
  // One column and no header; --unit given.
  m = sizer::readSizerFile(writeFile("c.txt", "1.2\n1.3\n\n1.4\n"), {.column = "", .unit = "mm"});
  EXPECT_EQ(m.sizes.size(), 3u);
  EXPECT_DOUBLE_EQ(m.sizes[2], 1.4e-3);
  // A column by its number.
  m = sizer::readSizerFile(writeFile("d.csv", "a,b\n5,7\n6,9\n"), {.column = "2", .unit = ""});
  EXPECT_DOUBLE_EQ(m.sizes[1], 9e-6);
}

TEST(SizerFile, ErrorsNameTheLineAndColumn) {
  EXPECT_NE(errorOf(writeFile("a.csv", "id,x\n1,1.2\n2,abc\n")).find(":3:3:"), std::string::npos)
      << errorOf(powdertwin::testing::testFolder() / "a.csv");
  EXPECT_NE(errorOf(writeFile("b.csv", "id,x\n1,1.2\n2,-1\n")).find("positive"), std::string::npos);
  const std::string two = errorOf(writeFile("c.csv", "a,b\n1.5,2.5\n1.7,2.0\n"));
  EXPECT_NE(two.find("--column"), std::string::npos) << two;
  const std::string missing = errorOf(powdertwin::testing::testFolder() / "c.csv", {.column = "size", .unit = ""});
  EXPECT_NE(missing.find("'a', 'b'"), std::string::npos) << missing;
  EXPECT_NE(errorOf(writeFile("d.csv", "x\n")).find("no sizes"), std::string::npos);
}

TEST(SizeClasses, NumberFractionsInAParameterSet) {
  // Given by number fraction: the mass fractions follow at the class diameters, and the set
  // writes the number fractions back as given.
  const json j = {{"particles",
                   {{"size_distribution",
                     {{{"diameter", "1 mm"}, {"number_fraction", 0.8}}, {{"diameter", "2 mm"}, {"number_fraction", 0.2}}}}}}};
  const params::ParameterSet s = params::parameterSetFromJson(j, "t.json");
  EXPECT_TRUE(s.particles.fractionsByNumber);
  EXPECT_NEAR(s.particles.sizes[0].massFraction, 0.8 / (0.8 + 0.2 * 8.0), 1e-12);
  const json back = params::toJson(s)["particles"]["size_distribution"];
  EXPECT_NEAR(back[1]["number_fraction"].get<double>(), 0.2, 1e-12);
  EXPECT_FALSE(back[1].contains("mass_fraction"));
  EXPECT_EQ(params::toJson(params::parameterSetFromJson(params::toJson(s), "t.json")), params::toJson(s));

  const auto error = [](json sizes) {
    try {
      params::parameterSetFromJson({{"particles", {{"size_distribution", sizes}}}}, "t.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error({{{"diameter", "1 mm"}, {"number_fraction", 0.5}, {"mass_fraction", 0.5}}}).find("not both"),
            std::string::npos);
  EXPECT_NE(error({{{"diameter", "1 mm"}, {"number_fraction", 0.5}}, {{"diameter", "2 mm"}, {"mass_fraction", 0.5}}})
                .find("size_distribution[1].mass_fraction"),
            std::string::npos);
  EXPECT_NE(error({{{"diameter", "1 mm"}, {"number_fraction", 0.5}}, {{"diameter", "2 mm"}, {"number_fraction", 0.4}}})
                .find("add up to 1"),
            std::string::npos);
}
