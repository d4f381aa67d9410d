// SPDX-License-Identifier: Apache-2.0
#pragma once
// The config of `powdertwin calibrate` and `powdertwin diagnose` (paths relative to the file):
//   {"start": "start.json",
//    "drum": {"videos": [{"file": "exp_44rpm.mp4", "rpm": 44}], "spin_up_s": 1.5, "record_s": 2,
//             "scene": {"length": "12 mm", ...}},
//    "shear": {"exports": ["old_04kPa_r1.txt"]},
//    "free": {"rolling_friction": [0.0, 0.6]},
//    "fixed": {"restitution": 0.5},
//    "weights": {"centroid": 1, "angle": 1, "mismatch": 1, "shear": 1, "shear_curve": 1},
//    "budget": 40, "seed": 1, "parallel": 2}
// `start` is optional (the plain model); `drum` and `shear` each optional, at least one given;
// `free` names are those of the parameter set (docs/parameters.md), with [low, high] bounds.
// Further keys:
//   "instrument": "granudrum"        the drum's preset (twin/Instrument.h) under "drum"."scene"
//   "drum": {"photographs": [...]}   time-averaged photographs, listed as videos are
//           {"held_out": [...]}      measurements simulated with the calibrated set only, to see
//                                    how it predicts what it was not fitted to
//           {"reuse_bed_s": 0.4}     candidates start from the steady bed the first simulation
//                                    at their speed left, turning this long before recording
//   "tie": {"wall_friction": "static_friction"}  a parameter that takes another's value in every
//                                    candidate (particle-wall values tied to particle-particle)
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "libanalysis/export/Backend.h"
#include "libanalysis/twin/ShearTwin.h"
#include <vector>

#include <nlohmann/json.hpp>

#include "libanalysis/params/ParameterSet.h"
#include "libanalysis/twin/DrumTwin.h"

namespace powdertwin::calibration {

// The objective's parts and their default weights: drum centroid, dynamic angle and bed
// mismatch; shear points (tau_pre, peaks) and whole shear curves (1 − R²).
// "image": the published image difference of a photograph (drum conditions of single images).
inline std::map<std::string, double> defaultObjectiveWeights() {
  return {{"centroid", 1.0}, {"angle", 1.0}, {"mismatch", 1.0}, {"image", 1.0}, {"shear", 1.0}, {"shear_curve", 1.0}};
}

struct FreeParameter {
  std::string name;
  double lower = 0.0, upper = 0.0;
};

struct DrumVideo {
  std::filesystem::path file;
  double rpm = 0.0;
};

// A parameter that takes another's value: `target` = `source` in every candidate.
struct ParameterTie {
  std::string target, source;
};

// The set with the ties applied (each target set to its source's value).
params::ParameterSet withTies(params::ParameterSet set, const std::vector<ParameterTie>& ties);

struct CalibrationConfig {
  std::filesystem::path file;
  params::ParameterSet start;
  std::optional<std::filesystem::path> startFile;
  std::vector<DrumVideo> videos;             // videos and photographs calibrated on
  std::vector<DrumVideo> heldOut;            // simulated with the calibrated set only
  twin::DrumConditions drum;                 // spin-up, record and scene of every drum condition
  double reuseBedSeconds = 0.0;              // > 0: candidates start from a steady bed, turning this long
  // Where the drum beds are kept (DrumBeds.h; not read from the file: the run's out folder/beds,
  // empty: a temporary folder).
  std::filesystem::path bedFolder;
  std::vector<std::filesystem::path> exports;
  twin::ShearCellSetup shearCell;           // the cell and protocol of every shear condition ("shear"."cell")
  std::vector<FreeParameter> free;
  std::vector<std::pair<std::string, double>> fixed;
  std::vector<ParameterTie> ties;
  std::map<std::string, double> weights = defaultObjectiveWeights();
  int budget = 40;                           // simulations of candidates (each candidate runs every condition)
  std::uint64_t seed = 1;
  int parallel = 0;                          // simulations at once; 0: one per core
  exchange::Backend backend;                 // where the simulations run (set by the command line)
};

// Throws InputError naming the file and the key. `requireFree`: calibrate needs free parameters,
// diagnose does not.
CalibrationConfig readCalibrationConfig(const std::filesystem::path& file, bool requireFree);
// The same for a config already parsed (a form being filled in): `file` names it in messages and
// its folder is where relative paths start.
CalibrationConfig calibrationConfigFromJson(const nlohmann::json& j, const std::filesystem::path& file, bool requireFree);

// Why these bounds cannot be searched (an unknown name, lower not below upper, outside the name's
// physical range of params::parameterCatalogue()), in the words the config reader uses after
// "'free.NAME': "; empty when they can.
std::string freeParameterProblem(const FreeParameter& parameter);

}  // namespace powdertwin::calibration
