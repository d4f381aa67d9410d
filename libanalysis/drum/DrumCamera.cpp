// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/drum/DrumCamera.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace powdertwin::drum {

cv::Mat renderDrumFrame(const std::vector<DrumParticle>& particles, const DrumCamera& cam, long frameIndex) {
  constexpr int kShift = 4;  // sub-pixel drawing: coordinates in 1/16 px
  constexpr double kOne = 1 << kShift;
  // OpenCV's anti-aliased filled circles come out about 0.55 px wider than asked for.
  constexpr double kAaGrowth = 0.55;
  auto fx = [&](double v) { return static_cast<int>(std::lround(v * kOne)); };
  const double s = cam.pxPerMetre();

  cv::Mat img(cam.image, CV_8UC1, cv::Scalar(cam.outsideLevel));
  const cv::Point c(fx(cam.centrePx.x), fx(cam.centrePx.y));
  cv::circle(img, c, fx(cam.drumRadiusPx + cam.rimWidthPx - kAaGrowth), cv::Scalar(cam.wallLevel), cv::FILLED, cv::LINE_AA, kShift);
  // The inside: empty drum, then the powder, clipped to the inner circle.
  cv::Mat inside(cam.image, CV_8UC1, cv::Scalar(cam.emptyLevel));
  for (const auto& p : particles) {
    const double u = cam.centrePx.x + p.x * s, v = cam.centrePx.y - p.z * s, rr = p.radius * s;
    if (!(std::isfinite(u) && std::isfinite(v) && rr > 0)) continue;
    cv::circle(inside, cv::Point(fx(u), fx(v)), std::max(1, fx(rr - kAaGrowth)), cv::Scalar(cam.powderLevel), cv::FILLED,
               cv::LINE_AA, kShift);
  }
  cv::Mat disc = cv::Mat::zeros(cam.image, CV_8UC1);
  cv::circle(disc, c, fx(cam.drumRadiusPx - kAaGrowth), cv::Scalar(255), cv::FILLED, cv::LINE_AA, kShift);
  // Anti-aliased blend of inside and wall along the inner circle.
  cv::Mat a, fi, fo;
  disc.convertTo(a, CV_32F, 1.0 / 255);
  inside.convertTo(fi, CV_32F);
  img.convertTo(fo, CV_32F);
  cv::Mat f = fi.mul(a) + fo.mul(1.0 - a);

  if (cam.gradient != 0.0) {
    const double th = cam.gradientDirectionDeg * CV_PI / 180, gx = std::cos(th), gy = std::sin(th);
    for (int y = 0; y < f.rows; ++y) {
      float* row = f.ptr<float>(y);
      for (int x = 0; x < f.cols; ++x) {
        const double t = ((x - cam.centrePx.x) * gx + (y - cam.centrePx.y) * gy) / (2 * cam.drumRadiusPx);
        row[x] = static_cast<float>(row[x] * (1.0 + cam.gradient * t));
      }
    }
  }
  if (cam.blurSigmaPx > 0) cv::GaussianBlur(f, f, cv::Size(0, 0), cam.blurSigmaPx);
  if (cam.noiseSigma > 0) {
    cv::RNG rng(cam.seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(frameIndex) * 7919u + 1u);
    cv::Mat noise(f.size(), CV_32F);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, cam.noiseSigma);
    f += noise;
  }
  cv::Mat out;
  f.convertTo(out, CV_8U);
  if (!cam.colour) return out;
  cv::Mat bgr;
  cv::merge(std::vector<cv::Mat>{out * 0.92, out * 0.98, out}, bgr);
  return bgr;
}

}  // namespace powdertwin::drum
