// SPDX-License-Identifier: Apache-2.0
#pragma once
// Synthetic drum frames with an exactly known bed: the disc of the drum cut by a straight free
// surface (a circular segment), whose area and centroid have closed forms:
//   segment {p : (p - c)·n >= h}:  A = r² acos(h/r) - h sqrt(r² - h²),
//                                   centroid = c + n · 2 (r² - h²)^{3/2} / (3 A).
// Frames are drawn 8x oversampled and reduced with area averaging, so edges are exact to a
// fraction of a pixel; lab defects (gradient, noise, blur, JPEG) are added on top.
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "libanalysis/drum/DrumCamera.h"

namespace drumtest {

struct Bed {
  double cx = 199.5, cy = 199.5, r = 170;  // drum, px
  double fill = 0.5;                       // area fraction
  double angleDeg = 35;                    // surface angle, rises to the left when > 0
};

struct Look {
  int width = 400, height = 400;
  double empty = 215, powder = 50, wall = 90, outside = 30;
  double gradient = 0;     // relative light change over the diameter
  double noise = 0;        // sigma, gray levels
  double blur = 0;         // sigma, px
  int jpegQuality = 0;     // 0: no JPEG round trip
  bool lightBed = false;   // swap powder and empty brightness
  double vignetting = 0;   // light falls radially: x (1 - vignetting (rho / r)^2), rho from the drum centre
  double gain = 1;         // exposure: every level times this (an auto-exposure step, a flicker)
  double mount = -1;       // >= 0: a mount ring of this level around the rim (mountWidth px wide)
  double mountWidth = 20;
  int highlights = 0;      // specular spots on the bed: count, radius and level
  double highlightRadius = 1.5, highlightLevel = 245;
  unsigned seed = 7;
};

inline double segmentArea(double r, double h) { return r * r * std::acos(h / r) - h * std::sqrt(r * r - h * h); }

// Distance h from the centre to the surface line for the requested fill.
inline double surfaceOffset(double r, double fill) {
  double lo = -r, hi = r;  // area decreases with h
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (segmentArea(r, mid) > fill * M_PI * r * r ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

inline cv::Point2d normal(double angleDeg) {
  const double t = angleDeg * M_PI / 180;
  return {-std::sin(t), std::cos(t)};  // into the bed (down, toward the side it climbs)
}

inline cv::Point2d trueCentroid(const Bed& b) {
  const double h = surfaceOffset(b.r, b.fill);
  const double d = 2 * std::pow(b.r * b.r - h * h, 1.5) / (3 * segmentArea(b.r, h));
  const cv::Point2d n = normal(b.angleDeg);
  return {b.cx + d * n.x, b.cy + d * n.y};
}

inline double trueArea(const Bed& b) { return segmentArea(b.r, surfaceOffset(b.r, b.fill)); }

inline cv::Mat drawFrame(const Bed& b, const Look& look = {}) {
  constexpr int S = 8;
  const int W = look.width * S, H = look.height * S;
  auto up = [&](double v) { return (v + 0.5) * S - 0.5; };
  cv::Mat big(H, W, CV_8U, cv::Scalar(look.outside));
  const double powder = look.lightBed ? look.empty : look.powder, empty = look.lightBed ? look.powder : look.empty;
  if (look.mount >= 0)
    cv::circle(big, cv::Point2d(up(b.cx), up(b.cy)), static_cast<int>((b.r + 14 + look.mountWidth) * S), cv::Scalar(look.mount),
               cv::FILLED);
  cv::circle(big, cv::Point2d(up(b.cx), up(b.cy)), static_cast<int>((b.r + 14) * S), cv::Scalar(look.wall), cv::FILLED);
  // Inside: per pixel test against the circle and the surface line (exact in the big grid).
  const double h = surfaceOffset(b.r, b.fill);
  const cv::Point2d n = normal(b.angleDeg);
  for (int y = 0; y < H; ++y) {
    uchar* row = big.ptr<uchar>(y);
    const double py = (y + 0.5) / S - 0.5 - b.cy;
    for (int x = 0; x < W; ++x) {
      const double px = (x + 0.5) / S - 0.5 - b.cx;
      if (px * px + py * py > b.r * b.r) continue;
      row[x] = static_cast<uchar>(px * n.x + py * n.y >= h ? powder : empty);
    }
  }
  cv::Mat img;
  cv::resize(big, img, cv::Size(look.width, look.height), 0, 0, cv::INTER_AREA);
  cv::Mat f;
  img.convertTo(f, CV_32F);
  if (look.gradient != 0) {
    for (int y = 0; y < f.rows; ++y)
      for (int x = 0; x < f.cols; ++x)
        f.at<float>(y, x) *= static_cast<float>(1.0 + look.gradient * ((x - b.cx) * 0.8 + (y - b.cy) * 0.6) / (2 * b.r));
  }
  if (look.vignetting != 0) {
    for (int y = 0; y < f.rows; ++y)
      for (int x = 0; x < f.cols; ++x) {
        const double rho2 = ((x - b.cx) * (x - b.cx) + (y - b.cy) * (y - b.cy)) / (b.r * b.r);
        f.at<float>(y, x) *= static_cast<float>(1.0 - look.vignetting * rho2);
      }
  }
  if (look.highlights > 0) {
    // Spots drawn where the bed is (at least two spot radii inside it), seeded.
    cv::RNG rng(look.seed + 101);
    int drawn = 0;
    for (int tries = 0; drawn < look.highlights && tries < 100000; ++tries) {
      const double x = b.cx + rng.uniform(-b.r, b.r), y = b.cy + rng.uniform(-b.r, b.r);
      const double px = x - b.cx, py = y - b.cy;
      if (std::hypot(px, py) > b.r - 3 * look.highlightRadius) continue;
      if (px * n.x + py * n.y < h + 3 * look.highlightRadius) continue;
      cv::circle(f, cv::Point2d(x, y), static_cast<int>(std::lround(look.highlightRadius)), cv::Scalar(look.highlightLevel),
                 cv::FILLED, cv::LINE_AA);
      ++drawn;
    }
  }
  if (look.gain != 1) f *= look.gain;
  if (look.blur > 0) cv::GaussianBlur(f, f, cv::Size(0, 0), look.blur);
  if (look.noise > 0) {
    cv::RNG rng(look.seed);
    cv::Mat nz(f.size(), CV_32F);
    rng.fill(nz, cv::RNG::NORMAL, 0.0, look.noise);
    f += nz;
  }
  f.convertTo(img, CV_8U);
  if (look.jpegQuality > 0) {
    std::vector<uchar> buf;
    cv::imencode(".jpg", img, buf, {cv::IMWRITE_JPEG_QUALITY, look.jpegQuality});
    img = cv::imdecode(buf, cv::IMREAD_GRAYSCALE);
  }
  return img;
}

// A hexagonal layer of spheres of diameter d filling a drum of radius R (m, the virtual camera's
// frame: z up) below a surface tilted by angleDeg (rising to the left in the image), the bed
// covering about `fill` of the disc.
inline std::vector<powdertwin::drum::DrumParticle> tiltedBed(double fill, double angleDeg, double R = 0.027,
                                                             double d = 0.002) {
  const double a = angleDeg * M_PI / 180, nx = std::sin(a), nz = std::cos(a);  // up, out of the bed
  const double h = -surfaceOffset(R, fill);  // bed: x nx + z nz <= h
  std::vector<powdertwin::drum::DrumParticle> p;
  const double dz = d * std::sqrt(3.0) / 2;
  int row = 0;
  for (double z = -R + d / 2; z <= R; z += dz, ++row)
    for (double x = -R + (row % 2 ? d : d / 2); x <= R; x += d)
      if (std::hypot(x, z) <= R - d / 2 && x * nx + z * nz <= h - d / 2) p.push_back({x, 0.006, z, d / 2});
  return p;
}

// A colour frame (BGR): each channel drawn with its own powder and empty levels, the same
// defects on each.
inline cv::Mat drawColourFrame(const Bed& b, Look look, cv::Vec3d powderBgr, cv::Vec3d emptyBgr) {
  std::vector<cv::Mat> channels;
  for (int c = 0; c < 3; ++c) {
    look.powder = powderBgr[c];
    look.empty = emptyBgr[c];
    channels.push_back(drawFrame(b, look));
  }
  cv::Mat bgr;
  cv::merge(channels, bgr);
  return bgr;
}

}  // namespace drumtest
