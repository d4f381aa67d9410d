// SPDX-License-Identifier: Apache-2.0
#pragma once
// Runs the powdertwin program (POWDERTWIN_CLI) as a user's script would: its exit code and its
// output, for the command-line tests.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace powdertwin::clitest {

struct Result {
  int code;
  std::string out;
};

// stdout, and stderr too unless withStderr is false (for output a JSON parser reads).
inline Result run(const std::string& args, bool withStderr = true) {
  const std::string cmd = std::string(POWDERTWIN_CLI) + " " + args + (withStderr ? " 2>&1" : " 2>/dev/null");
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (p && fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = p ? pclose(p) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace powdertwin::clitest
