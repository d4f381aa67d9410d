// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/drum/BedMask.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "libanalysis/drum/LightBlur.h"

namespace powdertwin::drum {
namespace {

// Otsu threshold over the pixels where mask != 0.
int otsu(const cv::Mat& img, const cv::Mat& mask) {
  std::array<double, 256> hist{};
  double n = 0;
  for (int y = 0; y < img.rows; ++y) {
    const uchar* p = img.ptr<uchar>(y);
    const uchar* m = mask.ptr<uchar>(y);
    for (int x = 0; x < img.cols; ++x)
      if (m[x]) {
        hist[p[x]] += 1;
        n += 1;
      }
  }
  if (n == 0) return 128;
  double sumAll = 0;
  for (int i = 0; i < 256; ++i) sumAll += i * hist[static_cast<std::size_t>(i)];
  double w0 = 0, sum0 = 0, best = -1;
  int bestT = 128;
  for (int t = 0; t < 256; ++t) {
    w0 += hist[static_cast<std::size_t>(t)];
    sum0 += t * hist[static_cast<std::size_t>(t)];
    if (w0 == 0 || w0 == n) continue;
    const double m0 = sum0 / w0, m1 = (sumAll - sum0) / (n - w0);
    const double between = w0 * (n - w0) * (m0 - m1) * (m0 - m1);
    if (between > best) {
      best = between;
      bestT = t;
    }
  }
  return bestT;
}

// The light over the drum and the two classes' brightness, fitted jointly: log(1 + I) = a_k +
// q(x, y) over the pixels of the bed (k = 0) and of the empty drum (k = 1), q a quadratic without
// constant in the drum's own coordinates (x, y in drum radii from its centre). The light is a
// product, as vignetting and uneven lighting are: the same q darkens bed and background alike,
// and both classes together cover the disc, so the fit does not extrapolate a class's surface
// into the half where it has no pixels. Every other pixel is used.
struct Illumination {
  double level[2] = {0, 0};      // exp(a_k) - 1: the class's brightness where q = 0 (the centre)
  cv::Vec<double, 5> shape{};    // q: x, y, x², y², xy
  bool valid = false;
  double light(double x, double y) const {
    return std::exp(shape[0] * x + shape[1] * y + shape[2] * x * x + shape[3] * y * y + shape[4] * x * y);
  }
};

Illumination fitIllumination(const cv::Mat& img, const cv::Mat& bedMask, const cv::Mat& emptyMask, const DrumGeometry& d) {
  cv::Matx<double, 7, 7> ata = cv::Matx<double, 7, 7>::zeros();
  cv::Vec<double, 7> atb{};
  long count[2] = {0, 0};
  for (int v = 0; v < img.rows; v += 2) {
    const uchar* p = img.ptr<uchar>(v);
    const uchar* mb = bedMask.ptr<uchar>(v);
    const uchar* me = emptyMask.ptr<uchar>(v);
    const double y = (v - d.cy) / d.r;
    for (int u = 0; u < img.cols; u += 2) {
      const int k = mb[u] ? 0 : me[u] ? 1 : -1;
      if (k < 0) continue;
      const double x = (u - d.cx) / d.r;
      const cv::Vec<double, 7> row(k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, x, y, x * x, y * y, x * y);
      ata += row * row.t();
      atb += row * std::log1p(static_cast<double>(p[u]));
      ++count[k];
    }
  }
  Illumination out;
  if (count[0] < 60 || count[1] < 60) return out;
  cv::Vec<double, 7> s;
  if (!cv::solve(ata, atb, s, cv::DECOMP_SVD)) return out;
  out.level[0] = std::expm1(s[0]);
  out.level[1] = std::expm1(s[1]);
  for (int j = 0; j < 5; ++j) out.shape[j] = s[j + 2];
  out.valid = std::isfinite(out.level[0]) && std::isfinite(out.level[1]);
  return out;
}

}  // namespace

BedModel calibrateBed(const cv::Mat& gray, const DrumGeometry& drum, const BedMaskOptions& options) {
  if (gray.empty() || gray.type() != CV_8UC1) throw std::invalid_argument("calibrateBed: expected an 8-bit gray frame");
  if (!drum.valid()) throw std::invalid_argument("calibrateBed: drum radius must be positive");
  BedModel m;
  m.drum = drum;
  m.factor = std::max(1, static_cast<int>(std::ceil(2.0 * drum.r / options.maxWorkingDiameter)));
  cv::Rect roi = drum.bounds(gray.size());
  // Extend the crop to a multiple of the factor so INTER_AREA reduces by exact blocks.
  const int k = m.factor;
  auto grow = [&](int& pos, int& len, int limit) {
    int want = (len + k - 1) / k * k;
    int extra = want - len;
    int before = std::min(pos, extra / 2);
    pos -= before;
    extra -= before;
    int after = std::min(limit - (pos + len + before), extra);
    len += before + after;
    extra -= after;
    if (extra > 0) {  // cannot grow: trim instead
      len = len / k * k;
    }
  };
  grow(roi.x, roi.width, gray.cols);
  grow(roi.y, roi.height, gray.rows);
  if (roi.width < 8 * k || roi.height < 8 * k) throw std::invalid_argument("drum circle lies (almost) outside the frame");
  m.roi = roi;
  m.workDrum = {(drum.cx - roi.x + 0.5) / k - 0.5, (drum.cy - roi.y + 0.5) / k - 0.5, drum.r / k};

  const int W = roi.width / k, H = roi.height / k;
  m.inside = cv::Mat::zeros(H, W, CV_8U);
  for (int v = 0; v < H; ++v) {
    uchar* p = m.inside.ptr<uchar>(v);
    for (int u = 0; u < W; ++u) {
      const double dx = u - m.workDrum.cx, dy = v - m.workDrum.cy;
      if (dx * dx + dy * dy <= m.workDrum.r * m.workDrum.r) p[u] = 255;
    }
  }
  m.insidePixels = cv::countNonZero(m.inside);
  const int rad = std::max(1, static_cast<int>(std::lround(options.cleanRadius * m.workDrum.r)));
  m.kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * rad + 1, 2 * rad + 1));
  m.kernelParts = rectangleCover(m.kernel);
  packMask(m.inside, m.insideBits);
  cv::integral(m.inside / 255, m.insideSum, CV_32S);

  m.threshold = cv::Mat(H, W, CV_8U, cv::Scalar(128));
  cv::Mat work = workingImage(gray, m);

  // Polarity: the bed lies in the lower part of the drum.
  if (options.polarity == BedPolarity::Auto) {
    double lo = 0, nlo = 0, up = 0, nup = 0;
    for (int v = 0; v < H; ++v) {
      const double dy = (v - m.workDrum.cy) / m.workDrum.r;
      if (std::abs(dy) < 0.35) continue;
      const uchar* p = work.ptr<uchar>(v);
      const uchar* in = m.inside.ptr<uchar>(v);
      for (int u = 0; u < W; ++u) {
        if (!in[u]) continue;
        if (dy > 0) {
          lo += p[u];
          nlo += 1;
        } else {
          up += p[u];
          nup += 1;
        }
      }
    }
    m.darkBed = !(nlo > 0 && nup > 0) || lo / nlo <= up / nup;
  } else {
    m.darkBed = options.polarity == BedPolarity::DarkOnLight;
  }

  // Initial split, then refit the two brightness planes with the corrected threshold.
  const int t0 = otsu(work, m.inside);
  m.threshold.setTo(cv::Scalar(t0));
  {
    // Two classes worth the name: each at least 1 % of the inside, their means 8 levels apart.
    double sum[2] = {0, 0};
    long count[2] = {0, 0};
    for (int v = 0; v < H; ++v) {
      const uchar* p = work.ptr<uchar>(v);
      const uchar* in = m.inside.ptr<uchar>(v);
      for (int u = 0; u < W; ++u)
        if (in[u]) {
          const int side = p[u] > t0 ? 1 : 0;
          sum[side] += p[u];
          ++count[side];
        }
    }
    const long minority = std::min(count[0], count[1]);
    m.contrast = minority >= m.insidePixels / 100 && minority > 0 && sum[1] / count[1] - sum[0] / count[0] >= 8.0;
  }
  cv::Mat bed;
  cv::compare(work, cv::Scalar(t0), bed, m.darkBed ? cv::CMP_LT : cv::CMP_GT);
  cv::Mat core = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * rad + 3, 2 * rad + 3));
  cv::Mat insideCore;
  cv::erode(m.inside, insideCore, core);
  for (int iter = 0; iter < 2; ++iter) {
    cv::Mat bedCore, emptyCore, notBed;
    cv::erode(bed, bedCore, core);
    cv::bitwise_not(bed, notBed);
    cv::erode(notBed, emptyCore, core);
    cv::bitwise_and(bedCore, insideCore, bedCore);
    cv::bitwise_and(emptyCore, insideCore, emptyCore);
    const long nb = cv::countNonZero(bedCore), ne = cv::countNonZero(emptyCore);
    if (nb < 60 || ne < 60) break;  // drum (almost) empty or full: keep the global threshold
    const Illumination light = fitIllumination(work, bedCore, emptyCore, m.workDrum);
    if (!light.valid || std::abs(light.level[0] - light.level[1]) < 4.0) {
      m.threshold.setTo(cv::Scalar(t0));  // no contrast between the classes: the fit means nothing
      break;
    }
    // The threshold halfway between the classes, under the light where the pixel is.
    const double mid = 0.5 * (light.level[0] + light.level[1]);
    for (int v = 0; v < H; ++v) {
      uchar* t = m.threshold.ptr<uchar>(v);
      const double y = (v - m.workDrum.cy) / m.workDrum.r;
      for (int u = 0; u < W; ++u) t[u] = cv::saturate_cast<uchar>((mid + 1.0) * light.light((u - m.workDrum.cx) / m.workDrum.r, y) - 1.0);
    }
    cv::compare(work, m.threshold, bed, m.darkBed ? cv::CMP_LT : cv::CMP_GT);
  }
  return m;
}

