// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/drum/FreeSurface.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace powdertwin::drum {

namespace {

// First set (clear) bit of a packed row at or after `from`; the row's length when there is none.
// Bits past the last column are clear, so a run always ends by the row's end.
int nextSet(const std::uint64_t* row, const BitMask& m, int from) {
  if (from >= m.cols) return m.cols;
  int i = from >> 6;
  std::uint64_t w = row[i] & (~std::uint64_t{0} << (from & 63));
  while (w == 0) {
    if (++i == m.words) return m.cols;
    w = row[i];
  }
  return std::min(m.cols, 64 * i + std::countr_zero(w));
}

int nextClear(const std::uint64_t* row, const BitMask& m, int from) {
  if (from >= m.cols) return m.cols;
  int i = from >> 6;
  std::uint64_t w = ~row[i] & (~std::uint64_t{0} << (from & 63));
  while (w == 0) {
    if (++i == m.words) return m.cols;
    w = ~row[i];
  }
  return std::min(m.cols, 64 * i + std::countr_zero(w));
}

}  // namespace

namespace {

// The largest 8-connected region of the mask, into `region` (the mask's size). Found from the
// mask's runs with a union-find instead of a per-pixel label image. A run's root is the
// component's first run in raster order, so among regions of equal area the first one wins, as
// with cv::connectedComponents' label order. The buffers live per thread, so a stream of frames
// does not allocate for each one. Returns false when the mask is empty.
bool largestRegion(const BitMask& mask, BitMask& region) {
  struct Run {
    int v, s, e;  // row, columns [s, e)
  };
  thread_local std::vector<Run> runs;
  thread_local std::vector<int> parent;
  thread_local std::vector<long> area;
  runs.clear();
  parent.clear();
  auto find = [&](int i) {
    while (parent[static_cast<std::size_t>(i)] != i) {
      const int up = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
      parent[static_cast<std::size_t>(i)] = up;  // path halving
      i = up;
    }
    return i;
  };
  const int W = mask.cols;
  int prevBegin = 0, prevEnd = 0;  // the previous row's runs
  for (int v = 0; v < mask.rows; ++v) {
    const std::uint64_t* row = mask.row(v);
    const int begin = static_cast<int>(runs.size());
    int j = prevBegin;
    for (int u = nextSet(row, mask, 0); u < W; u = nextSet(row, mask, u)) {
      const int e = nextClear(row, mask, u + 1);
      const int id = static_cast<int>(runs.size());
      runs.push_back({v, u, e});
      parent.push_back(id);
      // 8-neighbours above: runs of the previous row covering any column in [u - 1, e].
      while (j < prevEnd && runs[static_cast<std::size_t>(j)].e < u) ++j;
      for (int k = j; k < prevEnd && runs[static_cast<std::size_t>(k)].s <= e; ++k) {
        const int a = find(k), b = find(id);
        if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
      }
      u = e;
    }
    prevBegin = begin;
    prevEnd = static_cast<int>(runs.size());
  }
  region.create(mask.rows, mask.cols);
  std::fill(region.bits.begin(), region.bits.end(), std::uint64_t{0});
  if (runs.empty()) return false;
  area.assign(runs.size(), 0);
  for (std::size_t i = 0; i < runs.size(); ++i)
    area[static_cast<std::size_t>(find(static_cast<int>(i)))] += runs[i].e - runs[i].s;
  int best = 0;
  for (std::size_t i = 1; i < runs.size(); ++i)
    if (area[i] > area[static_cast<std::size_t>(best)]) best = static_cast<int>(i);
  for (std::size_t i = static_cast<std::size_t>(best); i < runs.size(); ++i) {
    if (find(static_cast<int>(i)) != best) continue;
    const Run& r = runs[i];
    std::uint64_t* row = region.row(r.v);
    for (int w = r.s >> 6; w <= (r.e - 1) >> 6; ++w) {
      const int lo = std::max(r.s - 64 * w, 0), hi = std::min(r.e - 64 * w, 64);  // bits [lo, hi)
      row[w] |= (hi == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << hi) - 1) & (~std::uint64_t{0} << lo);
    }
  }
  return true;
}

// Per column the row of the region's topmost pixel, -1 where the column holds none.
void columnTops(const BitMask& region, std::vector<int>& top) {
  thread_local std::vector<std::uint64_t> open;
  top.assign(static_cast<std::size_t>(region.cols), -1);
  open.assign(static_cast<std::size_t>(region.words), ~std::uint64_t{0});
  int left = region.cols;
  for (int v = 0; v < region.rows && left > 0; ++v) {
    const std::uint64_t* row = region.row(v);
    for (int w = 0; w < region.words; ++w) {
      std::uint64_t fresh = row[w] & open[static_cast<std::size_t>(w)];
      open[static_cast<std::size_t>(w)] &= ~fresh;
      for (; fresh != 0; fresh &= fresh - 1, --left) top[static_cast<std::size_t>(64 * w + std::countr_zero(fresh))] = v;
    }
  }
}

