// SPDX-License-Identifier: Apache-2.0
#pragma once
// Error types of the DEM core. libdem stands alone (no libanalysis), so it has its own:
// ParameterError for a bad set-up (the CLI maps std::invalid_argument to exit 2) and
// DivergenceError when a run blows up (NaN or runaway speed), naming the step and particle.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace powdertwin::dem {

class ParameterError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class DivergenceError : public std::runtime_error {
 public:
  DivergenceError(const std::string& what, std::int64_t step, std::int64_t particleId)
      : std::runtime_error(what), step_(step), particleId_(particleId) {}
  std::int64_t step() const { return step_; }
  std::int64_t particleId() const { return particleId_; }

 private:
  std::int64_t step_;
  std::int64_t particleId_;
};

// Corrupt or truncated checkpoint / scene file written by libdem itself.
class FileFormatError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace powdertwin::dem
