// SPDX-License-Identifier: Apache-2.0
#pragma once
// A progress bar on stderr for long runs: only on a terminal, so logs and pipes stay clean.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace powdertwin::cli {

class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : on_(enabled && ::isatty(STDERR_FILENO)) {}
  void show(const char* phase, double fraction) {
    if (!on_) return;
    const int width = 30;
    const int fill = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * width);
    std::fprintf(stderr, "\r%-10s [%s%s] %5.1f %%", phase, std::string(static_cast<std::size_t>(fill), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - fill), ' ').c_str(), 100.0 * fraction);
    std::fflush(stderr);
    shown_ = true;
  }
  void done() {
    if (on_ && shown_) std::fprintf(stderr, "\n");
    shown_ = false;
  }

 private:
  bool on_;
  bool shown_ = false;
};

}  // namespace powdertwin::cli
