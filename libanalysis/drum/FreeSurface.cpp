#include "libanalysis/drum/FreeSurface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace powdertwin::drum {

SurfaceProfile freeSurfaceProfile(const cv::Mat& workMask, const BedModel& model) {
  SurfaceProfile p;
  if (workMask.empty()) return p;
  // Plain labelling plus our own area count: several times cheaper than the WithStats variant.
  // The buffers live per thread, so a stream of frames does not allocate for each one.
  thread_local cv::Mat labels;
  thread_local std::vector<long> area;
  thread_local std::vector<int> firstRow, firstCol, lastCol, top;
  const int n = cv::connectedComponents(workMask, labels, 8, CV_32S, cv::CCL_SAUF);
  if (n < 2) return p;
  area.assign(static_cast<std::size_t>(n), 0);
  firstRow.assign(static_cast<std::size_t>(n), -1);
  firstCol.assign(static_cast<std::size_t>(n), labels.cols);
  lastCol.assign(static_cast<std::size_t>(n), -1);
  // Labels come in runs along a row: count a run at once; the first row a label appears in is its top.
  for (int v = 0; v < labels.rows; ++v) {
    const int* row = labels.ptr<int>(v);
    for (int u = 0; u < labels.cols;) {
      const int l = row[u];
      int end = u + 1;
      while (end < labels.cols && row[end] == l) ++end;
      const auto li = static_cast<std::size_t>(l);
      area[li] += end - u;
      if (firstRow[li] < 0) firstRow[li] = v;
      firstCol[li] = std::min(firstCol[li], u);
      lastCol[li] = std::max(lastCol[li], end - 1);
      u = end;
    }
  }
  int best = 1;
  for (int i = 2; i < n; ++i)
    if (area[static_cast<std::size_t>(i)] > area[static_cast<std::size_t>(best)]) best = i;
  const int W = labels.cols;
  top.assign(static_cast<std::size_t>(W), -1);
  // Only the columns the region spans: once each has its top pixel the scan ends.
  const auto bi = static_cast<std::size_t>(best);
  const int u0 = firstCol[bi], u1 = lastCol[bi];
  int remaining = u1 - u0 + 1;
  for (int v = firstRow[bi]; v < labels.rows && remaining > 0; ++v) {
    const int* row = labels.ptr<int>(v);
    for (int u = u0; u <= u1; ++u)
      if (row[u] == best && top[static_cast<std::size_t>(u)] < 0) {
        top[static_cast<std::size_t>(u)] = v;
        --remaining;
      }
  }
  const DrumGeometry& d = model.workDrum;
  for (int u = 0; u < W; ++u) {
    const int v = top[static_cast<std::size_t>(u)];
    if (v < 0) continue;
    // Top pixel on the rim: the bed does not reach the free surface in this column.
    if (std::hypot(u - d.cx, v - 0.5 - d.cy) >= d.r - 1.0) continue;
    const cv::Point2d pt = model.toImage(u, v - 0.5);
    p.x.push_back(pt.x);
    p.y.push_back(pt.y);
  }
  return p;
}

double profileAngleDeg(const SurfaceProfile& profile, double cx, double halfWidth) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < profile.x.size(); ++i) {
    const double x = profile.x[i] - cx;
    if (std::abs(x) > halfWidth) continue;
    n += 1;
    sx += x;
    sy += profile.y[i];
    sxx += x * x;
    sxy += x * profile.y[i];
  }
  const double den = n * sxx - sx * sx;
  if (n < 3 || den <= 0) return std::numeric_limits<double>::quiet_NaN();
  const double slope = (n * sxy - sx * sy) / den;  // dy/dx, y down
  return std::atan(slope) * 180.0 / CV_PI;
}

SurfaceShape surfaceShape(const SurfaceProfile& profile, const DrumGeometry& drum, const SurfaceWindows& w) {
  SurfaceShape s;
  const double angle = profileAngleDeg(profile, drum.cx, w.angleWindow * drum.r);
  if (!std::isfinite(angle)) return s;
  s.valid = true;
  s.angleDeg = angle;
  s.flowingAngleDeg = profileAngleDeg(profile, drum.cx, w.flowingChord * drum.r);
  // Line over the angle window for the deviation measure.
  {
    double n = 0, sx = 0, sy = 0;
    for (std::size_t i = 0; i < profile.x.size(); ++i)
      if (std::abs(profile.x[i] - drum.cx) <= w.angleWindow * drum.r) {
        n += 1;
        sx += profile.x[i] - drum.cx;
        sy += profile.y[i];
      }
    s.columns = static_cast<int>(n);
    const double slope = std::tan(angle * CV_PI / 180.0), icpt = (sy - slope * sx) / n;
    for (std::size_t i = 0; i < profile.x.size(); ++i) {
      const double x = profile.x[i] - drum.cx;
      if (std::abs(x) > w.angleWindow * drum.r) continue;
      const double dist = std::abs(profile.y[i] - (icpt + slope * x)) / std::sqrt(1 + slope * slope);
      s.maxDeviationR = std::max(s.maxDeviationR, dist / drum.r);
    }
  }
  // Cubic in drum radii by least squares.
  cv::Matx44d ata = cv::Matx44d::zeros();
  cv::Vec4d atb(0, 0, 0, 0);
  int m = 0;
  for (std::size_t i = 0; i < profile.x.size(); ++i) {
    const double u = (profile.x[i] - drum.cx) / drum.r;
    if (std::abs(u) > w.shapeWindow) continue;
    const double h = (drum.cy - profile.y[i]) / drum.r;
    const cv::Vec4d row(1, u, u * u, u * u * u);
    ata += row * row.t();
    atb += row * h;
    ++m;
  }
  cv::Vec4d c;
  if (m >= 8 && cv::solve(ata, atb, c, cv::DECOMP_SVD)) {
    s.curvature = c[2];
    s.sShape = c[3];
  }
  return s;
}

}  // namespace powdertwin::drum
