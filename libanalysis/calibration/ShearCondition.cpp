// SPDX-License-Identifier: Apache-2.0
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "libanalysis/calibration/Condition.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/shear/ShearCurveComparison.h"
#include "libanalysis/shear/ShearCurveFeatures.h"
#include "libanalysis/shear/ShearEvaluation.h"
#include "libanalysis/shear/ShearExportReader.h"

namespace powdertwin::calibration {

namespace {

// The points a calibration compares: tau_pre, then the peak of every shear to failure.
std::vector<double> pointValues(const shear::LocusEvaluation& r) {
  std::vector<double> v{r.points.preshear.tau};
  for (const auto& p : r.points.points) v.push_back(p.tauPeak);
  return v;
}

// The whole curve's misfit: sqrt(1 − R²), the rms difference over the measured τ's standard
// deviation (a distance, zero for a perfect match; NaN when nothing could be compared).
double curveMisfit(const shear::ShearCurveComparison& c) {
  return std::isfinite(c.r2) ? std::sqrt(std::max(0.0, 1.0 - c.r2)) : NAN;
}

}  // namespace

ShearCondition::ShearCondition(std::filesystem::path exportFile, twin::ShearCellSetup setup, exchange::Backend backend)
    : file_(std::move(exportFile)), setup_(std::move(setup)), backend_(std::move(backend)) {
  const shear::ShearExport ex = shear::readShearExport(file_);
  const std::vector<shear::EvaluatedLocus> loci = shear::evaluateShearExport(ex);
  if (loci.empty()) throw InputError(file_.string(), "no yield locus to calibrate against");
  const shear::LocusEvaluation& r = loci.front().result;
  try {
    twin::matchMeasuredLoads(setup_, ex.metadata, r.points);
  } catch (const std::invalid_argument& e) {
    throw InputError(file_.string(), std::string("first locus: ") + e.what());
  }
  base_ = setup_;
  // The scatter of the pre-shears (every pre-shear of a locus consolidates at the same load).
  double sd = 0.0;
  const auto& pre = r.points.preshears;
  if (pre.size() > 1) {
    const shear::StressPoint m = shear::meanOf(pre);
    for (const auto& q : pre) sd += (q.tau - m.tau) * (q.tau - m.tau);
    sd = std::sqrt(sd / static_cast<double>(pre.size() - 1));
  }
  const std::vector<double> values = pointValues(r);
  for (std::size_t k = 0; k < values.size(); ++k) {
    const std::string name = k == 0 ? "tau_pre" : "tau_peak_" + std::to_string(k);
    available_.push_back({name, "shear", values[k], std::max(sd, 0.03 * std::abs(values[k])), false});
  }
  observations_ = available_;
  if (ex.kind != shear::ShearExport::Kind::TimeSeries) return;  // typed points: no curve to compare
  // The whole curve: what a repeat would show is the pre-shear scatter (relative, at least 3 %)
  // over the whole curve plus the sensor's noise, against the curve's own variance.
  measuredSeries_ = shear::firstLocusSeries(ex.series);
  const shear::ShearCurveComparison self = shear::compareShearCurves(measuredSeries_, measuredSeries_);
  const double relative = std::max(sd / std::abs(r.points.preshear.tau), 0.03);
  if (self.tauVariance > 0.0) {
    const double repeat = (relative * relative * self.tauMeanSquare + self.tauNoiseMeasured * self.tauNoiseMeasured) /
                          self.tauVariance;
    available_.push_back({"curve_misfit", "shear_curve", 0.0, std::sqrt(repeat), true});
    observations_ = available_;
  }
  relativeScatter_ = relative;
  if (available_.back().distance) {
    // The curve's shape (group "shear_shape", not in the default observations): both are
    // ratios of two τ's (the overshoot less one), so a relative scatter s on each gives the
    // ratio about sqrt(2) s of itself.
    const shear::CurveFeatures f = shear::curveFeatures(self).measured;
    if (std::isfinite(f.preshearOvershoot))
      available_.push_back({"preshear_overshoot", "shear_shape", f.preshearOvershoot,
                            std::sqrt(2.0) * relative * std::fabs(f.preshearOvershoot + 1.0), false});
    if (std::isfinite(f.peakSteadyRatio))
      available_.push_back({"peak_steady_ratio", "shear_shape", f.peakSteadyRatio,
                            std::sqrt(2.0) * relative * std::fabs(f.peakSteadyRatio), false});
  }
}

std::vector<std::string> ShearCondition::shapeObservations() const {
  std::vector<std::string> names;
  for (const auto& o : available_) names.push_back(o.name);
  return names;
}

std::shared_ptr<const Condition> ShearCondition::variant(const ConditionVariant& v) const {
  auto c = std::make_shared<ShearCondition>(*this);
  if (!v.observations.empty()) {
    c->observations_.clear();
    for (const auto& name : v.observations) {
      const auto it = std::find_if(available_.begin(), available_.end(), [&](const Observation& o) { return o.name == name; });
      if (it == available_.end()) throw std::invalid_argument("shear condition " + label() + ": no observation '" + name + "'");
      c->observations_.push_back(*it);
    }
  }
  if (v.seed) c->setup_.seed = *v.seed;
  return c;
}

std::string ShearCondition::variantKey() const {
  // The config's condition compares the points and the curve (not the shape).
  std::string key, own;
  for (const auto& o : observations_) key += o.name + ",";
  for (const auto& o : available_)
    if (o.group != "shear_shape") own += o.name + ",";
  if (key == own) key.clear();
  const nlohmann::json now = twin::toJson(setup_), base = twin::toJson(base_);
  if (now != base) key += now.dump();
  return key;
}

nlohmann::json ShearCondition::simulationSetup() const {
  return {{"export", file_.string()}, {"cell", twin::toJson(setup_)}, {"backend", exchange::backendName(backend_.kind)}};
}

std::string ShearCondition::label() const {
  char pre[48];
  std::snprintf(pre, sizeof pre, " (%.0f Pa pre-shear)", setup_.sigmaPre);
  return file_.filename().string() + pre;
}

Simulated ShearCondition::simulate(const params::ParameterSet& set, int threads, const std::atomic<bool>* cancel) const {
  twin::ShearCellSetup s = setup_;
  s.threads = threads;
  twin::ShearTwinHooks hooks;
  hooks.cancel = cancel;
  const twin::ShearTwinResult r = exchange::runShearOn(backend_, set, s, hooks);
  Simulated out;
  out.wallSeconds = r.wallSeconds;
  if (r.cancelled) return out;
  std::map<std::string, double> value;  // by observation name; missing: not available (NaN)
  try {
    const auto loci = shear::evaluateShearSeries(r.series, "shear cell twin");
    if (!loci.empty()) {
      const std::vector<double> v = pointValues(loci.front().result);
      for (std::size_t k = 0; k < v.size(); ++k) value[k == 0 ? "tau_pre" : "tau_peak_" + std::to_string(k)] = v[k];
      out.detail = {{"tau_pre", v.front()}, {"points", v.size() - 1}, {"problem", loci.front().result.problem}};
    }
  } catch (const InputError& e) {
    out.detail = {{"problem", e.what()}};  // the values stay NaN: not available
  }
  const bool curve = std::any_of(available_.begin(), available_.end(), [](const Observation& o) { return o.distance; });
  if (curve) {
    try {
      const shear::ShearCurveComparison c = shear::compareShearCurves(measuredSeries_, r.series);
      value["curve_misfit"] = curveMisfit(c);
      out.detail["curve"] = shear::toJson(c);
      // The curve's shape, for a diagnosis (NaN, written as null, where there is none).
      const shear::CurveFeaturePair f = shear::curveFeatures(c);
      out.detail["features"] = {
          {"preshear_overshoot", {{"measured", f.measured.preshearOvershoot}, {"simulated", f.simulated.preshearOvershoot}}},
          {"peak_steady_ratio", {{"measured", f.measured.peakSteadyRatio}, {"simulated", f.simulated.peakSteadyRatio}}}};
      value["preshear_overshoot"] = f.simulated.preshearOvershoot;
      value["peak_steady_ratio"] = f.simulated.peakSteadyRatio;
    } catch (const std::invalid_argument& e) {
      out.detail["curve"] = {{"problem", e.what()}};  // NaN: not available
    }
  }
  for (const auto& o : observations_) {
    const auto it = value.find(o.name);
    out.values.push_back(it == value.end() ? NAN : it->second);
    out.noise.push_back(0.0);
  }
  return out;
}

}  // namespace powdertwin::calibration
