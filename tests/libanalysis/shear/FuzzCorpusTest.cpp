// SPDX-License-Identifier: Apache-2.0
// The fuzzer's minimised corpus (tests/fuzz/corpus/shear_export), replayed through the ordinary
// build: every input reads and evaluates, or is refused as InputError, never anything else.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "libanalysis/common/InputError.h"
#include "libanalysis/shear/ShearEvaluation.h"
#include "libanalysis/shear/ShearExportReader.h"
#include "tests/support/TestFolder.h"

using namespace powdertwin::shear;
namespace fs = std::filesystem;

TEST(ShearFuzzCorpus, EveryInputReadsOrIsRefusedAsInputError) {
  const fs::path folder = fs::path(POWDERTWIN_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / "shear_export";
  ASSERT_TRUE(fs::is_directory(folder)) << folder;
  std::size_t inputs = 0, evaluated = 0, refused = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ++inputs;
    try {
      const auto loci = evaluateShearExport(parseShearExport(bytes, entry.path().filename().string()));
      summarizeRepeats(loci);
      flowFunctions(loci);
      ++evaluated;
    } catch (const powdertwin::InputError& e) {
      EXPECT_FALSE(e.problem().empty()) << entry.path();
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << entry.path().filename() << ": " << e.what();
    }
  }
  EXPECT_GE(inputs, 20u);
  EXPECT_GT(evaluated, 0u);  // the corpus reaches the evaluation, not only the reader's errors
  EXPECT_GT(refused, 0u);
}

namespace {

// Everything a read gives, as text: the series, the points, the metadata and the dialect, or
// the error's message.
std::string outcomeOf(const fs::path& file, const ReadOptions& options) {
  try {
    const ShearExport e = readShearExport(file, options);
    std::string s = std::to_string(static_cast<int>(e.kind)) + "|" + e.dialect.encoding + "|" + e.dialect.lineEnding +
                    "|" + e.dialect.delimiter + "|" + e.dialect.decimalSeparator + "|" +
                    std::to_string(e.dialect.headerLine) + "|" + std::to_string(e.dialect.rows) + "\n";
    for (const auto& c : e.dialect.columns) s += c + ";";
    for (const auto& [k, v] : e.metadata.other) s += "\n" + k + "=" + v;
    s += "\n" + e.metadata.sample + e.metadata.cell + e.metadata.date;
    char buf[96];
    const auto& ser = e.series;
    for (std::size_t i = 0; i < ser.size(); ++i) {
      std::snprintf(buf, sizeof buf, "\n%.17g %.17g %.17g", ser.time[i], ser.normalStress[i], ser.shearStress[i]);
      s += buf;
      if (i < ser.lidHeight.size()) s += " " + std::to_string(ser.lidHeight[i]);
      if (i < ser.phase.size()) s += " " + std::to_string(static_cast<int>(ser.phase[i]));
    }
    for (const auto& l : e.loci)
      for (const auto& p : l.points) {
        std::snprintf(buf, sizeof buf, "\n%.17g %.17g %.17g %.17g", p.preshear.sigma, p.preshear.tau, p.sigma, p.tauPeak);
        s += buf;
      }
    return s;
  } catch (const powdertwin::InputError& e) {
    return std::string("error: ") + e.what();
  }
}

}  // namespace

// A large export is read in blocks of whole lines and parsed as it comes; read so with blocks
// of a few bytes, every input of the corpus and every bundled export must give what reading it
// at once gives: the same samples to the bit, the same metadata, or the same message.
TEST(ShearExportInBlocks, EveryInputReadsAsItDoesAtOnce) {
  ReadOptions blocks;
  blocks.streamAbove = 0;
  std::size_t inputs = 0;
  for (const char* folder : {"tests/fuzz/corpus/shear_export", "data/shear"}) {
    for (const auto& entry : fs::directory_iterator(fs::path(POWDERTWIN_SOURCE_DIR) / folder)) {
      if (!entry.is_regular_file() || entry.path().filename() == "README.md" || fs::file_size(entry.path()) == 0) continue;
      const std::string whole = outcomeOf(entry.path(), {});
      for (std::size_t size : {std::size_t(7), std::size_t(4096)}) {
        blocks.blockBytes = size;
        EXPECT_EQ(outcomeOf(entry.path(), blocks), whole) << entry.path() << " in blocks of " << size << " bytes";
      }
      ++inputs;
    }
  }
  EXPECT_GE(inputs, 250u);
}

TEST(ShearExportInBlocks, LineEndingsEncodingsAndErrorsAfterTheFirstBlock) {
  const fs::path dir = powdertwin::testing::testFolder();
  std::string rows;
  for (int i = 0; i < 3000; ++i) rows += std::to_string(i) + ";" + std::to_string(3000 + i % 7) + ";" + std::to_string(2000 + i % 5) + "\n";
  const std::string header = "Probe;NMC 622 \xE4\nZeit [s];Normalspannung [Pa];Schubspannung [Pa]\n";  // Latin-1 ä
  const auto write = [&](const std::string& name, std::string text) {
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
  };
  const auto withEnding = [](std::string t, const std::string& ending) {
    std::string o;
    for (char c : t) o += c == '\n' ? ending : std::string(1, c);
    return o;
  };
  ReadOptions blocks;
  blocks.streamAbove = 0;
  blocks.blockBytes = 1000;
  for (const char* ending : {"\n", "\r\n", "\r"}) {
    const fs::path f = write("endings.txt", withEnding(header + rows, ending));
    const ShearExport e = readShearExport(f, blocks);
    EXPECT_EQ(e.series.size(), 3000u) << ending;
    EXPECT_EQ(e.dialect.encoding, "Latin-1");
    EXPECT_EQ(e.metadata.sample, "NMC 622 \xC3\xA4");
    EXPECT_EQ(outcomeOf(f, blocks), outcomeOf(f, {}));
  }
  // A NUL byte far down the file, and a truncated last row: named where they are.
  const fs::path binary = write("binary.txt", header + rows + "3000;30" + std::string(1, '\0') + "00;2000\n");
  const std::string at = outcomeOf(binary, blocks);
  EXPECT_NE(at.find("binary.txt:3003:8: binary data"), std::string::npos) << at;
  EXPECT_EQ(at, outcomeOf(binary, {}));
  const fs::path cut = write("cut.txt", header + rows + "3000;3001");
  const std::string c = outcomeOf(cut, blocks);
  EXPECT_NE(c.find("truncated row"), std::string::npos) << c;
  EXPECT_EQ(c, outcomeOf(cut, {}));
}
