// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/common/TextFile.h"

#include <fstream>
#include <system_error>

#include "libanalysis/common/InputError.h"

namespace powdertwin::text {

std::string readFileBytes(const std::filesystem::path& path, std::size_t maxBytes) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(name, "no such file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(name, "is a folder, expected a file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(name, "cannot read the file: " + ec.message());
  if (size > maxBytes)
    throw InputError(name, "the file is " + std::to_string(size) + " bytes, more than the " + std::to_string(maxBytes) +
                               " a text export can plausibly hold");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(name, "cannot open the file for reading");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::size_t>(in.gcount()) != size) throw InputError(name, "the file could not be read completely");
  return bytes;
}

}  // namespace powdertwin::text
