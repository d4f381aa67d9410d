// SPDX-License-Identifier: Apache-2.0
#pragma once
// The one error type for a measurement file (or user input) that cannot be used.
// It names the file, the line and the column (1-based; 0 = not applicable) and what was
// expected, so a lab technician can open the file and see the problem. Tools map it to exit 2.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace powdertwin {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::size_t line, std::size_t column, std::string problem);
  InputError(std::string file, std::string problem) : InputError(std::move(file), 0, 0, std::move(problem)) {}

  const std::string& file() const noexcept { return file_; }
  std::size_t line() const noexcept { return line_; }
  std::size_t column() const noexcept { return column_; }
  // The problem alone, without the location prefix.
  const std::string& problem() const noexcept { return problem_; }

 private:
  std::string file_;
  std::size_t line_;
  std::size_t column_;
  std::string problem_;
};

}  // namespace powdertwin
