// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/ShearCurveComparison.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace powdertwin::shear {

namespace {

// Maps a time of one phase onto the other: linear between the anchors (start, [peak], end).
struct PhaseMap {
  std::vector<double> from, to;
  double operator()(double t) const {
    const std::size_t k = segment(t);
    const double span = from[k] - from[k - 1];
    const double u = span > 0.0 ? (t - from[k - 1]) / span : 0.0;
    return to[k - 1] + u * (to[k] - to[k - 1]);
  }
  // How long the other phase's stretch is per second of this one's, around t.
  double rate(double t) const {
    const std::size_t k = segment(t);
    const double span = from[k] - from[k - 1];
    return span > 0.0 ? (to[k] - to[k - 1]) / span : 0.0;
  }

 private:
  // The anchor interval [from[k-1], from[k]] holding t (the first or last beyond the ends).
  std::size_t segment(double t) const {
    std::size_t k = 1;
    while (k + 1 < from.size() && t > from[k]) ++k;
    return k;
  }
};

PhaseMap mapBetween(const ShearSeries& m, const PhaseSpan& pm, const ShearSeries& s, const PhaseSpan& ps) {
  PhaseMap map;
  map.from = {m.time[pm.begin]};
  map.to = {s.time[ps.begin]};
  // A peak strictly inside both phases is an anchor too.
  const bool peaks = pm.phase == ShearPhase::ShearToFailure && pm.peak > pm.begin && pm.peak + 1 < pm.end &&
                     ps.peak > ps.begin && ps.peak + 1 < ps.end;
  if (peaks) {
    map.from.push_back(m.time[pm.peak]);
    map.to.push_back(s.time[ps.peak]);
  }
  map.from.push_back(m.time[pm.end - 1]);
  map.to.push_back(s.time[ps.end - 1]);
  return map;
}

// The simulated τ at time t: the mean over the samples within ±half of it, else interpolated.
double simulatedAt(const ShearSeries& s, const PhaseSpan& ps, double t, double half) {
  const auto begin = s.time.begin() + static_cast<std::ptrdiff_t>(ps.begin);
  const auto end = s.time.begin() + static_cast<std::ptrdiff_t>(ps.end);
  auto lo = std::lower_bound(begin, end, t - half);
  auto hi = std::upper_bound(lo, end, t + half);
  if (hi > lo) {
    double sum = 0.0;
    for (auto it = lo; it != hi; ++it) sum += s.shearStress[static_cast<std::size_t>(it - s.time.begin())];
    return sum / static_cast<double>(hi - lo);
  }
  auto next = std::lower_bound(begin, end, t);
  if (next == begin) return s.shearStress[ps.begin];
  if (next == end) return s.shearStress[ps.end - 1];
  const std::size_t j = static_cast<std::size_t>(next - s.time.begin());
  const double t0 = s.time[j - 1], t1 = s.time[j];
  const double u = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
  return s.shearStress[j - 1] + u * (s.shearStress[j] - s.shearStress[j - 1]);
}

std::string describe(const char* what, std::size_t count, const char* tail) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%zu %s phase(s) %s", count, what, tail);
  return buf;
}

}  // namespace

