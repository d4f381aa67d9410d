// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/diagnosis/NoiseModel.h"

#include <cmath>
#include <map>
#include <optional>

namespace powdertwin::diagnosis {

using calibration::Simulated;

namespace {

// A drum feature's value in one frame (NaN where the frame has none); nothing for a feature
// without a per-frame series (the avalanche rate).
std::optional<double> perFrame(const std::string& name, const drum::FrameMeasurement& f) {
  const bool bed = f.moments.valid(), surface = f.surface.valid;
  if (name == "centroid_x_r") return bed ? f.moments.centroidR.x : NAN;
  if (name == "centroid_y_r") return bed ? f.moments.centroidR.y : NAN;
  if (name == "fill") return bed ? f.moments.fillFraction : NAN;
  if (name == "angle_deg") return surface ? f.surface.angleDeg : NAN;
  if (name == "flowing_angle_deg") return surface ? f.surface.flowingAngleDeg : NAN;
  if (name == "s_shape") return surface ? f.surface.sShape : NAN;
  return std::nullopt;
}

// Correlation of two per-frame series over the frames where both have a value.
double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  double ma = 0, mb = 0;
  int n = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::isfinite(a[k]) && std::isfinite(b[k])) ma += a[k], mb += b[k], ++n;
  if (n < 3) return 0.0;
  ma /= n, mb /= n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::isfinite(a[k]) && std::isfinite(b[k])) {
      sab += (a[k] - ma) * (b[k] - mb), saa += (a[k] - ma) * (a[k] - ma), sbb += (b[k] - mb) * (b[k] - mb);
    }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

double square(double x) { return x * x; }

}  // namespace

double FeatureNoise::total() const {
  return std::sqrt(square(measurement) + square(simulation) + 2.0 * square(bed) + square(discrepancy));
}

