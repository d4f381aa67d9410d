// SPDX-License-Identifier: Apache-2.0
#pragma once
// The fuzzers' committed corpora (tests/fuzz/corpus/NAME), replayed through the ordinary build's
// test suites, so that every input the fuzzer kept runs in CI too: each must read or be refused
// with the reader's own error, and the corpus must reach both outcomes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

namespace powdertwin::testing {

struct CorpusOutcome {
  std::size_t inputs = 0, read = 0, refused = 0;
};

// `read` returns normally when the input is usable and throws one of the reader's error types
// Errors... when not; anything else thrown fails the test, naming the input.
template <class... Errors>
CorpusOutcome replayCorpus(const std::string& name, const std::function<void(const std::filesystem::path&)>& read) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::path(POWDERTWIN_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / name;
  CorpusOutcome o;
  EXPECT_TRUE(fs::is_directory(folder)) << folder;
  if (!fs::is_directory(folder)) return o;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (!entry.is_regular_file()) continue;
    ++o.inputs;
    try {
      read(entry.path());
      ++o.read;
    } catch (const std::exception& e) {
      if ((dynamic_cast<const Errors*>(&e) || ...)) {
        EXPECT_NE(std::string(e.what()), "") << entry.path();
        ++o.refused;
      } else {
        ADD_FAILURE() << name << "/" << entry.path().filename().string() << ": " << e.what();
      }
    }
  }
  return o;
}

}  // namespace powdertwin::testing
