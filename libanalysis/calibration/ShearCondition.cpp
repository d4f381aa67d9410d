#include <algorithm>
#include <cmath>
#include <cstdio>

#include "libanalysis/calibration/Condition.h"
#include "libanalysis/common/InputError.h"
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

}  // namespace

ShearCondition::ShearCondition(std::filesystem::path exportFile, twin::ShearCellSetup setup, exchange::Backend backend)
    : file_(std::move(exportFile)), setup_(std::move(setup)), backend_(std::move(backend)) {
  const shear::ShearExport ex = shear::readShearExport(file_);
  const std::vector<shear::EvaluatedLocus> loci = shear::evaluateShearExport(ex);
  if (loci.empty()) throw InputError(file_.string(), "no yield locus to calibrate against");
  const shear::LocusEvaluation& r = loci.front().result;
  // The load the instrument was set to (its servo holds the pre-shear a few per cent off it):
  // the twin is set to the same, else to the measured consolidation stress.
  const double sigmaPre = ex.metadata.preshearNormalStress.value_or(r.points.preshear.sigma);
  if (!(sigmaPre > 0.0) || r.points.points.empty())
    throw InputError(file_.string(), "the first locus has no pre-shear or no shear point");
  setup_.sigmaPre = sigmaPre;
  setup_.fractions.clear();
  for (const auto& p : r.points.points) setup_.fractions.push_back(std::clamp(p.sigma / sigmaPre, 0.05, 1.0));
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
    observations_.push_back({name, "shear", values[k], std::max(sd, 0.03 * std::abs(values[k])), false});
  }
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
  out.values.assign(observations_.size(), NAN);
  out.noise.assign(observations_.size(), 0.0);
  shear::ShearExport ex;
  ex.file = "shear cell twin";
  ex.metadata = r.series.metadata;
  ex.series = r.series;
  try {
    const auto loci = shear::evaluateShearExport(ex);
    if (!loci.empty()) {
      const std::vector<double> v = pointValues(loci.front().result);
      for (std::size_t k = 0; k < std::min(v.size(), out.values.size()); ++k) out.values[k] = v[k];
      out.detail = {{"tau_pre", v.front()}, {"points", v.size() - 1}, {"problem", loci.front().result.problem}};
    }
  } catch (const InputError& e) {
    out.detail = {{"problem", e.what()}};  // the values stay NaN: not available
  }
  return out;
}

}  // namespace powdertwin::calibration
