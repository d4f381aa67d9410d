// SPDX-License-Identifier: Apache-2.0
#include "tests/support/TestFolder.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace powdertwin::testing {
namespace fs = std::filesystem;
namespace {

fs::path& program() {
  static fs::path folder;
  return folder;
}

// A test's name as a folder name: parameterised tests carry '/' in theirs.
std::string folderName(std::string name) {
  for (char& c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) c = '_';
  return name;
}

std::string testName(const ::testing::TestInfo& t) { return std::string(t.test_suite_name()) + "." + t.name(); }

// A new folder base/stem-XXXXXX whose name no other process has (mkdtemp).
fs::path uniqueFolder(const fs::path& base, const std::string& stem) {
  std::string pattern = (base / (stem + "-XXXXXX")).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  if (!::mkdtemp(name.data()))
    throw std::runtime_error("cannot make a folder for the tests in " + base.string() + ": " + std::strerror(errno));
  return fs::path(name.data());
}

// Removes a passed test's (or suite's) folder, keeps a failed one's and says where it is.
void closeFolder(const fs::path& folder, bool failed, const std::string& who) {
  std::error_code ec;
  if (!fs::exists(folder, ec)) return;
  if (failed) {
    std::printf("[  FILES   ] %s left its files in %s\n", who.c_str(), folder.c_str());
    std::fflush(stdout);
  } else {
    fs::remove_all(folder, ec);
  }
}

class FolderKeeper : public ::testing::EmptyTestEventListener {
  void OnTestEnd(const ::testing::TestInfo& t) override {
    closeFolder(program() / folderName(testName(t)), t.result()->Failed(), testName(t));
  }
  void OnTestSuiteEnd(const ::testing::TestSuite& s) override {
    closeFolder(program() / folderName(s.name()), s.ad_hoc_test_result().Failed() || s.Failed(), s.name());
  }
};

}  // namespace

const fs::path& programFolder() {
  if (program().empty()) throw std::logic_error("the test folders are not open (the test main opens them)");
  return program();
}

fs::path testFolder() {
  const ::testing::UnitTest& unit = *::testing::UnitTest::GetInstance();
  fs::path folder = programFolder();
  if (const ::testing::TestInfo* t = unit.current_test_info()) folder /= folderName(testName(*t));
  else if (const ::testing::TestSuite* s = unit.current_test_suite()) folder /= folderName(s->name());
  fs::create_directories(folder);
  return folder;
}

fs::path testFolder(const std::string& name) {
  const fs::path folder = testFolder() / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

void openTestFolders(const std::string& name) {
  program() = uniqueFolder(fs::temp_directory_path(), "powdertwin-" + folderName(name));
  // Before any test (or thread) runs: the tests, the programs they start and the libraries
  // all take their temporary files from here. TEST_TMPDIR is GoogleTest's own.
  ::setenv("TMPDIR", program().c_str(), 1);
  ::setenv("TEST_TMPDIR", (program().string() + "/").c_str(), 1);
  std::printf("[  FILES   ] the tests write into %s\n", program().c_str());
  std::fflush(stdout);
  ::testing::UnitTest::GetInstance()->listeners().Append(new FolderKeeper);
}

void closeTestFolders(bool passed) {
  if (program().empty()) return;
  if (passed) {
    std::error_code ec;
    fs::remove_all(program(), ec);
    return;
  }
  std::printf("[  FILES   ] the files of this run are kept in %s\n", program().c_str());
  std::fflush(stdout);
}

}  // namespace powdertwin::testing
