// SPDX-License-Identifier: Apache-2.0
#include "libdem/io/AtomicFile.h"

#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace powdertwin {
namespace fs = std::filesystem;

namespace {
fs::path temporaryBeside(const fs::path& target) {
  // The pid plus a random tag keeps two writers of the same target from sharing a temporary.
  std::random_device rd;
  const auto tag = std::to_string(::getpid()) + "-" + std::to_string(rd());
  fs::path tmp = target;
  tmp += ".tmp-" + tag;
  return tmp;
}
}  // namespace

void writeAtomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
  if (target.has_parent_path() && !fs::exists(target.parent_path())) {
    throw std::runtime_error("cannot write '" + target.string() + "': folder '" +
                             target.parent_path().string() + "' does not exist");
  }
  const fs::path tmp = temporaryBeside(target);
  try {
    write(tmp);
    fs::rename(tmp, target);
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
}

void writeTextAtomically(const fs::path& target, std::string_view text) {
  writeAtomically(target, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot open '" + tmp.string() + "' for writing");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) throw std::runtime_error("write to '" + tmp.string() + "' failed (disk full?)");
  });
}

}  // namespace powdertwin