ShearCurveComparison compareShearCurves(const ShearSeries& measured, const ShearSeries& simulated,
                                        const SegmentationOptions& options) {
  const std::vector<PhaseSpan> pm = shearPhaseSpans(measured, options);
  const std::vector<PhaseSpan> ps = shearPhaseSpans(simulated, options);
  ShearCurveComparison out;
  out.measuredPhases = pm.size();
  out.simulatedPhases = ps.size();

  std::vector<double>& tm = out.tauMeasured;
  std::vector<double>& ts = out.tauSimulated;
  std::size_t i = 0, j = 0, skippedMeasured = 0, skippedSimulated = 0;
  while (i < pm.size() && j < ps.size()) {
    if (pm[i].phase != ps[j].phase) {
      // One side holds a phase the other lacks (an extra pre-shear, say): drop it from the side
      // whose next phase resumes the pairing, the measured one when both would.
      if (i + 1 < pm.size() && pm[i + 1].phase == ps[j].phase) {
        ++i;
        ++skippedMeasured;
      } else {
        ++j;
        ++skippedSimulated;
      }
      continue;
    }
    const PhaseMap map = mapBetween(measured, pm[i], simulated, ps[j]);
    PhaseAgreement a;
    a.phase = pm[i].phase;
    a.sigmaMeasured = pm[i].sigma;
    a.sigmaSimulated = ps[j].sigma;
    a.first = tm.size();
    double sq = 0.0;
    for (std::size_t k = pm[i].begin; k < pm[i].end; ++k) {
      // Each measured sample stands for the stretch halfway to its neighbours.
      const double left = measured.time[k > pm[i].begin ? k - 1 : k];
      const double right = measured.time[k + 1 < pm[i].end ? k + 1 : k];
      const double t = measured.time[k];
      const double half = 0.25 * (right - left) * map.rate(t);
      const double sim = simulatedAt(simulated, ps[j], map(t), half);
      out.time.push_back(t);
      tm.push_back(measured.shearStress[k]);
      ts.push_back(sim);
      a.tauMeasured += measured.shearStress[k];
      a.tauSimulated += sim;
      sq += (measured.shearStress[k] - sim) * (measured.shearStress[k] - sim);
      ++a.samples;
    }
    if (a.samples > 0) {
      const double n = static_cast<double>(a.samples);
      a.tauMeasured /= n;
      a.tauSimulated /= n;
      a.rmsDifference = std::sqrt(sq / n);
    }
    if (std::abs(a.sigmaSimulated - a.sigmaMeasured) > 0.1 * std::abs(a.sigmaMeasured)) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "%s phase %zu: the simulated load %.0f Pa differs from the measured %.0f Pa by more than 10 %%",
                    phaseName(a.phase), out.phases.size() + 1, a.sigmaSimulated, a.sigmaMeasured);
      out.warnings.push_back(buf);
    }
    out.phases.push_back(a);
    ++i;
    ++j;
  }
  skippedMeasured += pm.size() - i;
  skippedSimulated += ps.size() - j;
  if (skippedMeasured) out.warnings.push_back(describe("measured", skippedMeasured, "without a simulated counterpart"));
  if (skippedSimulated) out.warnings.push_back(describe("simulated", skippedSimulated, "without a measured counterpart"));

  out.samples = tm.size();
  if (tm.empty()) {
    out.r2 = out.rmsDifference = NAN;
    return out;
  }
  double mean = 0.0;
  for (double v : tm) mean += v;
  mean /= static_cast<double>(tm.size());
  double res = 0.0, tot = 0.0, sq = 0.0;
  for (std::size_t k = 0; k < tm.size(); ++k) {
    res += (tm[k] - ts[k]) * (tm[k] - ts[k]);
    tot += (tm[k] - mean) * (tm[k] - mean);
    sq += tm[k] * tm[k];
  }
  const double n = static_cast<double>(tm.size());
  out.tauVariance = tot / n;
  out.tauMeanSquare = sq / n;
  out.tauNoiseMeasured = whiteNoiseLevel(tm);
  out.tauNoiseSimulated = whiteNoiseLevel(ts);
  out.rmsDifference = std::sqrt(res / n);
  out.r2 = tot > 0.0 ? 1.0 - res / tot : NAN;
  return out;
}

ShearSeries firstLocusSeries(const ShearSeries& series, const SegmentationOptions& options) {
  const std::vector<PhaseSpan> spans = shearPhaseSpans(series, options);
  ShearSeries out = series;
  for (const auto& span : spans)
    if (span.phase == ShearPhase::PreShear && std::abs(span.sigma - spans.front().sigma) > 0.1 * std::abs(spans.front().sigma)) {
      auto cut = [&](auto& v) {
        if (v.size() == series.size()) v.resize(span.begin);
      };
      cut(out.time), cut(out.normalStress), cut(out.shearStress), cut(out.phase), cut(out.lidHeight);
      break;
    }
  return out;
}

nlohmann::json toJson(const ShearCurveComparison& c) {
  using nlohmann::json;
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json phases = json::array();
  for (const auto& p : c.phases)
    phases.push_back({{"phase", phaseName(p.phase)},
                      {"sigma_measured_pa", num(p.sigmaMeasured)},
                      {"sigma_simulated_pa", num(p.sigmaSimulated)},
                      {"tau_measured_pa", num(p.tauMeasured)},
                      {"tau_simulated_pa", num(p.tauSimulated)},
                      {"rms_difference_pa", num(p.rmsDifference)},
                      {"samples", p.samples}});
  return {{"r2", num(c.r2)},
          {"rms_difference_pa", num(c.rmsDifference)},
          {"samples", c.samples},
          {"tau_noise_measured_pa", num(c.tauNoiseMeasured)},
          {"tau_noise_simulated_pa", num(c.tauNoiseSimulated)},
          {"measured_phases", c.measuredPhases},
          {"simulated_phases", c.simulatedPhases},
          {"phases", phases},
          {"warnings", c.warnings}};
}

}  // namespace powdertwin::shear