NoiseModel estimateNoiseModel(const calibration::CalibrationProblem& p, const std::vector<Simulated>& start,
                              const std::vector<std::vector<Simulated>>& replicates, const ModelDiscrepancy& discrepancy) {
  NoiseModel m;
  m.discrepancySource = discrepancy.source;
  const std::size_t nc = p.conditions.size();
  // The beds' scatter per condition and observation: the replicates' variance less the runs' own.
  std::map<std::string, std::pair<double, int>> pooled;  // kind/name -> sum of bed variances (relative for shear), count
  for (std::size_t c = 0; c < nc; ++c) {
    const auto& obs = p.conditions[c]->observations();
    const bool relative = p.conditions[c]->kind() == "shear";
    for (std::size_t o = 0; o < obs.size(); ++o) {
      if (obs[o].distance) continue;
      std::vector<double> v{start[c].values[o]};
      double own = square(start[c].noise[o]);
      for (const auto& r : replicates[c]) {
        if (r.values.size() != obs.size()) continue;
        v.push_back(r.values[o]);
        own += square(r.noise[o]);
      }
      if (v.size() < 2) continue;
      double mean = 0, var = 0;
      int finite = 0;
      for (double x : v)
        if (std::isfinite(x)) mean += x, ++finite;
      if (finite < 2) continue;
      mean /= finite;
      for (double x : v)
        if (std::isfinite(x)) var += square(x - mean);
      var /= finite - 1;
      own /= static_cast<double>(v.size());
      double bed = var - own;
      if (relative) bed /= std::max(1e-300, square(obs[o].measured));
      auto& [sum, count] = pooled[p.conditions[c]->kind() + "/" + obs[o].name];
      sum += bed, ++count;
    }
  }
  m.replicates = 1 + static_cast<int>(replicates.empty() ? 0 : replicates.front().size());

  m.conditions.resize(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    const auto& cond = *p.conditions[c];
    const auto& obs = cond.observations();
    const bool relative = cond.kind() == "shear";
    const auto n = static_cast<Eigen::Index>(obs.size());
    std::vector<double> extra(obs.size(), 0.0);
    std::vector<FeatureNoise> rows(obs.size());
    for (std::size_t o = 0; o < obs.size(); ++o) {
      if (obs[o].distance) continue;
      const auto it = pooled.find(cond.kind() + "/" + obs[o].name);
      double bed2 = it == pooled.end() ? 0.0 : std::max(0.0, it->second.first / it->second.second);
      double disc = discrepancy.of(obs[o].name);
      if (relative) bed2 *= square(obs[o].measured), disc *= std::fabs(obs[o].measured);
      rows[o] = {cond.label(), obs[o].name, obs[o].noise, start[c].noise[o], std::sqrt(bed2), disc};
      extra[o] = std::sqrt(2.0 * bed2 + disc * disc);
      m.features.push_back(rows[o]);
    }
    // The time-noise part correlated as the measured per-frame series are.
    Eigen::MatrixXd R = Eigen::MatrixXd::Identity(n, n);
    const auto* drumCondition = dynamic_cast<const calibration::DrumCondition*>(&cond);
    if (drumCondition) {
      std::vector<std::vector<double>> series(obs.size());
      std::vector<bool> has(obs.size(), false);
      for (std::size_t o = 0; o < obs.size(); ++o) {
        if (obs[o].distance) continue;
        for (const auto& f : drumCondition->measurement().perFrame) {
          const auto x = perFrame(obs[o].name, f);
          if (!x) break;
          series[o].push_back(*x);
          has[o] = true;
        }
      }
      for (std::size_t a = 0; a < obs.size(); ++a)
        for (std::size_t b = a + 1; b < obs.size(); ++b) {
          if (!has[a] || !has[b]) continue;
          const double rho = correlation(series[a], series[b]);
          const double time = rows[a].measurement * rows[b].measurement + rows[a].simulation * rows[b].simulation;
          const double r = rho * time / (rows[a].total() * rows[b].total());
          R(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = r;
          R(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(a)) = r;
        }
    }
    m.conditions[c] = calibration::ConditionNoise(extra, R);
  }

  // The check: each replicate against the start run, under the model's variance of a difference
  // of two twin runs (own noises and 2 bed^2; no measurement, no discrepancy).
  double ratio = 0.0;
  int count = 0;
  const std::size_t k = replicates.empty() ? 0 : replicates.front().size();
  for (std::size_t r = 0; r < k; ++r) {
    double J = 0.0;
    int N = 0;
    std::size_t row = 0;
    for (std::size_t c = 0; c < nc; ++c) {
      const auto& obs = p.conditions[c]->observations();
      const bool ran = replicates[c].size() > r && replicates[c][r].values.size() == obs.size();
      for (std::size_t o = 0; o < obs.size(); ++o) {
        if (obs[o].distance) continue;
        const FeatureNoise& f = m.features[row++];
        if (!ran) continue;
        const double a = replicates[c][r].values[o], b = start[c].values[o];
        if (!std::isfinite(a) || !std::isfinite(b)) continue;
        J += square(a - b) / (square(replicates[c][r].noise[o]) + square(start[c].noise[o]) + 2.0 * square(f.bed));
        ++N;
      }
    }
    if (N > 0) ratio += J / N, ++count, m.replicateObservations = N;
  }
  m.replicateRatio = count > 0 ? ratio / count : NAN;
  return m;
}

nlohmann::json NoiseModel::toJson() const {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& f : features)
    rows.push_back({{"condition", f.condition}, {"feature", f.name}, {"measurement", f.measurement},
                        {"simulation", f.simulation}, {"bed", f.bed}, {"discrepancy", f.discrepancy},
                        {"total", f.total()}});
  nlohmann::json correlation = nlohmann::json::array();
  for (const auto& c : conditions) correlation.push_back(c.toJson()["correlation"]);
  return {{"replicates", replicates},
          {"replicate_check", {{"j_over_n", std::isfinite(replicateRatio) ? nlohmann::json(replicateRatio) : nlohmann::json(nullptr)},
                               {"observations", replicateObservations}}},
          {"discrepancy_source", discrepancySource},
          {"features", rows},
          {"correlation", correlation}};
}

}  // namespace powdertwin::diagnosis
