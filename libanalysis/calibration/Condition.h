// SPDX-License-Identifier: Apache-2.0
#pragma once
// One measured condition of a calibration or diagnosis (a drum video at its speed, a shear
// export at its pre-shear stress): what was measured, with its noise, and how the twin
// simulates the same condition. Calibration only sees observations and simulated values, so
// drum and shear measurements mix in one objective.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "libanalysis/calibration/DrumBeds.h"
#include "libanalysis/calibration/DrumFeatures.h"
#include "libanalysis/drum/DrumAnalysis.h"
#include "libanalysis/drum/ImageDifference.h"
#include "libanalysis/export/Backend.h"
#include "libanalysis/params/ParameterSet.h"
#include "libanalysis/shear/ShearSeries.h"
#include "libanalysis/twin/DrumTwin.h"
#include "libanalysis/twin/ShearTwin.h"

namespace powdertwin::calibration {

struct Observation {
  std::string name;      // "centroid_x_r", "angle_deg", "mismatch", "tau_peak_1"...
  std::string group;     // objective part it belongs to: "centroid", "angle", "mismatch", "shear"
  double measured = 0.0;
  double noise = 1.0;    // standard error of the measured value (same unit)
  // A distance rather than a value (the bed mismatch): the simulated value itself is the
  // residual, the measured value is its floor (0).
  bool distance = false;
};

struct Simulated {
  std::vector<double> values;  // aligned with the condition's observations (NaN: not available)
  std::vector<double> noise;   // the simulation's own standard error per value
  double wallSeconds = 0.0;
  nlohmann::json detail;       // what a report shows (the twin's analysis, points)
  std::optional<drum::DrumAnalysis> drum;  // kept for overlays
  cv::Mat residence;           // a drum twin's residence picture at the measurement's geometry
};

// The same measurement with another twin set-up (the placement seed of a replicate, the twin's
// fill, a shorter run) or compared on other observations; unset fields keep the condition's.
struct ConditionVariant {
  std::vector<std::string> observations;  // names the condition offers (empty: its own)
  std::optional<std::uint64_t> seed;      // the twin's placement seed
  std::optional<double> fill;             // the drum twin's bulk fill fraction
  std::optional<double> spinUp, record;   // s, the drum twin's run
};

class Condition {
 public:
  virtual ~Condition() = default;
  virtual std::string label() const = 0;           // "exp_44rpm.mp4 (44 rpm)"
  virtual std::string kind() const = 0;            // "drum" or "shear"
  virtual double speed() const { return 0.0; }     // rpm (drum), for signatures over conditions
  virtual const std::vector<Observation>& observations() const = 0;
  // Everything a simulation of this condition depends on besides the parameter set (the twin's
  // set-up and its measurement file): a calibration's history is valid only for the same.
  virtual nlohmann::json simulationSetup() const = 0;
  // Runs the twin; throws what the twin throws. Single-threaded unless threads > 1.
  virtual Simulated simulate(const params::ParameterSet& set, int threads, const std::atomic<bool>* cancel) const = 0;
  // A variant of this condition; null when the condition has none.
  virtual std::shared_ptr<const Condition> variant(const ConditionVariant&) const { return nullptr; }
  // What sets a variant apart from the condition as its config made it ("" for that one): part
  // of a simulation's cache key, since the label stays the same.
  virtual std::string variantKey() const { return ""; }
  virtual std::uint64_t seed() const { return 0; }  // the twin's placement seed
  virtual double fill() const { return 0.0; }       // the drum twin's bulk fill fraction
};

// A drum video (or a time-averaged photograph) at a speed. The twin's camera takes the
// measurement's geometry (matchedCamera). Observations: the centroid per axis, the dynamic angle,
// the bed mismatch, and for a photograph the published image difference (group "image", mm^2
// inside the instrument's mask, ImageDifference.h), which every simulation's detail carries too
// ("image_difference_mm2").
//
// reuseBedSeconds > 0 (embedded engine): the drum is filled and settled once for every speed
// that shares `beds` (DrumBeds.h); the first simulation at a speed turns that settled bed through
// the whole spin-up, records, and keeps its bed as it stood at the end (the speed's steady bed);
// every later simulation at that speed starts from the steady bed under its own contact
// parameters and turns reuseBedSeconds before it records. A condition given `startSpeeds` (a
// held-out speed: the fitted ones) starts its first simulation from the steady bed of the nearest
// of those speeds (by speed ratio) instead, at its own speed. A run from a steady bed records
// until its bed stops drifting (DrumTwinHooks::recordUntilSteady, at most the whole spin-up).
// A simulation that needs a bed while another is making it waits for it.
class DrumCondition : public Condition {
 public:
  // `backend`: where simulate() runs the twin (the embedded engine by default).
  // `beds`: the store shared with the other speeds (none: one of its own, in a temporary folder).
  DrumCondition(std::filesystem::path video, double rpm, twin::DrumConditions conditions,
                exchange::Backend backend = {}, double reuseBedSeconds = 0.0, std::shared_ptr<DrumBeds> beds = {},
                std::vector<double> startSpeeds = {});
  std::string label() const override;
  std::string kind() const override { return "drum"; }
  double speed() const override { return conditions_.rpm; }
  const std::vector<Observation>& observations() const override { return observations_; }
  nlohmann::json simulationSetup() const override;
  Simulated simulate(const params::ParameterSet& set, int threads, const std::atomic<bool>* cancel) const override;
  std::shared_ptr<const Condition> variant(const ConditionVariant& v) const override;
  std::string variantKey() const override;
  std::uint64_t seed() const override { return conditions_.seed; }
  double fill() const override { return conditions_.fill; }

