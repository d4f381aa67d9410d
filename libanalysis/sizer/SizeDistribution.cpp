// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/sizer/SizeDistribution.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace powdertwin::sizer {

namespace {

std::vector<double> sortedSizes(const std::vector<double>& sizes) {
  if (sizes.empty()) throw std::invalid_argument("no sizes");
  std::vector<double> s = sizes;
  for (double x : s)
    if (!(std::isfinite(x) && x > 0.0)) throw std::invalid_argument("a size is not positive: " + std::to_string(x));
  std::sort(s.begin(), s.end());
  return s;
}

}  // namespace

double numberQuantile(const std::vector<double>& sorted, double p) {
  const double at = std::clamp(p, 0.0, 1.0) * static_cast<double>(sorted.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(at));
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (at - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}

double volumeQuantile(const std::vector<double>& sorted, double p) {
  double total = 0.0;
  for (double x : sorted) total += x * x * x;
  const double target = std::clamp(p, 0.0, 1.0) * total;
  double below = 0.0;  // volume of the sizes before i
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const double v = sorted[i] * sorted[i] * sorted[i];
    if (below + v >= target) {
      if (i == 0) return sorted[0];
      return sorted[i - 1] + (target - below) / v * (sorted[i] - sorted[i - 1]);
    }
    below += v;
  }
  return sorted.back();
}

SizeStatistics sizeStatistics(const std::vector<double>& sizes) {
  const std::vector<double> s = sortedSizes(sizes);
  SizeStatistics st;
  st.count = s.size();
  st.min = s.front();
  st.max = s.back();
  double sum = 0.0;
  for (double x : s) sum += x;
  st.mean = sum / static_cast<double>(s.size());
  st.d10 = numberQuantile(s, 0.1);
  st.d50 = numberQuantile(s, 0.5);
  st.d90 = numberQuantile(s, 0.9);
  st.d10v = volumeQuantile(s, 0.1);
  st.d50v = volumeQuantile(s, 0.5);
  st.d90v = volumeQuantile(s, 0.9);
  return st;
}

std::vector<double> equalWidthEdges(const std::vector<double>& sizes, int classes) {
  if (classes < 1 || classes > 1000) throw std::invalid_argument("the number of classes must lie in 1..1000");
  const std::vector<double> s = sortedSizes(sizes);
  double lo = volumeQuantile(s, 0.01), hi = volumeQuantile(s, 0.99);
  if (!(hi > lo)) lo = s.front(), hi = s.back();
  if (!(hi > lo)) lo = 0.95 * s.front(), hi = 1.05 * s.back();  // every size the same
  std::vector<double> edges;
  for (int k = 0; k <= classes; ++k) edges.push_back(lo + (hi - lo) * k / classes);
  return edges;
}

ClassTable classTable(const std::vector<double>& sizes, const std::vector<double>& edges, bool endsTakeOutliers) {
  if (edges.size() < 2) throw std::invalid_argument("class edges: at least two are needed");
  for (std::size_t k = 0; k < edges.size(); ++k) {
    if (!(std::isfinite(edges[k]) && edges[k] > 0.0)) throw std::invalid_argument("class edges must be positive");
    if (k > 0 && !(edges[k] > edges[k - 1])) throw std::invalid_argument("class edges must increase");
  }
  const std::vector<double> s = sortedSizes(sizes);
  ClassTable t;
  t.endsTakeOutliers = endsTakeOutliers;
  double total = 0.0, outside = 0.0;
  for (std::size_t k = 0; k + 1 < edges.size(); ++k) t.rows.push_back({edges[k], edges[k + 1], 0.5 * (edges[k] + edges[k + 1]), 0, 0.0, 0.0});
  for (double x : s) {
    total += x * x * x;
    if (x < edges.front() || x > edges.back()) outside += x * x * x;
    if (x < edges.front()) {
      ++t.below;
      if (!endsTakeOutliers) continue;
      ++t.rows.front().count;
    } else if (x > edges.back()) {
      ++t.above;
      if (!endsTakeOutliers) continue;
      ++t.rows.back().count;
    } else {
      // The class whose lower edge is the last one <= x (the top edge belongs to the last class).
      const auto it = std::upper_bound(edges.begin(), edges.end(), x);
      const auto k = std::min<std::size_t>(static_cast<std::size_t>(it - edges.begin()) - 1, t.rows.size() - 1);
      ++t.rows[k].count;
    }
    ++t.counted;
  }
  if (t.counted == 0) throw std::invalid_argument("no size lies within the class edges");
  t.outsideVolumeFraction = outside / total;
  double volume = 0.0;
  for (const auto& r : t.rows) volume += static_cast<double>(r.count) * r.diameter * r.diameter * r.diameter;
  for (auto& r : t.rows) {
    r.numberFraction = static_cast<double>(r.count) / static_cast<double>(t.counted);
    r.massFraction = static_cast<double>(r.count) * r.diameter * r.diameter * r.diameter / volume;
  }
  return t;
}

params::ParticleParameters withSizeClasses(params::ParticleParameters p, const ClassTable& table,
                                           double coarseGrainingFactor) {
  std::vector<double> d, n;
  for (const auto& r : table.rows)
    if (r.count > 0) {
      // To the nanometre, far below a sizer's resolution, so that the set reads "0.0033 m".
      d.push_back(std::round(r.diameter * coarseGrainingFactor * 1e9) / 1e9);
      n.push_back(r.numberFraction);
    }
  const std::vector<double> m = params::massFractionsFromNumbers(d, n);
  p.sizes.clear();
  for (std::size_t k = 0; k < d.size(); ++k) p.sizes.push_back({d[k], m[k]});
  p.fractionsByNumber = true;
  return p;
}

nlohmann::json toJson(const SizeStatistics& s) {
  const auto mm = [](double m) { return m * 1e3; };
  return {{"count", s.count},
          {"unit", "mm"},
          {"min", mm(s.min)},
          {"max", mm(s.max)},
          {"mean", mm(s.mean)},
          {"number", {{"d10", mm(s.d10)}, {"d50", mm(s.d50)}, {"d90", mm(s.d90)}}},
          {"volume", {{"d10", mm(s.d10v)}, {"d50", mm(s.d50v)}, {"d90", mm(s.d90v)}}}};
}

nlohmann::json toJson(const ClassTable& t) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : t.rows)
    rows.push_back({{"lower_mm", r.lower * 1e3},
                    {"upper_mm", r.upper * 1e3},
                    {"diameter_mm", r.diameter * 1e3},
                    {"count", r.count},
                    {"number_fraction", r.numberFraction},
                    {"mass_fraction", r.massFraction}});
  return {{"classes", rows},
          {"counted", t.counted},
          {"below", t.below},
          {"above", t.above},
          {"outside_volume_fraction", t.outsideVolumeFraction},
          {"ends_take_outliers", t.endsTakeOutliers}};
}

}  // namespace powdertwin::sizer
