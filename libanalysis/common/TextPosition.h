// SPDX-License-Identifier: Apache-2.0
#pragma once
// Where a byte offset lies in a text, as the 1-based line and column an error message names
// (columns count bytes, as editors that show byte columns do).
#include <cstddef>
#include <string_view>
#include <utility>

namespace powdertwin {

std::pair<std::size_t, std::size_t> lineAndColumn(std::string_view text, std::size_t offset);

}  // namespace powdertwin
