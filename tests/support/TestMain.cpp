// SPDX-License-Identifier: Apache-2.0
// The main of every GoogleTest program of the project: GoogleTest's, with a temporary folder of
// the program's own around the run (tests/support/TestFolder.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/support/TestFolder.h"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // Listing the tests (ctest's discovery) writes nothing, so it gets no folder.
  if (GTEST_FLAG_GET(list_tests)) return RUN_ALL_TESTS();
  // The folder is named after the one test ctest runs, else after the program.
  std::string name = std::filesystem::path(argv[0]).filename().string();
  const std::string filter = GTEST_FLAG_GET(filter);
  if (!filter.empty() && filter.find_first_of("*?:-") == std::string::npos) name = filter;
  powdertwin::testing::openTestFolders(name);
  const int code = RUN_ALL_TESTS();
  powdertwin::testing::closeTestFolders(code == 0);
  return code;
}
