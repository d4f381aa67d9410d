// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/drum/DrumGeometry.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "libanalysis/common/InputError.h"
#include "libanalysis/common/JsonFields.h"
#include "libanalysis/common/Median.h"
#include "libdem/io/AtomicFile.h"
#include "powdertwin/Version.h"

namespace powdertwin::drum {

using stats::median;

cv::Rect DrumGeometry::bounds(cv::Size image) const {
  const int x0 = std::max(0, static_cast<int>(std::floor(cx - r)));
  const int y0 = std::max(0, static_cast<int>(std::floor(cy - r)));
  const int x1 = std::min(image.width, static_cast<int>(std::ceil(cx + r)) + 1);
  const int y1 = std::min(image.height, static_cast<int>(std::ceil(cy + r)) + 1);
  return {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

namespace {

DrumGeometry kasaFit(const std::vector<cv::Point2d>& pts) {
  // x² + y² + D x + E y + F = 0, linear in D, E, F.
  cv::Mat A(static_cast<int>(pts.size()), 3, CV_64F), b(static_cast<int>(pts.size()), 1, CV_64F);
  for (int i = 0; i < A.rows; ++i) {
    const auto& p = pts[static_cast<std::size_t>(i)];
    A.at<double>(i, 0) = p.x;
    A.at<double>(i, 1) = p.y;
    A.at<double>(i, 2) = 1.0;
    b.at<double>(i) = -(p.x * p.x + p.y * p.y);
  }
  cv::Mat s;
  if (!cv::solve(A, b, s, cv::DECOMP_SVD)) return {};
  const double cx = -s.at<double>(0) / 2, cy = -s.at<double>(1) / 2;
  const double r2 = cx * cx + cy * cy - s.at<double>(2);
  return r2 > 0 ? DrumGeometry{cx, cy, std::sqrt(r2)} : DrumGeometry{};
}


// Offset (within half a sample) of the vertex of the parabola through a peak sample g0 and its
// neighbours gm, gp.
double peakOffset(double gm, double g0, double gp) {
  const double den = gm - 2 * g0 + gp;
  return std::abs(den) > 1e-9 ? std::clamp(0.5 * (gm - gp) / den, -0.5, 0.5) : 0.0;
}

double sampleBilinear(const cv::Mat& g, double x, double y) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= g.cols || y0 + 1 >= g.rows) return -1.0;
  const double fx = x - x0, fy = y - y0;
  const float* r0 = g.ptr<float>(y0);
  const float* r1 = g.ptr<float>(y0 + 1);
  return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) + fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
}

// An edge concentric with `outer` and a rim width inside it, on the upper arc (where the drum
// is empty). Along each ray from outer's centre, outer's edge is located (the strongest slope
// within `gap` of it: the reference may be a Hough guess a pixel or two off), then the
// strongest local peak of the slope, of either sign, between `gap` inward of that and `depth`
// inward of outer; of the opposite sign to outer's edge already from `oppositeGap` inward (a
// thin rim darker or lighter than both its sides: two edges of opposite sign stay apart under
// blur, where two of one sign merge). It counts when a third of the rays or more agree on its
// sign, their peaks lie on a circle concentric with outer (to a few per cent of the radius) and
// each is at least a fifth as strong as outer's edge (noise peaks are weaker).
struct InnerEdge {
  DrumGeometry circle;
  int sign = 0;  // 0: falling outward, 1: rising outward
  double strength = 0;
};

// Least distance between the two edges of the ring: about three blur widths of the edge.
double innerEdgeGap(double detail) { return 3.0 + 2.0 * detail; }
// The same for edges of opposite sign (a thin rim): their slopes' peaks stay apart down to
// about two blur widths.
double oppositeEdgeGap(double detail) { return 2.0 * detail; }

std::optional<InnerEdge> innerConcentricEdge(const cv::Mat& f, const DrumGeometry& outer, double outerStrength,
                                             double detail) {
  // Whole-pixel steps (the refinement that follows locates the edge finely); the slope at a
  // peak is then measured over one pixel, as the refinement measures it.
  const double stepR = 1.0, gap = innerEdgeGap(detail), depth = std::max(gap + 6.0, 0.15 * outer.r);
  const double minStrength = 0.2 * outerStrength;
  const double r0 = outer.r - depth;  // prof[i] at r0 + i stepR, up to gap beyond outer
  const int m = static_cast<int>((depth + gap) / stepR) + 1;
  const int iOuterLo = static_cast<int>((depth - gap) / stepR), iOuterHi = m - 2;
  const int rays = 240;  // a third of the refinement's: this only has to tell whether there is such an edge
  std::vector<double> prof(static_cast<std::size_t>(m));
  std::vector<cv::Point2d> pts[2];
  std::vector<double> strengths[2];
  int upper = 0;
  // Rays in four interleaved rounds: after the first, a drum without such an edge (nearly every
  // frame: inward of the rim lies only the empty drum's gentle shading) is told by the few peaks.
  for (int j = 0; j < rays; ++j) {
    const int k = 4 * (j % (rays / 4)) + j / (rays / 4);
    if (j == rays / 4 && 8 * (pts[0].size() + pts[1].size()) < static_cast<std::size_t>(upper)) return std::nullopt;
    const double th = 2 * CV_PI * k / rays, ux = std::cos(th), uy = std::sin(th);
    if (uy >= -0.5) continue;
    bool ok = true;
    for (int i = 0; i < m && ok; ++i) {
      const double rr = r0 + i * stepR;
      prof[static_cast<std::size_t>(i)] = sampleBilinear(f, outer.cx + rr * ux, outer.cy + rr * uy);
      ok = prof[static_cast<std::size_t>(i)] >= 0;
    }
    if (!ok) continue;
    ++upper;
    auto g = [&](int i) {
      return std::abs(prof[static_cast<std::size_t>(i + 1)] - prof[static_cast<std::size_t>(i - 1)]);
    };
    int iOuter = iOuterLo;
    for (int i = iOuterLo + 1; i <= iOuterHi; ++i)
      if (g(i) > g(iOuter)) iOuter = i;
    const int last = iOuter - static_cast<int>(gap / stepR);
    const int lastOpposite = iOuter - static_cast<int>(std::ceil(oppositeEdgeGap(detail) / stepR));
    const auto rising = [&](int i) { return prof[static_cast<std::size_t>(i + 1)] > prof[static_cast<std::size_t>(i - 1)]; };
    const bool outerRises = rising(iOuter);
    int best = -1;
    double bestG = minStrength;
    for (int i = 2; i <= lastOpposite; ++i) {
      const double gi = g(i);
      if (i > last && rising(i) == outerRises) continue;
      if (gi > bestG && gi >= g(i - 1) && gi >= g(i + 1)) {
        bestG = gi;
        best = i;
      }
    }
    if (best < 0) continue;
    const double off = peakOffset(g(best - 1), g(best), g(best + 1));
    const double rr = r0 + (best + off) * stepR;
    const double slope = sampleBilinear(f, outer.cx + (rr + 0.5) * ux, outer.cy + (rr + 0.5) * uy) -
                         sampleBilinear(f, outer.cx + (rr - 0.5) * ux, outer.cy + (rr - 0.5) * uy);
    if (std::abs(slope) < minStrength) continue;
    const int s = slope > 0 ? 1 : 0;
    pts[s].emplace_back(outer.cx + rr * ux, outer.cy + rr * uy);
    strengths[s].push_back(std::abs(slope));
  }
  const int s = pts[1].size() > pts[0].size() ? 1 : 0;
  if (pts[s].size() < 20 || 3 * pts[s].size() < static_cast<std::size_t>(upper)) return std::nullopt;
  DrumGeometry c = fitCircle(pts[s]);
  if (!c.valid() || std::hypot(c.cx - outer.cx, c.cy - outer.cy) > 0.03 * outer.r) {
    // The upper arc alone fixes a free circle poorly (a thin rim's weaker edge is noisy): the
    // circle concentric with outer through the points' median radius.
    std::vector<double> radii;
    for (const auto& q : pts[s]) radii.push_back(std::hypot(q.x - outer.cx, q.y - outer.cy));
    c = DrumGeometry{outer.cx, outer.cy, median(radii)};
  }
  if (c.r > outer.r - 2.0 ||
      c.r < outer.r - depth - 1.0)
    return std::nullopt;
  // most of the rays' peaks on that circle (not scattered noise or a bed surface)
  std::size_t on = 0;
  for (const auto& p : pts[s]) on += std::abs(std::hypot(p.x - c.cx, p.y - c.cy) - c.r) <= 1.0 + detail ? 1 : 0;
  if (2 * on < pts[s].size()) return std::nullopt;
  return InnerEdge{c, s, median(strengths[s])};
}

}  // namespace

