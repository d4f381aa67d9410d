// SPDX-License-Identifier: Apache-2.0
// Reading other engines' output: gzipped dumps with spins, the shear deck's record, and the errors
// that name the file and the line.
#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>

#include "libanalysis/common/InputError.h"
#include "libanalysis/export/EngineDump.h"
#include "libanalysis/export/EngineShearRecord.h"
#include "tests/support/TestFolder.h"

using namespace powdertwin;
namespace fs = std::filesystem;

namespace {
const char* kDump =
    "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n-1 1\n"
    "ITEM: ATOMS id type x y z vx vy vz radius omegax omegay omegaz\n"
    "2 1 0.1 0.2 0.3 1 2 3 0.001 4 5 6\n1 1 -0.1 -0.2 -0.3 0 0 0 0.001 0 0 -7\n";

void writeGz(const fs::path& file, const std::string& text) {
  gzFile gz = gzopen(file.c_str(), "wb");
  ASSERT_NE(gz, nullptr);
  gzwrite(gz, text.data(), static_cast<unsigned>(text.size()));
  gzclose(gz);
}
}  // namespace

TEST(EngineFiles, GzippedDumpWithSpinsReads) {
  const fs::path file = powdertwin::testing::testFolder() / "test.dump.gz";
  writeGz(file, std::string(kDump) + kDump);
  std::size_t snaps = 0;
  const std::size_t n = exchange::readEngineDump(file, [&](const exchange::DumpSnapshot& s) {
    ++snaps;
    ASSERT_EQ(s.atoms.size(), 2u);
    EXPECT_TRUE(s.hasAngularVelocity);
    EXPECT_EQ(s.atoms[0].id, 2);
    EXPECT_DOUBLE_EQ(s.atoms[0].wy, 5.0);
    EXPECT_DOUBLE_EQ(s.atoms[1].wz, -7.0);
  });
  EXPECT_EQ(n, 2u);
  EXPECT_EQ(snaps, 2u);
}

TEST(EngineFiles, TruncatedGzipIsAnErrorNamingTheFile) {
  const fs::path whole = powdertwin::testing::testFolder() / "whole.dump.gz";
  std::string text;
  for (int i = 0; i < 200; ++i) text += kDump;
  writeGz(whole, text);
  std::ifstream in(whole, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path cut = powdertwin::testing::testFolder() / "cut.dump.gz";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  try {
    exchange::readEngineDump(cut, [](const exchange::DumpSnapshot&) {});
    FAIL() << "a truncated gzip dump was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), cut.string());
  }
}

TEST(EngineFiles, ShearRecordBecomesTheInstrumentsSeries) {
  const fs::path file = powdertwin::testing::testFolder() / "shear-raw.txt";
  std::ofstream(file) << "# step time Fx Fy Fz Tx Ty Tz zlid phase cycle\n"
                      << "333 0.01 0 0 2.4 0 0 0.05 0.02 1 1\n"
                      << "666 0.02 0 0 4.8 0 0 0.10 0.0199 2 1\n"
                      << "999 0.03 0 0 4.8 0 0 0.00 0.0199 0 1\n";
  const shear::ShearSeries s = exchange::readEngineShearRecord(file, 0.002, 0.0001);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_DOUBLE_EQ(s.normalStress[0], 1200.0);
  EXPECT_DOUBLE_EQ(s.shearStress[1], 1000.0);
  EXPECT_EQ(s.phase[0], shear::ShearPhase::PreShear);
  EXPECT_EQ(s.phase[1], shear::ShearPhase::ShearToFailure);
  EXPECT_EQ(s.phase[2], shear::ShearPhase::Unknown);
  EXPECT_DOUBLE_EQ(s.lidHeight[1], 0.0199);

  std::ofstream(file) << "# step time Fx Fy Fz Tx Ty Tz zlid phase cycle\n333 0.01 0 0 2.4 0 0 0.05 0.02 1 1\n"
                      << "666 0.02 0 0 4.8 0 0\n";
  try {
    exchange::readEngineShearRecord(file, 0.002, 0.0001);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3u);
    EXPECT_NE(e.problem().find("truncated"), std::string::npos) << e.what();
  }
  std::ofstream(file) << "# step time Fx Fy Tx Ty Tz zlid phase cycle\n";
  try {
    exchange::readEngineShearRecord(file, 0.002, 0.0001);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.problem().find("\"Fz\""), std::string::npos) << e.what();
  }
}

TEST(EngineFiles, AColumnNamedTwiceIsRefused) {
  // A header naming a column twice once made the readers index past a row's values.
  try {
    exchange::parseEngineDump("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n-1 1\n"
                              "ITEM: ATOMS x x y z radius\n0 0 0 0.001\n",
                              "twice.dump", [](const exchange::DumpSnapshot&) {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 9u);
    EXPECT_NE(e.problem().find("\"x\" twice"), std::string::npos) << e.what();
  }
  try {
    exchange::parseEngineShearRecord("# time time Fz Tz zlid phase\n0.01 0.01 1 1 0.02 1\n", "twice.txt", 0.002, 0.0001);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1u);
  }
}

TEST(EngineFiles, AStepCountBeyondSixtyFourBitsIsRefused) {
  // Found by fuzzing: converting 2.3e20 to a 64-bit step was undefined behaviour.
  try {
    exchange::parseEngineDump("ITEM: TIMESTEP\n233333333333333333133\nITEM: NUMBER OF ATOMS\n0\n", "huge.dump",
                              [](const exchange::DumpSnapshot&) {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2u);
    EXPECT_NE(e.problem().find("the time step is not a step count: \"233333333333333333133\""), std::string::npos)
        << e.what();
  }
}

TEST(EngineFiles, AnAtomCountTheFileDoesNotHoldIsATruncatedDumpNotAnAllocation) {
  // Found by fuzzing: a count of 819,999,483 with one atom line asked for 64 GB before reading it.
  try {
    exchange::parseEngineDump("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n819999483\nITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n"
                              "-1 1\nITEM: ATOMS id type x y z radius\n1 1 0 0 0 0.001\n",
                              "claims.dump", [](const exchange::DumpSnapshot&) {});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 11u);
    EXPECT_NE(e.problem().find("the dump ends where an atom line was expected"), std::string::npos) << e.what();
  }
}

TEST(EngineFiles, AnAtomTypeOrIdThatIsNoWholeNumberIsRefused) {
  // Found by fuzzing: a type of 1.2e11 was converted to an int, undefined behaviour.
  const std::string head =
      "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n-1 1\n"
      "ITEM: ATOMS id type x y z radius\n";
  const std::pair<std::string, std::string> cases[] = {
      {"1 119312000000 0 0 0 0.001", "the atom type (column 2) is not a whole number from 1 to 2147483647"},
      {"1 1.5 0 0 0 0.001", "the atom type (column 2) is not a whole number"},
      {"1 0 0 0 0 0.001", "the atom type (column 2) is not a whole number"},
      {"3e19 1 0 0 0 0.001", "the atom id (column 1) is not a whole number from 0 to 9.2e18"},
      {"nan 1 0 0 0 0.001", "column 1 is not a number: \"nan\""},
  };
  for (const auto& [row, message] : cases) {
    SCOPED_TRACE(row);
    try {
      exchange::parseEngineDump(head + row + "\n", "bad.dump", [](const exchange::DumpSnapshot&) {});
      FAIL() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "bad.dump");
      EXPECT_EQ(e.line(), 10u);
      EXPECT_NE(e.problem().find(message), std::string::npos) << e.what();
    }
  }
}