  // The observations a drum condition offers, by name and group: centroid_x_r, centroid_y_r
  // (centroid), angle_deg (angle), mismatch (mismatch, a distance), fill (fill),
  // flowing_angle_deg (flowing_angle), s_shape (s_shape), avalanche_rate_hz (avalanches; noise
  // from counting, sqrt(n) events over the recorded time). A config's conditions compare the first four.
  static const std::vector<std::string>& defaultObservations();

  const drum::DrumAnalysis& measurement() const { return measured_; }
  const DrumFeatures& features() const { return features_; }
  const twin::DrumConditions& conditions() const { return conditions_; }
  const std::filesystem::path& video() const { return video_; }
  bool photograph() const { return measured_.frames == 1; }
  // The image difference of a residence picture made by this condition's camera.
  drum::ImageDifference imageDifference(const cv::Mat& residence) const;
  const drum::ImageDifferenceSettings& comparison() const { return comparison_; }
  const std::shared_ptr<DrumBeds>& beds() const { return beds_; }
  double reuseBedSeconds() const { return reuseBedSeconds_; }

 private:
  void observe(std::vector<std::string> names);
  std::filesystem::path video_;
  twin::DrumConditions conditions_;
  twin::DrumConditions base_;  // as the config set them
  drum::DrumAnalysis measured_;
  DrumFeatures features_;
  drum::DrumCamera camera_;
  drum::ImageDifferenceSettings comparison_;
  cv::Mat measuredBright_;  // the measurement with powder bright (powderBrightPicture)
  std::vector<Observation> observations_;
  exchange::Backend backend_;
  double reuseBedSeconds_ = 0.0;
  std::shared_ptr<DrumBeds> beds_;
  std::vector<double> startSpeeds_;
};

// The image difference's scale: a band of 1 mm along the mask's diameter counts as one noise
// unit (the photographs blur the surface over 2-3 mm).
double imageDifferenceScaleMm2(const DrumCondition& condition);

// A ring shear test (the first locus of an export): its consolidation tau_pre and the peak of
// every shear to failure (group "shear"), and the whole curve (group "shear_curve": 1 − R² of
// the measured series against the simulated one, compareShearCurves), simulated by the shear
// cell twin at the export's pre-shear stress and the measured points' loads. Noise: the scatter
// of the export's pre-shears, at least 3 % of each value (the repeatability of a ring shear
// tester); for the curve the 1 − R² a repeat would show, that scatter over the whole curve plus
// the sensor's noise: (s² mean(τ²) + n²) / var(τ).
class ShearCondition : public Condition {
 public:
  ShearCondition(std::filesystem::path exportFile, twin::ShearCellSetup setup, exchange::Backend backend = {});
  std::string label() const override;
  std::string kind() const override { return "shear"; }
  const std::vector<Observation>& observations() const override { return observations_; }
  nlohmann::json simulationSetup() const override;
  Simulated simulate(const params::ParameterSet& set, int threads, const std::atomic<bool>* cancel) const override;
  std::shared_ptr<const Condition> variant(const ConditionVariant& v) const override;
  std::string variantKey() const override;
  std::uint64_t seed() const override { return setup_.seed; }

  // Every observation the condition offers: its own and, for a time series, the curve's shape
  // (group "shear_shape": preshear_overshoot, the first pre-shear's peak over its end less one;
  // peak_steady_ratio, the shears' peak over their end; noise sqrt(2) times the relative scatter
  // of the pre-shears, relative).
  std::vector<std::string> shapeObservations() const;

  const twin::ShearCellSetup& setup() const { return setup_; }
  // The relative scatter of the export's pre-shears (at least 3 %): a repeat's noise on τ.
  double relativeScatter() const { return relativeScatter_; }

 private:
  std::filesystem::path file_;
  twin::ShearCellSetup setup_;  // sigma_pre and fractions those of the measurement
  twin::ShearCellSetup base_;   // as the config set it (with the measured loads)
  std::vector<Observation> available_;  // every observation it offers
  double relativeScatter_ = 0.03;
  shear::ShearSeries measuredSeries_;  // the first locus's part of the series (empty for typed points)
  std::vector<Observation> observations_;
  exchange::Backend backend_;
};

// The bed mismatch's scale: a mismatch of this fraction of the drum disc counts as one noise unit.
inline constexpr double kMismatchScale = 0.01;

}  // namespace powdertwin::calibration
