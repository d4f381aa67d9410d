// SPDX-License-Identifier: Apache-2.0
// The tolerant reader: what it accepts, and the error (line, column, what was expected) for
// each class of broken input. A bad file never yields numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "libanalysis/common/InputError.h"
#include "libanalysis/shear/ShearEvaluation.h"
#include "libanalysis/shear/ShearExportReader.h"
#include "libanalysis/shear/ShearExportWriter.h"
#include "libanalysis/shear/SyntheticShearTest.h"

using namespace powdertwin;
using namespace powdertwin::shear;

namespace {

struct Failure {
  std::size_t line = 0, column = 0;
  std::string problem;
};

Failure failureOf(const std::string& text, const ReadOptions& options = {}) {
  try {
    const ShearExport e = parseShearExport(text, "bad.txt", options);
    evaluateShearExport(e);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.txt");
    return {e.line(), e.column(), e.problem()};
  }
  ADD_FAILURE() << "accepted:\n" << text.substr(0, 200);
  return {};
}

const char* kGood =
    "Sample;NMC-622\n"
    "Zeit [s];Normalspannung [kPa];Schubspannung [kPa]\n"
    "0,0;4,000;0,100\n"
    "1,0;4,000;0,500\n"
    "2,0;4,000;0,900\n";

}  // namespace

TEST(ShearExportReader, ReadsGermanSemicolonDecimalCommaWithUnits) {
  const ShearExport e = parseShearExport(kGood, "good.txt");
  EXPECT_EQ(e.metadata.sample, "NMC-622");
  ASSERT_EQ(e.series.size(), 3u);
  EXPECT_DOUBLE_EQ(e.series.normalStress[1], 4000.0);
  EXPECT_DOUBLE_EQ(e.series.shearStress[2], 900.0);
  EXPECT_EQ(e.dialect.delimiter, "semicolon");
  EXPECT_EQ(e.dialect.decimalSeparator, ',');
}

TEST(ShearExportReader, ConvertsMinutesForcesAndMillimetres) {
  const std::string text =
      "Shear area [cm²]\t25\n"
      "Time (min)\tNormal force (N)\tShear force (N)\tLid height (mm)\n"
      "0.5\t10\t5\t12.5\n"
      "1.0\t10\t6\t12.4\n"
      "1.5\t10\t7\t12.3\n";
  const ShearExport e = parseShearExport(text, "f.txt");
  ASSERT_TRUE(e.metadata.shearArea);
  EXPECT_NEAR(*e.metadata.shearArea, 25e-4, 1e-15);
  EXPECT_NEAR(e.series.time[1], 60.0, 1e-12);
  EXPECT_NEAR(e.series.normalStress[0], 10 / 25e-4, 1e-9);
  EXPECT_NEAR(e.series.shearStress[2], 7 / 25e-4, 1e-9);
  EXPECT_NEAR(e.series.lidHeight[0], 12.5e-3, 1e-15);
}

TEST(ShearExportReader, ColumnMappingReadsAHeaderlessTable) {
  const std::string text = "0 3.9 0.1 x\n1 4.0 0.4 y\n2 4.1 0.8 z\n";
  // Blanks are no delimiter: the same table with commas.
  std::string csv = text;
  for (auto& c : csv)
    if (c == ' ') c = ',';
  ReadOptions o;
  o.columns = parseColumnMapping("time=1:s, normal=2:kPa, shear=3:kPa");
  const ShearExport e = parseShearExport(csv, "m.csv", o);
  ASSERT_EQ(e.series.size(), 3u);
  EXPECT_DOUBLE_EQ(e.series.normalStress[2], 4100.0);
  EXPECT_THROW(parseColumnMapping("speed=1"), std::invalid_argument);
  EXPECT_THROW(parseColumnMapping("time=1:furlong"), std::invalid_argument);
  EXPECT_THROW(parseColumnMapping("time=0"), std::invalid_argument);
}

TEST(ShearExportReader, TypedPointsTableSplitsLociByTest) {
  const std::string text =
      "Test,σ_pre [kPa],τ_pre [kPa],σ_sh [kPa],τ_sh [kPa]\n"
      "1,4,2.7,0.8,0.85\n1,4,2.7,1.6,1.38\n1,4,2.7,2.4,1.91\n"
      "2,4,2.8,0.8,0.88\n2,4,2.8,1.6,1.40\n";
  const ShearExport e = parseShearExport(text, "p.csv");
  ASSERT_EQ(e.kind, ShearExport::Kind::EvaluatedPoints);
  ASSERT_EQ(e.loci.size(), 2u);
  EXPECT_EQ(e.loci[0].points.size(), 3u);
  EXPECT_NEAR(e.loci[1].preshear.tau, 2800, 1e-9);
  EXPECT_FALSE(e.loci[0].points[0].hasSteady);
  EXPECT_EQ(evaluateShearExport(e).size(), 2u);
}

TEST(ShearExportReaderErrors, EmptyFile) {
  const Failure f = failureOf("");
  EXPECT_NE(f.problem.find("empty"), std::string::npos) << f.problem;
}