DrumGeometry fitCircle(const std::vector<cv::Point2d>& points) {
  std::vector<cv::Point2d> pts = points;
  DrumGeometry c;
  for (int iter = 0; iter < 6 && pts.size() >= 3; ++iter) {
    c = kasaFit(pts);
    if (!c.valid()) return c;
    std::vector<double> res;
    res.reserve(pts.size());
    for (const auto& p : pts) res.push_back(std::abs(std::hypot(p.x - c.cx, p.y - c.cy) - c.r));
    const double mad = std::max(median(res), 0.05);
    std::vector<cv::Point2d> kept;
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (res[i] <= 3.0 * 1.4826 * mad) kept.push_back(pts[i]);
    if (kept.size() == pts.size() || kept.size() < 3) break;
    pts.swap(kept);
  }
  return c;
}

namespace {

DrumGeometry searchDrum(const cv::Mat& gray, const std::string& source) {
  // Hough on a copy about 200 px across: the guess only has to fall within the refinement's
  // band (several per cent of the radius), and the search costs about the square of the size.
  const double shrink = std::max(1.0, std::max(gray.cols, gray.rows) / 200.0);
  cv::Mat small;
  cv::resize(gray, small, cv::Size(), 1.0 / shrink, 1.0 / shrink, cv::INTER_AREA);
  cv::GaussianBlur(small, small, cv::Size(5, 5), 1.5);
  const int minSide = std::min(small.cols, small.rows);
  std::vector<cv::Vec3f> circles;
  cv::HoughCircles(small, circles, cv::HOUGH_GRADIENT, 1.0, minSide, 80, 30, minSide / 5,
                   static_cast<int>(0.6 * std::max(small.cols, small.rows)));
  if (circles.empty())
    cv::HoughCircles(small, circles, cv::HOUGH_GRADIENT, 1.0, minSide, 40, 18, minSide / 5,
                     static_cast<int>(0.6 * std::max(small.cols, small.rows)));
  if (circles.empty())
    throw InputError(source, "no drum (circular rim) found in the frame; give --drum cx,cy,r or --calibration");
  DrumGeometry guess{(circles[0][0] + 0.5) * shrink - 0.5, (circles[0][1] + 0.5) * shrink - 0.5,
                     circles[0][2] * shrink};

  // Refine on the full image. The rim is taken to be the image's strongest circular edge where
  // the empty drum meets the wall (true for back-lit and front-lit drums alike); along each ray
  // the strongest edge of that sign near the guessed radius is located to a sub-sample.
  // Smoothing and band widths scale with the image's size in units of about 400 px.
  const double detail = std::max(1.0, std::max(gray.cols, gray.rows) / 400.0);
  // Smoothed in float straight from the 8-bit frame: the kernel and the filter of
  // cv::GaussianBlur on a float copy (getGaussianKernel, 4 sigma each side), one image less.
  const double sigma = std::max(1.0, 0.5 * detail);
  const cv::Mat kernel = cv::getGaussianKernel(cvRound(sigma * 4 * 2 + 1) | 1, sigma, CV_32F);
  cv::Mat f;
  cv::sepFilter2D(gray, f, CV_32F, kernel, kernel);
  const int rays = 720;
  // The Hough circle may be the wall's outer edge: search mostly inward of it.
  const double band = std::max(4.0, 0.12 * guess.r) + 2.0 * detail, stepR = 0.5;
  const double searchCentre = guess.r - 0.5 * band;
  const int n = static_cast<int>(2 * band / stepR) + 1;
  struct RayEdge {
    double pos[2] = {0, 0};  // radius of the strongest falling / rising edge (outward)
    double strength[2] = {0, 0};
    double ux = 0, uy = 0;
  };
  std::vector<RayEdge> rayEdges;
  std::vector<double> prof(static_cast<std::size_t>(n));
  auto edgesOnRay = [&](double r0, double halfBand, double ux, double uy, RayEdge& e) {
    const int m = static_cast<int>(2 * halfBand / stepR) + 1;
    if (static_cast<int>(prof.size()) < m) prof.resize(static_cast<std::size_t>(m));
    for (int i = 0; i < m; ++i) {
      const double rr = r0 - halfBand + i * stepR;
      prof[static_cast<std::size_t>(i)] = sampleBilinear(f, guess.cx + rr * ux, guess.cy + rr * uy);
      if (prof[static_cast<std::size_t>(i)] < 0) return false;
    }
    auto d = [&](int i) { return prof[static_cast<std::size_t>(i + 1)] - prof[static_cast<std::size_t>(i - 1)]; };
    for (int sgn = 0; sgn < 2; ++sgn) {
      int best = -1;
      double bestG = 0;
      for (int i = 1; i + 1 < m; ++i) {
        const double g = sgn == 0 ? -d(i) : d(i);
        if (g > bestG) {
          bestG = g;
          best = i;
        }
      }
      if (best < 2 || best > m - 3) continue;
      auto gAt = [&](int i) { return sgn == 0 ? -d(i) : d(i); };
      const double off = peakOffset(gAt(best - 1), gAt(best), gAt(best + 1));
      e.pos[sgn] = r0 - halfBand + (best + off) * stepR;
      e.strength[sgn] = bestG;
    }
    return true;
  };
  // Only the upper rays' edges are used below; of the others it only matters whether they stay
  // inside the image, which their two ends tell (the valid sample positions form a rectangle).
  int inside = 0;
  for (int k = 0; k < rays; ++k) {
    const double th = 2 * CV_PI * k / rays;
    RayEdge e;
    e.ux = std::cos(th);
    e.uy = std::sin(th);
    if (e.uy < -0.5) {
      if (!edgesOnRay(searchCentre, band, e.ux, e.uy, e)) continue;
      rayEdges.push_back(e);
    } else {
      const double rLo = searchCentre - band, rHi = searchCentre - band + (n - 1) * stepR;
      if (sampleBilinear(f, guess.cx + rLo * e.ux, guess.cy + rLo * e.uy) < 0 ||
          sampleBilinear(f, guess.cx + rHi * e.ux, guess.cy + rHi * e.uy) < 0)
        continue;
    }
    ++inside;
  }
  guess.refined = false;  // until the refinement below succeeds
  if (inside < 40) return guess;
  auto percentile = [](std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
  };
  // The upper part of the drum is empty (the bed lies low): its rays tell the sign and the
  // strength of the inner rim edge. Elsewhere an edge of that sign and similar strength counts.
  std::vector<double> s0, s1;
  for (const auto& e : rayEdges)
    if (e.uy < -0.6) {
      s0.push_back(e.strength[0]);
      s1.push_back(e.strength[1]);
    }
  if (s0.size() < 20) return guess;
  const double p0 = percentile(s0, 0.5), p1 = percentile(s1, 0.5);
  int sgn = p0 >= p1 ? 0 : 1;  // 0: interior brighter than the wall
  double keep = 0.7 * std::max(p0, p1);
  std::vector<cv::Point2d> pts;
  for (const auto& e : rayEdges)
    if (e.uy < -0.5 && e.strength[sgn] >= keep)  // first fit: the empty upper arc only
      pts.emplace_back(guess.cx + e.pos[sgn] * e.ux, guess.cy + e.pos[sgn] * e.uy);
  DrumGeometry fit = pts.size() >= 20 ? fitCircle(pts) : DrumGeometry{};
  const bool fitted = fit.valid() && std::hypot(fit.cx - guess.cx, fit.cy - guess.cy) <= 0.1 * guess.r &&
                      std::abs(fit.r - guess.r) <= 0.2 * guess.r;
  // The wall seen edge-on is a ring with two circular edges. When the empty drum is barely
  // lighter or darker than the wall, the outer edge (wall to surroundings) is the stronger and
  // the circle so far lies on it; the inner circle is then a second concentric edge, of either
  // sign, a rim width inward on the empty upper arc. Where there is none (the usual case: only
  // the empty drum's gentle shading inward of the rim), nothing changes.
  // A bed reaching the upper arc can pull the first fit off both edges; the Hough guess is then
  // the second reference to look inward of, unless it is the outer edge of the fit's own ring
  // (concentric, a rim width or more outside it: the fit then already holds the inner edge).
  std::optional<InnerEdge> inner;
  if (fitted) inner = innerConcentricEdge(f, fit, std::max(p0, p1), detail);
  const bool fitInsideGuess = fitted && std::hypot(fit.cx - guess.cx, fit.cy - guess.cy) <= 0.03 * guess.r &&
                              fit.r <= guess.r - innerEdgeGap(detail);
  const bool sameCircle =
      fitted && std::hypot(fit.cx - guess.cx, fit.cy - guess.cy) + std::abs(fit.r - guess.r) <= 2.0;
  if (!inner && !fitInsideGuess && !sameCircle) inner = innerConcentricEdge(f, guess, std::max(p0, p1), detail);
  // A drum in a mount shows rings within rings (mount, rim, interior): the drum's inner circle
  // is the innermost such edge, so look inward again from each one found (an edge as strong as
  // a ring's: shading, noise and the bed surface make weaker ones).
  for (int level = 0; inner && level < 3; ++level) {
    const std::optional<InnerEdge> deeper = innerConcentricEdge(f, inner->circle, std::max(p0, p1), detail);
    if (!deeper || deeper->strength < 0.5 * inner->strength) break;
    inner = deeper;
  }
  if (inner) {
    fit = inner->circle;
    sgn = inner->sign;
    keep = 0.7 * inner->strength;
  } else if (!fitted) {
    return guess;
  }
  // Then all the way round, in a narrow band about the last fit (the wall's outer edge and the
  // bed surface lie outside it).
  for (int pass = 0; pass < 2; ++pass) {
    pts.clear();
    for (int k = 0; k < rays; ++k) {
      const double th = 2 * CV_PI * k / rays;
      RayEdge e;
      e.ux = std::cos(th);
      e.uy = std::sin(th);
      const double ox = fit.cx - guess.cx, oy = fit.cy - guess.cy;
      // radius along this ray (from the guess centre) at which the fitted circle lies
      const double b = ox * e.ux + oy * e.uy, c = ox * ox + oy * oy - fit.r * fit.r;
      const double r0 = b + std::sqrt(std::max(0.0, b * b - c));
      if (edgesOnRay(r0, 3.0 + detail, e.ux, e.uy, e) && e.strength[sgn] >= keep)
        pts.emplace_back(guess.cx + e.pos[sgn] * e.ux, guess.cy + e.pos[sgn] * e.uy);
    }
    if (pts.size() >= 20) {
      const DrumGeometry again = fitCircle(pts);
      if (again.valid() && std::hypot(again.cx - fit.cx, again.cy - fit.cy) < 0.05 * fit.r) fit = again;
    }
  }
  fit.refined = true;
  return fit;
}

}  // namespace

