// SPDX-License-Identifier: Apache-2.0
#pragma once
// Reads a whole file into memory with a clear error for a missing, unreadable or oversized file.
#include <cstddef>
#include <filesystem>
#include <string>

namespace powdertwin::text {

// Throws InputError naming `path` when it cannot be read or exceeds maxBytes.
std::string readFileBytes(const std::filesystem::path& path, std::size_t maxBytes = std::size_t(256) << 20);

}  // namespace powdertwin::text
