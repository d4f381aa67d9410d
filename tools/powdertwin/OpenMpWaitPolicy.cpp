// SPDX-License-Identifier: Apache-2.0
#include "tools/powdertwin/OpenMpWaitPolicy.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace powdertwin::cli {

void preferPassiveOpenMpWait() {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (cmdline.empty()) return;
  std::vector<std::string> args;
  std::string::size_type start = 0;
  while (start < cmdline.size()) {
    const auto end = cmdline.find('\0', start);
    args.push_back(cmdline.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::setenv("OMP_WAIT_POLICY", "passive", 1);
  ::execv("/proc/self/exe", argv.data());
  // exec failed: carry on in this process with the default policy.
  ::unsetenv("OMP_WAIT_POLICY");
}

}  // namespace powdertwin::cli
