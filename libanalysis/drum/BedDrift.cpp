// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/drum/BedDrift.h"

#include <cmath>
#include <cstdio>

namespace powdertwin::drum {

namespace {

constexpr double kCentroidFloorR = 0.005;
constexpr double kAngleFloorDeg = 0.5;

struct Line {
  double change = 0.0, se = 0.0, span = 0.0;
  long n = 0;
};

// Least-squares line through (t, v) (NaN values skipped): slope x span, and its standard error.
Line fitLine(const std::vector<double>& t, const std::vector<double>& v) {
  double st = 0, sv = 0;
  long n = 0;
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (std::isfinite(v[i])) st += t[i], sv += v[i], ++n, lo = std::min(lo, t[i]), hi = std::max(hi, t[i]);
  Line l;
  l.n = n;
  if (n < 4 || !(hi > lo)) return l;
  const double mt = st / n, mv = sv / n;
  double stt = 0, stv = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (std::isfinite(v[i])) stt += (t[i] - mt) * (t[i] - mt), stv += (t[i] - mt) * (v[i] - mv);
  const double slope = stv / stt;
  double rss = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (std::isfinite(v[i])) {
      const double r = v[i] - mv - slope * (t[i] - mt);
      rss += r * r;
    }
  l.span = hi - lo;
  l.change = slope * l.span;
  l.se = std::sqrt(rss / static_cast<double>(n - 2) / stt) * l.span;
  return l;
}

}  // namespace

BedDrift bedDrift(const DrumAnalysis& a) {
  std::vector<double> t, cx, cy, angle;
  const double fps = a.fps > 0 ? a.fps : 1.0;
  for (const auto& f : a.perFrame) {
    t.push_back(static_cast<double>(f.index) / fps);
    const bool bed = f.moments.valid();
    cx.push_back(bed ? f.moments.centroidR.x : NAN);
    cy.push_back(bed ? f.moments.centroidR.y : NAN);
    angle.push_back(f.surface.valid ? f.surface.angleDeg : NAN);
  }
  const Line lx = fitLine(t, cx), ly = fitLine(t, cy), la = fitLine(t, angle);
  BedDrift d;
  d.seconds = std::max({lx.span, ly.span, la.span});
  d.frames = std::max(lx.n, la.n);
  d.centroidXR = lx.change, d.centroidYR = ly.change, d.angleDeg = la.change;
  d.centroidXSe = lx.se, d.centroidYSe = ly.se, d.angleSe = la.se;
  const auto drifts = [](const Line& l, double floor) {
    return l.n >= 4 && std::fabs(l.change) > floor && std::fabs(l.change) > 3.0 * l.se;
  };
  char buf[256];
  if (drifts(lx, kCentroidFloorR) || drifts(ly, kCentroidFloorR)) {
    std::snprintf(buf, sizeof buf,
                  "the bed's centroid drifted by (%+.4f, %+.4f) R over the %.3g s recorded: the bed is not yet steady",
                  d.centroidXR, d.centroidYR, d.seconds);
    d.warnings.push_back(buf);
  }
  if (drifts(la, kAngleFloorDeg)) {
    std::snprintf(buf, sizeof buf, "the dynamic angle drifted by %+.2f deg over the %.3g s recorded: the bed is not yet steady",
                  d.angleDeg, d.seconds);
    d.warnings.push_back(buf);
  }
  d.steady = d.warnings.empty();
  return d;
}

nlohmann::json toJson(const BedDrift& d) {
  return {{"seconds", d.seconds},
          {"frames", d.frames},
          {"centroid_change_r", {d.centroidXR, d.centroidYR}},
          {"centroid_change_se_r", {d.centroidXSe, d.centroidYSe}},
          {"angle_change_deg", d.angleDeg},
          {"angle_change_se_deg", d.angleSe},
          {"steady", d.steady},
          {"warnings", d.warnings}};
}

}  // namespace powdertwin::drum
