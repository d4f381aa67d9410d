// SPDX-License-Identifier: Apache-2.0
#pragma once
// A shear-test time series as a ring shear tester records it, in SI units. The export
// reader and the ring-shear twin both produce this value, and one evaluation path consumes it,
// so a difference between measurement and simulation is physics, not code.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace powdertwin::shear {

// What the instrument was doing at a sample, when the source knows it.
enum class ShearPhase { Unknown, PreShear, ShearToFailure };

const char* phaseName(ShearPhase phase);

struct ShearMetadata {
  std::string sample;                           // material name as the lab wrote it
  std::string cell;                             // cell type, e.g. "XS-SV3"
  std::optional<double> shearArea;              // m²
  std::optional<double> preshearNormalStress;   // Pa, as set on the instrument
  std::optional<double> bulkDensity;            // kg/m³
  std::string date;
  std::map<std::string, std::string> other;     // every other key/value the source held
};

struct ShearSeries {
  ShearMetadata metadata;
  std::vector<double> time;          // s, non-decreasing
  std::vector<double> normalStress;  // Pa
  std::vector<double> shearStress;   // Pa
  std::vector<ShearPhase> phase;     // empty, or one label per sample
  std::vector<double> lidHeight;     // m; empty when not recorded

  std::size_t size() const { return time.size(); }
};

}  // namespace powdertwin::shear