// Summed-area table of a packed mask: (rows + 1) x (cols + 1), CV_32S, S(v, u) = set pixels
// above row v and left of column u.
void summedArea(const BitMask& m, cv::Mat& sum) {
  sum.create(m.rows + 1, m.cols + 1, CV_32S);
  sum.row(0).setTo(0);
  for (int v = 0; v < m.rows; ++v) {
    const std::uint64_t* row = m.row(v);
    const int* above = sum.ptr<int>(v);
    int* out = sum.ptr<int>(v + 1);
    out[0] = 0;
    int run = 0;
    for (int u = 0; u < m.cols; ++u) {
      run += static_cast<int>((row[u >> 6] >> (u & 63)) & 1U);
      out[u + 1] = above[u + 1] + run;
    }
  }
}

inline int boxSum(const cv::Mat& s, int v0, int u0, int v1, int u1) {  // rows [v0, v1), columns [u0, u1)
  return s.at<int>(v1, u1) - s.at<int>(v0, u1) - s.at<int>(v1, u0) + s.at<int>(v0, u0);
}

}  // namespace

SurfaceProfile freeSurfaceProfile(const cv::Mat& workMask, const BedModel& model, double windowR) {
  if (workMask.empty()) return {};
  if (workMask.type() != CV_8UC1) {
    cv::Mat m8;
    cv::compare(workMask, 0, m8, cv::CMP_NE);
    return freeSurfaceProfile(packMask(m8), model, windowR);
  }
  return freeSurfaceProfile(packMask(workMask), model, windowR);
}

SurfaceProfile freeSurfaceProfile(const BitMask& workMask, const BedModel& model, double windowR) {
  SurfaceProfile p;
  if (workMask.rows == 0 || workMask.cols == 0) return p;
  thread_local BitMask region;
  thread_local std::vector<int> top;
  thread_local cv::Mat bedSum, insideSum;
  if (!largestRegion(workMask, region)) return p;
  columnTops(region, top);
  const DrumGeometry& d = model.workDrum;
  const int H = region.rows, W = region.cols;
  // The drum's inside, summed (the model's, when it carries it for this size).
  const cv::Mat* inside = &model.insideSum;
  if (inside->rows != H + 1 || inside->cols != W + 1) {
    cv::Mat in8 = model.inside;
    if (in8.rows != H || in8.cols != W) return p;
    summedArea(packMask(in8), insideSum);
    inside = &insideSum;
  }
  summedArea(region, bedSum);
  const int h = std::max(1, static_cast<int>(std::lround(windowR * d.r)));
  // Local density at pixel (u, v): the region's share of the drum's inside within the box of
  // half-width h centred there.
  const auto density = [&](int u, int v) {
    const int v0 = std::max(0, v - h), v1 = std::min(H, v + h + 1), u0 = std::max(0, u - h), u1 = std::min(W, u + h + 1);
    const int in = boxSum(*inside, v0, u0, v1, u1);
    return in > 0 ? static_cast<double>(boxSum(bedSum, v0, u0, v1, u1)) / in : 0.0;
  };
  for (int u = 0; u < W; ++u) {
    const double dx = u - d.cx;
    if (std::abs(dx) >= d.r - 1.0) continue;
    // Above the highest top within the box's columns, less h, the density is 0.
    int start = H;
    for (int k = std::max(0, u - h); k <= std::min(W - 1, u + h); ++k)
      if (top[static_cast<std::size_t>(k)] >= 0) start = std::min(start, top[static_cast<std::size_t>(k)]);
    if (start >= H) continue;
    const int rimTop = static_cast<int>(std::ceil(d.cy - std::sqrt(d.r * d.r - dx * dx)));
    const int rimBottom = static_cast<int>(std::floor(d.cy + std::sqrt(d.r * d.r - dx * dx)));
    int v = std::max({0, start - h, rimTop});
    double prev = density(u, v);
    if (prev >= 0.5) continue;  // dense from the rim down: no free surface in this column
    double cross = -1;
    for (++v; v <= std::min(H - 1, rimBottom); ++v) {
      const double rho = density(u, v);
      if (rho >= 0.5) {
        cross = v - 1 + (0.5 - prev) / (rho - prev);
        break;
      }
      prev = rho;
    }
    // The 0.5 line on the rim: the bed does not reach a free surface in this column.
    if (cross < 0 || std::hypot(dx, cross - d.cy) >= d.r - 1.0) continue;
    const cv::Point2d pt = model.toImage(u, cross);
    p.x.push_back(pt.x);
    p.y.push_back(pt.y);
  }
  return p;
}

SurfaceProfile topmostSurfaceProfile(const BitMask& workMask, const BedModel& model) {
  SurfaceProfile p;
  if (workMask.rows == 0 || workMask.cols == 0) return p;
  thread_local BitMask region;
  thread_local std::vector<int> top;
  if (!largestRegion(workMask, region)) return p;
  columnTops(region, top);
  const DrumGeometry& d = model.workDrum;
  for (int u = 0; u < region.cols; ++u) {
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

SurfaceShape meanSurfaceShape(const BedOccupancy& occupancy, const BedModel& model, const SurfaceWindows& windows) {
  if (occupancy.frames() == 0) return {};
  thread_local BitMask mean;
  occupancy.atLeast((occupancy.frames() + 1) / 2, mean);
  return surfaceShape(freeSurfaceProfile(mean, model), model.drum, windows);
}

}  // namespace powdertwin::drum
