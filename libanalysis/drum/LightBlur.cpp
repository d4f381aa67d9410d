// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/drum/LightBlur.h"

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace powdertwin::drum {
namespace {

constexpr std::uint32_t kSide = 61, kCentre = 134;  // of 256: 2 * kSide + kCentre = 256

// One row smoothed along x, in units of 1/256 (at most 255 * 256: fits 16 bits).
// Compiled for AVX2 too and chosen at load time: the build targets plain x86-64.
__attribute__((target_clones("avx2", "default"))) void alongRow(const std::uint8_t* p, int w, std::uint16_t* out) {
  if (w == 1) {
    out[0] = static_cast<std::uint16_t>(256 * p[0]);
    return;
  }
  out[0] = static_cast<std::uint16_t>(2 * kSide * p[1] + kCentre * p[0]);
  for (int x = 1; x < w - 1; ++x) out[x] = static_cast<std::uint16_t>(kSide * (p[x - 1] + p[x + 1]) + kCentre * p[x]);
  out[w - 1] = static_cast<std::uint16_t>(2 * kSide * p[w - 2] + kCentre * p[w - 1]);
}

}  // namespace

__attribute__((target_clones("avx2", "default"))) void lightBlur(const cv::Mat& src, cv::Mat& dst) {
  if (src.type() != CV_8UC1 || src.empty()) throw std::invalid_argument("lightBlur: expected a non-empty CV_8UC1 image");
  if (dst.data == src.data) throw std::invalid_argument("lightBlur: dst must not share src's pixels");
  const int w = src.cols, h = src.rows;
  dst.create(src.size(), CV_8U);
  thread_local std::vector<std::uint16_t> rows;
  rows.resize(3 * static_cast<std::size_t>(w));
  // Rows y - 1, y, y + 1 smoothed along x, kept in a ring of three.
  auto slot = [&](int y) { return rows.data() + static_cast<std::size_t>(((y % 3) + 3) % 3) * static_cast<std::size_t>(w); };
  auto reflect = [h](int y) { return h == 1 ? 0 : y < 0 ? -y : y >= h ? 2 * h - 2 - y : y; };
  alongRow(src.ptr<std::uint8_t>(reflect(-1)), w, slot(-1));
  alongRow(src.ptr<std::uint8_t>(0), w, slot(0));
  for (int y = 0; y < h; ++y) {
    alongRow(src.ptr<std::uint8_t>(reflect(y + 1)), w, slot(y + 1));
    const std::uint16_t *up = slot(y - 1), *mid = slot(y), *down = slot(y + 1);
    std::uint8_t* d = dst.ptr<std::uint8_t>(y);
    // Down the column: (61 (u + d) + 134 m + 2^15) >> 16, rounded half up once, in 16-bit lanes
    // (twice as many per instruction): with u = 256 uh + ul etc., the sum is 256 A + B + 2^15,
    // A = 61 (uh + dh) + 134 mh and B = 61 (ul + dl) + 134 ml, both at most 65280, and the
    // result is (A + (B >> 8) + 128) >> 8, whose sum stays below 65409.
    for (int x = 0; x < w; ++x) {
      const std::uint16_t a = static_cast<std::uint16_t>(kSide * ((up[x] >> 8) + (down[x] >> 8)) + kCentre * (mid[x] >> 8));
      const std::uint16_t b =
          static_cast<std::uint16_t>(kSide * ((up[x] & 255U) + (down[x] & 255U)) + kCentre * (mid[x] & 255U));
      d[x] = static_cast<std::uint8_t>(static_cast<std::uint16_t>(a + (b >> 8) + 128U) >> 8);
    }
  }
}

}  // namespace powdertwin::drum