namespace {

// The working image into work (buffers reused across frames). The blur treats the crop as an
// image of its own (its border, not the pixels around it, as a copy of the crop would have).
void workingImageOfCrop(const cv::Mat& crop, const BedModel& m, cv::Mat& work, cv::Mat& reduced) {
  if (crop.size() != m.roi.size() || crop.type() != CV_8UC1)
    throw std::invalid_argument("crop is not the calibrated drum crop of an 8-bit gray frame");
  if (m.factor > 1) {
    cv::resize(crop, reduced, cv::Size(m.roi.width / m.factor, m.roi.height / m.factor), 0, 0, cv::INTER_AREA);
    lightBlur(reduced, work);
  } else {
    lightBlur(crop, work);
  }
}

cv::Mat cropOf(const cv::Mat& gray, const BedModel& m) {
  if (gray.cols < m.roi.x + m.roi.width || gray.rows < m.roi.y + m.roi.height)
    throw std::invalid_argument("frame smaller than the calibrated drum crop");
  return gray(m.roi);
}

}  // namespace

cv::Mat workingImage(const cv::Mat& gray, const BedModel& m) {
  cv::Mat work, reduced;
  workingImageOfCrop(cropOf(gray, m), m, work, reduced);
  return work;
}

void segmentBed(const cv::Mat& gray, const BedModel& m, BedWorkspace& ws, BitMask& bed) {
  workingImageOfCrop(cropOf(gray, m), m, ws.work, ws.reduced);
  const int rows = ws.work.rows, cols = ws.work.cols;
  if (!m.contrast) {  // nothing to tell a bed from
    bed.create(rows, cols);
    std::fill(bed.bits.begin(), bed.bits.end(), std::uint64_t{0});
    return;
  }
  const BitMask* inside = &m.insideBits;
  if (inside->rows != rows || inside->cols != cols) {  // a model not made by calibrateBed
    packMask(m.inside, ws.inside);
    inside = &ws.inside;
  }
  if (m.kernelParts.empty()) {  // no rectangle cover: OpenCV's generic morphology on bytes
    cv::compare(ws.work, m.threshold, ws.bytes, m.darkBed ? cv::CMP_LT : cv::CMP_GT);
    cv::bitwise_and(ws.bytes, m.inside, ws.bytes);
    cv::morphologyEx(ws.bytes, ws.tmp, cv::MORPH_OPEN, m.kernel);
    cv::morphologyEx(ws.tmp, ws.bytes, cv::MORPH_CLOSE, m.kernel);
    packMask(ws.bytes, bed);
  } else {
    // Threshold against the map and keep the drum's inside, a row of bytes at a time, packed.
    BitMask& raw = ws.a;
    raw.create(rows, cols);
    ws.line.resize(static_cast<std::size_t>(cols));
    uchar* b = ws.line.data();
    const bool dark = m.darkBed;
    for (int v = 0; v < rows; ++v) {
      const uchar* p = ws.work.ptr<uchar>(v);
      const uchar* t = m.threshold.ptr<uchar>(v);
      const uchar* in = m.inside.ptr<uchar>(v);
      if (dark)
        for (int u = 0; u < cols; ++u) b[u] = (p[u] < t[u] ? 255 : 0) & in[u];
      else
        for (int u = 0; u < cols; ++u) b[u] = (p[u] > t[u] ? 255 : 0) & in[u];
      packRow(b, cols, raw.row(v));
    }
    // Opening then closing by the kernel's rectangles.
    erodeByRectangles(raw, m.kernelParts, ws.b, ws.scratch);
    dilateByRectangles(ws.b, m.kernelParts, ws.a, ws.scratch);
    dilateByRectangles(ws.a, m.kernelParts, ws.b, ws.scratch);
    erodeByRectangles(ws.b, m.kernelParts, bed, ws.scratch);
  }
  for (std::size_t i = 0; i < bed.bits.size(); ++i) bed.bits[i] &= inside->bits[i];
}

void segmentBed(const cv::Mat& gray, const BedModel& m, BedWorkspace& ws, cv::Mat& bed) {
  BitMask packed;
  segmentBed(gray, m, ws, packed);
  unpackMask(packed, bed);
}

cv::Mat segmentBed(const cv::Mat& gray, const BedModel& m) {
  BedWorkspace ws;
  cv::Mat bed;
  segmentBed(gray, m, ws, bed);
  return bed;
}

cv::Mat maskToImage(const cv::Mat& workMask, const BedModel& m, cv::Size image) {
  cv::Mat out = cv::Mat::zeros(image, workMask.type());
  cv::Mat crop = out(m.roi);  // resized in place: no second image
  cv::resize(workMask, crop, m.roi.size(), 0, 0, cv::INTER_NEAREST);
  return out;
}

}  // namespace powdertwin::drum