TEST(ShearExportReaderErrors, NoBreakSpacesOnly) {
  // UTF-8 and Latin-1 no-break spaces, alone or with line breaks: once a segmentation fault.
  for (const std::string& text : {std::string("\xC2\xA0"), std::string("\xA0\xA0\xA0"),
                                 std::string("\xC2\xA0\r\n\xC2\xA0\t\n"), std::string("\n\xA0\n")}) {
    try {
      parseShearExport(text, "nbsp.txt");
      FAIL() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "nbsp.txt");
      EXPECT_NE(e.problem().find("white space"), std::string::npos) << e.what();
    }
  }
}

TEST(ShearExportReaderErrors, TruncatedRow) {
  const Failure f = failureOf(std::string(kGood) + "3,0;4,000\n");
  EXPECT_EQ(f.line, 6u);
  EXPECT_EQ(f.column, 10u);  // just after the last character
  EXPECT_NE(f.problem.find("truncated"), std::string::npos) << f.problem;
}

TEST(ShearExportReaderErrors, TextInANumber) {
  const Failure f = failureOf(std::string(kGood) + "3,0;4,000;abc\n");
  EXPECT_EQ(f.line, 6u);
  EXPECT_EQ(f.column, 11u);
  EXPECT_NE(f.problem.find("expected a number for shear stress [kPa]"), std::string::npos) << f.problem;
}

TEST(ShearExportReaderErrors, NaNInANumber) {
  const Failure f = failureOf(std::string(kGood) + "3,0;NaN;0,9\n");
  EXPECT_EQ(f.line, 6u);
  EXPECT_EQ(f.column, 5u);
  EXPECT_NE(f.problem.find("'NaN'"), std::string::npos) << f.problem;
}

TEST(ShearExportReaderErrors, TimeGoingBackwards) {
  const Failure f = failureOf(std::string(kGood) + "1,5;4,000;0,9\n");
  EXPECT_EQ(f.line, 6u);
  EXPECT_EQ(f.column, 1u);
  EXPECT_NE(f.problem.find("backwards"), std::string::npos) << f.problem;
}

TEST(ShearExportReaderErrors, NoShearColumn) {
  const Failure f = failureOf("Zeit [s];Normalspannung [kPa];Winkel [°]\n0;4;1\n1;4;2\n2;4;3\n");
  EXPECT_EQ(f.line, 1u);
  EXPECT_NE(f.problem.find("no shear stress column"), std::string::npos) << f.problem;
}

TEST(ShearExportReaderErrors, BinaryGarbage) {
  const Failure f = failureOf(std::string("PK\x03\x04\x14\0\x06\0", 8) + "garbage");
  EXPECT_EQ(f.line, 1u);
  EXPECT_EQ(f.column, 3u);
  EXPECT_NE(f.problem.find("binary"), std::string::npos) << f.problem;
}

TEST(ShearExportReaderErrors, UnknownUnit) {
  const Failure f = failureOf("Time [s];Normal stress [psi];Shear stress [Pa]\n0;4;1\n1;4;2\n2;4;3\n");
  EXPECT_EQ(f.line, 1u);
  EXPECT_EQ(f.column, 10u);
  EXPECT_NE(f.problem.find("unknown unit 'psi'"), std::string::npos) << f.problem;
}

TEST(ShearExportReaderErrors, MissingUnit) {
  const Failure f = failureOf("Time [s];Normal stress;Shear stress [Pa]\n0;4;1\n1;4;2\n2;4;3\n");
  EXPECT_EQ(f.line, 1u);
  EXPECT_NE(f.problem.find("has no unit"), std::string::npos) << f.problem;
}

TEST(ShearExportReaderErrors, ForcesWithoutShearArea) {
  const Failure f = failureOf("Time [s];Normal force [N];Shear force [N]\n0;4;1\n1;4;2\n2;4;3\n");
  EXPECT_NE(f.problem.find("shear area"), std::string::npos) << f.problem;
}

TEST(ShearExportReaderErrors, NoHeader) {
  const Failure f = failureOf("a;b;c\n1;2;3\n4;5;6\n");
  EXPECT_NE(f.problem.find("no header"), std::string::npos) << f.problem;
}

TEST(ShearExportReaderErrors, HeaderWithoutData) {
  const Failure f = failureOf("Time [s];Normal stress [Pa];Shear stress [Pa]\n");
  EXPECT_NE(f.problem.find("not followed by any data"), std::string::npos) << f.problem;
}

TEST(ShearExportReaderErrors, SeriesWithoutShearPoints) {
  // Readable, but only a pre-shear: the evaluation says what is missing, naming the file.
  std::string text = "Time [s];Normal stress [Pa];Shear stress [Pa]\n";
  for (int i = 0; i < 60; ++i) text += std::to_string(i) + ";4000;" + std::to_string(2500.0 * (1 - std::exp(-i / 4.0))) + "\n";
  const Failure f = failureOf(text);
  EXPECT_NE(f.problem.find("no shear to failure"), std::string::npos) << f.problem;
}

