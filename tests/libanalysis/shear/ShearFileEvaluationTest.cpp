// SPDX-License-Identifier: Apache-2.0
// A long export evaluated part by part while it is read gives the loci of the whole series; one
// read at once is untouched.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "libanalysis/common/InputError.h"
#include "libanalysis/shear/ShearExportWriter.h"
#include "libanalysis/shear/ShearFileEvaluation.h"
#include "libanalysis/shear/SyntheticShearTest.h"
#include "tests/support/TestFolder.h"

namespace fs = std::filesystem;
using namespace powdertwin::shear;

namespace {

fs::path writeExport(const ShearSeries& series, const ExportStyle& style, const std::string& name) {
  const fs::path file = powdertwin::testing::testFolder() / name;
  std::ofstream(file, std::ios::binary) << writeShearSeries(series, style);
  return file;
}

// A flow function run again and again: loci at 3, 5, 8 and 10 kPa in turn.
ShearSeries flowFunctionRun(std::size_t loci, bool labels, std::uint64_t seed) {
  const double levels[] = {3000.0, 5000.0, 8000.0, 10000.0};
  std::vector<LocusTruth> truths;
  for (std::size_t k = 0; k < loci; ++k) truths.push_back(locusFromFlowability(levels[k % 4], 30.0, 6.0));
  SynthesisOptions o;
  o.labelPhases = labels;
  return synthesizeShearTest(truths, o, seed);
}

void expectSameLoci(const std::vector<EvaluatedLocus>& parts, const std::vector<EvaluatedLocus>& whole, double rel) {
  ASSERT_EQ(parts.size(), whole.size());
  for (std::size_t i = 0; i < whole.size(); ++i) {
    SCOPED_TRACE("locus " + std::to_string(i + 1));
    const LocusEvaluation& a = parts[i].result;
    const LocusEvaluation& b = whole[i].result;
    EXPECT_EQ(parts[i].index, i);
    EXPECT_EQ(parts[i].nominalPreshear, whole[i].nominalPreshear);
    ASSERT_EQ(a.valid(), b.valid()) << a.problem << " / " << b.problem;
    ASSERT_EQ(a.measured.points.size(), b.measured.points.size());
    ASSERT_EQ(a.measured.preshears.size(), b.measured.preshears.size());
    EXPECT_NEAR(a.measured.preshear.sigma, b.measured.preshear.sigma, rel * b.measured.preshear.sigma);
    EXPECT_NEAR(a.measured.preshear.tau, b.measured.preshear.tau, rel * b.measured.preshear.tau);
    for (std::size_t j = 0; j < b.measured.points.size(); ++j) {
      const ShearToFailure& p = a.measured.points[j];
      const ShearToFailure& q = b.measured.points[j];
      EXPECT_NEAR(p.sigma, q.sigma, rel * q.sigma);
      EXPECT_NEAR(p.tauPeak, q.tauPeak, rel * q.tauPeak);
      EXPECT_EQ(p.timePeak, q.timePeak);
      EXPECT_EQ(p.hasSteady, q.hasSteady);
      if (q.hasSteady) {
        EXPECT_NEAR(p.tauSteady, q.tauSteady, rel * q.tauSteady);
      }
    }
    if (!b.valid()) continue;
    EXPECT_NEAR(a.sigma1, b.sigma1, rel * b.sigma1);
    EXPECT_NEAR(a.sigmaC, b.sigmaC, rel * b.sigmaC);
    EXPECT_NEAR(a.ffc, b.ffc, rel * b.ffc);
  }
}

std::vector<EvaluatedLocus> atOnce(const fs::path& file) { return evaluateShearExport(readShearExport(file)); }

}  // namespace

