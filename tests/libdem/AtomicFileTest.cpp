// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "libdem/io/AtomicFile.h"
#include "tests/support/TestFolder.h"

namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(AtomicFile, WritesNewContentAndLeavesNoTemporary) {
  const fs::path dir = powdertwin::testing::testFolder();
  const fs::path target = dir / "out.txt";
  powdertwin::writeTextAtomically(target, "first");
  powdertwin::writeTextAtomically(target, "second");
  EXPECT_EQ(slurp(target), "second");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
}

TEST(AtomicFile, FailedWriteKeepsTheOldFile) {
  const fs::path dir = powdertwin::testing::testFolder();
  const fs::path target = dir / "out.txt";
  powdertwin::writeTextAtomically(target, "old");
  EXPECT_THROW(powdertwin::writeAtomically(target,
                                           [](const fs::path& tmp) {
                                             std::ofstream(tmp) << "half";
                                             throw std::runtime_error("killed");
                                           }),
               std::runtime_error);
  EXPECT_EQ(slurp(target), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
}

TEST(AtomicFile, MissingFolderIsNamed) {
  try {
    powdertwin::writeTextAtomically("/nonexistent-folder-xyz/out.txt", "x");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder-xyz"), std::string::npos);
  }
}
