// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/common/InputError.h"

namespace powdertwin {
namespace {
// "file:line:column: problem", the form compilers use, so editors can jump to it.
std::string locate(const std::string& file, std::size_t line, std::size_t column,
                   const std::string& problem) {
  std::string where = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    where.append(":").append(std::to_string(line));
    if (column > 0) where.append(":").append(std::to_string(column));
  }
  where.append(": ").append(problem);
  return where;
}
}  // namespace

InputError::InputError(std::string file, std::size_t line, std::size_t column, std::string problem)
    : std::runtime_error(locate(file, line, column, problem)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      problem_(std::move(problem)) {}

}  // namespace powdertwin