TEST(ShearFileEvaluation, ALongRunEvaluatedPartByPartGivesTheLociOfTheWholeSeries) {
  // 24 loci at 1 Hz, 9,000 samples; looked at every 1,500 samples.
  for (const bool labels : {false, true}) {
    SCOPED_TRACE(labels ? "phase labels" : "no labels");
    ExportStyle style = germanSemicolonStyle();
    style.phaseColumn = labels;
    const fs::path file = writeExport(flowFunctionRun(24, labels, 11), style, labels ? "labels.txt" : "plain.txt");
    const ShearFileEvaluation parts = evaluateShearFile(file, {}, {}, {}, 1500);
    const std::vector<EvaluatedLocus> whole = atOnce(file);
    EXPECT_GE(parts.parts, 4u) << "the series was not cut";
    EXPECT_EQ(whole.size(), 24u);
    EXPECT_EQ(parts.exported.dialect.rows, readShearExport(file).dialect.rows);
    EXPECT_EQ(parts.exported.series.size(), 0u) << "the series is not kept";
    expectSameLoci(parts.loci, whole, 1e-3);
    fs::remove(file);
  }
}

TEST(ShearFileEvaluation, ReadAtOnceItIsTheWholeSeriesEvaluation) {
  const fs::path file = writeExport(flowFunctionRun(6, false, 5), englishTabStyle(), "once.txt");
  const ShearFileEvaluation once = evaluateShearFile(file);
  EXPECT_EQ(once.parts, 1u);
  expectSameLoci(once.loci, atOnce(file), 0.0);
  // The same when the batch is too short to hold a locus: never cut in the middle of one.
  const ShearFileEvaluation tiny = evaluateShearFile(file, {}, {}, {}, 40);
  EXPECT_GT(tiny.parts, 1u);
  expectSameLoci(tiny.loci, atOnce(file), 1e-3);
  fs::remove(file);
}

TEST(ShearFileEvaluation, RepeatsAtOnePreshearLevelAreNeverCutApart) {
  // Six loci at 5 kPa in a row are one locus for the whole-series segmentation: no part may
  // split them.
  std::vector<LocusTruth> truths(6, locusFromFlowability(5000.0, 30.0, 6.0));
  const fs::path file = writeExport(synthesizeShearTest(truths, {}, 3), englishTabStyle(), "repeats.txt");
  const ShearFileEvaluation parts = evaluateShearFile(file, {}, {}, {}, 300);
  EXPECT_EQ(parts.parts, 1u);
  expectSameLoci(parts.loci, atOnce(file), 0.0);
  fs::remove(file);
}

TEST(ShearFileEvaluation, TheBundledExportsGiveTheirLociWhateverTheBatch) {
  const fs::path folder = fs::path(POWDERTWIN_SOURCE_DIR) / "data" / "shear";
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() != ".txt" && entry.path().extension() != ".csv") continue;
    SCOPED_TRACE(entry.path().filename().string());
    std::vector<EvaluatedLocus> whole;
    try {
      whole = atOnce(entry.path());
    } catch (const powdertwin::InputError&) {
      continue;  // the bundled files that show a refusal
    }
    ++files;
    expectSameLoci(evaluateShearFile(entry.path()).loci, whole, 0.0);
    expectSameLoci(evaluateShearFile(entry.path(), {}, {}, {}, 64).loci, whole, 1e-3);
  }
  EXPECT_GE(files, 6u);
}

TEST(ShearFileEvaluation, AProblemInALaterPartNamesTheFileAndTheLine) {
  const ShearSeries series = flowFunctionRun(12, false, 2);
  std::string text = writeShearSeries(series, englishTabStyle());
  // A row near the end that lost its last fields.
  const std::size_t at = text.rfind('\t', text.size() * 9 / 10);
  text.erase(at, text.find('\n', at) - at);
  const fs::path file = powdertwin::testing::testFolder() / "cut.txt";
  std::ofstream(file, std::ios::binary) << text;
  try {
    evaluateShearFile(file, {}, {}, {}, 500);
    FAIL() << "a truncated row was accepted";
  } catch (const powdertwin::InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_GT(e.line(), 1000u);
    EXPECT_NE(std::string(e.what()).find("truncated row"), std::string::npos) << e.what();
  }
  fs::remove(file);
}