TEST(ShearExportReaderErrors, BadMetadataValue) {
  const Failure f = failureOf("Shear area [cm²];lots\nTime [s];Normal force [N];Shear force [N]\n0;4;1\n1;4;2\n2;4;3\n");
  EXPECT_EQ(f.line, 1u);
  EXPECT_EQ(f.column, 18u);
  EXPECT_NE(f.problem.find("shear area"), std::string::npos) << f.problem;
}

TEST(ShearSegmentation, FindsSeveralLociInOneSeriesWithoutLabels) {
  std::vector<LocusTruth> loci;
  for (double sp : {10e3, 3e3, 8e3, 5e3}) loci.push_back(locusFromFlowability(sp, 30, 6.5));
  SynthesisOptions o;
  o.tauNoise = 2;
  o.sigmaNoise = 2;
  const ShearSeries s = synthesizeShearTest(loci, o, 3);
  const auto found = segmentShearSeries(s);
  ASSERT_EQ(found.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(found[i].preshear.sigma, loci[i].sigmaPre, 0.005 * loci[i].sigmaPre);
    ASSERT_EQ(found[i].points.size(), 4u);
    EXPECT_EQ(found[i].preshears.size(), 4u);
    const LocusEvaluation e = evaluateLocus(found[i]);
    EXPECT_NEAR(e.sigma1, loci[i].sigma1, 0.01 * loci[i].sigma1);
    EXPECT_NEAR(e.ffc, loci[i].ffc, 0.1 * loci[i].ffc);
  }
}

TEST(ShearExportReader, TypedPointsTablesRoundTripInBothDialects) {
  std::vector<ShearPoints> loci(2);
  for (std::size_t l = 0; l < 2; ++l) {
    const LocusTruth t = locusFromFlowability(4000 + 1000.0 * static_cast<double>(l), 31, 6.5, 0.9);
    loci[l].preshear = {t.sigmaPre, t.tauPre};
    for (double f : t.shearFractions) {
      ShearToFailure p;
      p.sigma = f * t.sigmaPre;
      p.tauPeak = t.tauPeakAt(p.sigma);
      p.tauSteady = 0.9 * p.tauPeak;
      p.hasSteady = true;
      p.preshear = loci[l].preshear;
      loci[l].points.push_back(p);
    }
  }
  ShearMetadata md;
  md.sample = "Schüttgut α";
  for (ExportStyle style : {germanSemicolonStyle(), commaKpaMinutesStyle()}) {
    SCOPED_TRACE(style.name);
    const ShearExport back = parseShearExport(writeShearPointsTable(loci, md, style), "points.txt");
    ASSERT_EQ(back.kind, ShearExport::Kind::EvaluatedPoints);
    ASSERT_EQ(back.loci.size(), 2u);
    // Latin-1 cannot hold α: the writer puts '?' there, everything else survives.
    EXPECT_EQ(back.metadata.sample, style.encoding == ExportStyle::Encoding::Latin1 ? "Schüttgut ?" : "Schüttgut α");
    for (std::size_t l = 0; l < 2; ++l) {
      ASSERT_EQ(back.loci[l].points.size(), 4u);
      EXPECT_NEAR(back.loci[l].preshear.tau, loci[l].preshear.tau, 0.06);
      for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_NEAR(back.loci[l].points[k].sigma, loci[l].points[k].sigma, 0.06);
        EXPECT_NEAR(back.loci[l].points[k].tauPeak, loci[l].points[k].tauPeak, 0.06);
        EXPECT_NEAR(back.loci[l].points[k].tauSteady, loci[l].points[k].tauSteady, 0.06);
      }
    }
  }
}

TEST(ShearExportReader, MapsColumnsByHeaderTextAndReadsAUnitsRow) {
  const std::string text =
      "Messwert A\tMesswert B\tMesswert C\n"
      "[s]\t[kPa]\t[kPa]\n"
      "0\t4,0\t0,1\n1\t4,0\t0,5\n2\t4,0\t0,9\n";
  ReadOptions o;
  o.columns = parseColumnMapping("time=Messwert A,normal=Messwert B,shear=Messwert C");
  const ShearExport e = parseShearExport(text, "named.txt", o);
  ASSERT_EQ(e.series.size(), 3u);
  EXPECT_DOUBLE_EQ(e.series.shearStress[2], 900.0);
  EXPECT_DOUBLE_EQ(e.series.time[1], 1.0);
  o.columns = parseColumnMapping("time=Messwert A,normal=Messwert B,shear=Messwert Z");
  EXPECT_THROW(parseShearExport(text, "named.txt", o), InputError);
}

TEST(ShearExportReader, AResultsBlockAfterABlankLineEndsTheSeries) {
  const std::string text = std::string(kGood) + "\nErgebnisse\nffc;6,5\n";
  const ShearExport e = parseShearExport(text, "trailer.txt");
  EXPECT_EQ(e.series.size(), 3u);
  ASSERT_EQ(e.metadata.other.size(), 1u);
  EXPECT_NE(e.metadata.other.begin()->second.find("ffc;6,5"), std::string::npos);
  // Without the blank line it is text in the data: an error, not a silent stop.
  const Failure f = failureOf(std::string(kGood) + "Ergebnisse\n");
  EXPECT_EQ(f.line, 6u);
}
