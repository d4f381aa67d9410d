// SPDX-License-Identifier: Apache-2.0
#pragma once
// Atomic output: write everything to a temporary file beside the target, then rename it
// over the target. A run killed half-way leaves the old file or the new one, never half a file.
#include <filesystem>
#include <functional>
#include <string_view>

namespace powdertwin {

// Calls write(tmpPath) and renames tmpPath to target when it returns; removes the temporary
// file and rethrows when write throws. The temporary lives in target's folder so the rename
// never crosses file systems.
void writeAtomically(const std::filesystem::path& target,
                     const std::function<void(const std::filesystem::path& tmpPath)>& write);

// Writes text (binary-exact) to target atomically.
void writeTextAtomically(const std::filesystem::path& target, std::string_view text);

}  // namespace powdertwin
