// SPDX-License-Identifier: Apache-2.0
#pragma once
// The ring shear cell twin: a parameter set and the tester's protocol in, the time series an
// RST-01 records out (time, normal stress, shear stress, lid height, phase labels), evaluated by
// the same segmentation and locus evaluation as a measurement (evaluateShearExport), so a
// difference from a measurement is physics, not code.
//
// The protocol (the tester's, on the twin's time scale, docs/shear-twin.md): the lid's servo
// consolidates the bed at sigma_pre; then for every fraction f: pre-shear at sigma_pre (trough
// turning at shear_speed) until the shear stress is steady, reverse until it is relieved, lower
// the load to f sigma_pre, shear to failure until the peak is passed, reverse, reload to
// sigma_pre; a last pre-shear closes the locus. Steady: the means of the last two windows of
// steady_window seconds differ by less than steady_tolerance of their value.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "libanalysis/common/JsonFields.h"
#include "libanalysis/params/ParameterSet.h"
#include "libanalysis/shear/ShearPoints.h"
#include "libanalysis/shear/ShearSeries.h"
#include "libanalysis/twin/ParticleOverlaps.h"
#include "libdem/scenes/ShearCellScene.h"

namespace powdertwin::twin {

// The "shear_cell" scene section of a parameter set (keys in docs/shear-twin.md).
struct ShearCellSetup {
  // Geometry (defaults: the RST-XS annular cell, docs/shear-twin.md).
  double innerRadius = 0.016;   // m
  double outerRadius = 0.032;   // m
  double wallHeight = 0.030;    // m
  int floorBars = 16;
  int lidBars = 16;
  double barHeight = 0.003;     // m
  double barWidth = 0.002;      // m
  std::int64_t particles = 4148;
  // Protocol.
  double sigmaPre = 4000.0;                          // Pa
  std::vector<double> fractions{0.2, 0.4, 0.6, 0.8};  // sigma_sh / sigma_pre
  double shearSpeed = 0.5;       // rad/s of the trough (12 mm/s at the mean radius)
  double sampleInterval = 0.01;  // s between recorded samples
  double consolidation = 0.3;    // s at most for the servo to consolidate the bed
  double preshearMin = 0.4;      // s, shortest pre-shear
  double preshearMax = 3.0;      // s, longest; a pre-shear stopped there is reported unsteady
  double steadyWindow = 0.25;    // s
  double steadyTolerance = 0.03;
  double shearMin = 0.0;         // s, shortest shear to failure: its peak is not judged passed before
  double shearMax = 1.5;         // s, longest shear to failure
  double peakDrop = 0.03;        // the peak is passed when tau has fallen this fraction below it
  double relaxation = 0.15;      // s at rest after each load change, at least (until sigma is within 3 %)
  // Engine.
  double timeStep = 3e-5;        // s (17.9 % of the Rayleigh time of the plain 2 mm spheres)
  bool forceTimeStep = false;
  double settleTime = 0.4;       // s at most
  double skin = 1e-3;            // m
  std::uint64_t seed = 32452843;
  int threads = 1;
};

ShearCellSetup shearCellSetupFromJson(JsonFields fields, ShearCellSetup base = {});
// The setup of a parameter set's "shear_cell" section (the defaults where it has none).
ShearCellSetup shearCellSetup(const params::ParameterSet& set, ShearCellSetup base = {});
nlohmann::json toJson(const ShearCellSetup& s);
params::ParameterSet withShearCellSetup(params::ParameterSet set, const ShearCellSetup& s);

// A measured test's loads in a setup: the pre-shear stress the instrument was set to (from the
// export's metadata; else the measured consolidation stress) and each shear to failure of the
// locus as a fraction of it. Throws std::invalid_argument when the locus has no pre-shear or no
// shear point.
void matchMeasuredLoads(ShearCellSetup& setup, const shear::ShearMetadata& metadata, const shear::ShearPoints& locus);

// The engine's cell for a parameter set under this setup.
dem::ShearCellParameters shearCellParameters(const params::ParameterSet& set, const ShearCellSetup& s);

// One sample as the instrument records it.
struct ShearSample {
  double time = 0, normalStress = 0, shearStress = 0, lidHeight = 0;
  shear::ShearPhase phase = shear::ShearPhase::Unknown;
};

struct ShearTwinHooks {
  std::function<void(const ShearSample&)> onSample;
  // Particle states every stateInterval s from the lid's placing on (trajectories).
  std::function<void(const dem::Snapshot&)> onState;
  double stateInterval = 0.0;
  // What the twin is doing ("settling", "consolidation", "pre-shear 1", "shear 1 (0.4)", ...)
  // and the fraction of the protocol done (by the longest it may take).
  std::function<void(const std::string& phase, double fraction)> progress;
  const std::atomic<bool>* cancel = nullptr;
};

// How one pre-shear ended.
struct PreshearReport {
  double start = 0, end = 0;  // s
  double tau = 0;             // Pa, mean of the last window
  double drift = 0;           // relative change between the last two windows
  bool steady = false;
};

struct ShearTwinResult {
  shear::ShearSeries series;
  std::vector<PreshearReport> preshears;
  // The spheres' overlaps at the end of every pre-shear (the highest load): past
  // kHertzOverlapLimit of d, Hertz contacts no longer describe them (soft sets at high stress).
  OverlapStatistics overlaps;
  std::size_t particles = 0;
  std::int64_t steps = 0;
  double simulatedSeconds = 0;  // from the lid's placing
  double wallSeconds = 0;
  bool cancelled = false;
};

// Throws dem::ParameterError (bad parameters or setup, a time step beyond the stability limit)
// and dem::DivergenceError (a run that blows up).
ShearTwinResult runShearTwin(const params::ParameterSet& set, const ShearCellSetup& setup, const ShearTwinHooks& hooks = {});

}  // namespace powdertwin::twin