DrumGeometry findDrum(const cv::Mat& gray, const std::string& source) {
  if (gray.empty() || gray.type() != CV_8UC1) throw InputError(source, "empty frame, cannot find the drum");
  // OpenCV's own parallel loops run on the calling thread (OpenCV does not split a loop nested in
  // another, and runs a loop over one item directly): the search gains nothing from OpenCV's pool
  // while a decoder keeps the other core busy, and on one thread the Hough candidates are merged
  // in a fixed order, so the circle is the same from run to run.
  DrumGeometry found;
  cv::parallel_for_(cv::Range(0, 1), [&](const cv::Range&) { found = searchDrum(gray, source); });
  return found;
}

DrumGeometry loadDrumCalibration(const std::filesystem::path& file) {
  const nlohmann::json j = readJsonFile(file);  // names the file, line and column of broken JSON
  DrumGeometry d;
  for (auto [key, dst] : {std::pair{"cx", &d.cx}, std::pair{"cy", &d.cy}, std::pair{"r", &d.r}}) {
    if (!j.contains(key) || !j[key].is_number())
      throw InputError(file.string(), std::string("drum calibration lacks the number \"") + key + "\" (pixels)");
    *dst = j[key].get<double>();
  }
  if (!std::isfinite(d.cx) || !std::isfinite(d.cy) || !(d.r > 0) || !std::isfinite(d.r))
    throw InputError(file.string(), "drum calibration needs finite cx, cy and r > 0 (pixels)");
  return d;
}

void saveDrumCalibration(const std::filesystem::path& file, const DrumGeometry& drum) {
  nlohmann::json j = {
      {"cx", drum.cx}, {"cy", drum.cy}, {"r", drum.r}, {"units", "px"}, {"version", powdertwin::kVersion}};
  writeTextAtomically(file, j.dump(2) + "\n");
}

}  // namespace powdertwin::drum
