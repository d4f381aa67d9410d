// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/drum/BedMoments.h"

#include <opencv2/imgproc.hpp>

namespace powdertwin::drum {
namespace {

// Sum of the positions (0..63) of the set bits: bit k of a position is set in the lanes of
// kLanes[k], so the sum is the lane counts weighted by 2^k.
long long positionSum(std::uint64_t w) {
  static constexpr std::uint64_t kLanes[6] = {0xAAAAAAAAAAAAAAAAULL, 0xCCCCCCCCCCCCCCCCULL, 0xF0F0F0F0F0F0F0F0ULL,
                                              0xFF00FF00FF00FF00ULL, 0xFFFF0000FFFF0000ULL, 0xFFFFFFFF00000000ULL};
  long long s = 0;
  for (int k = 0; k < 6; ++k) s += static_cast<long long>(bitCount(w & kLanes[k])) << k;
  return s;
}

}  // namespace

BedMoments bedMoments(const cv::Mat& workMask, const BedModel& model) {
  if (workMask.type() != CV_8UC1) {
    cv::Mat m8;
    cv::compare(workMask, 0, m8, cv::CMP_NE);
    return bedMoments(m8, model);
  }
  return bedMoments(packMask(workMask), model);
}

BedMoments bedMoments(const BitMask& workMask, const BedModel& model) {
  BedMoments b;
  // Only the zeroth and first moments are needed: integer sums over the set pixels (exact, the
  // same values cv::moments gives, without its higher orders).
  constexpr std::uint64_t kFull = ~std::uint64_t{0};
  constexpr long long kFullPositions = 63 * 64 / 2;
  long long s0 = 0, su = 0, sv = 0;
  for (int v = 0; v < workMask.rows; ++v) {
    const std::uint64_t* row = workMask.row(v);
    long long n = 0, u1 = 0;
    for (int i = 0; i < workMask.words; ++i) {
      const std::uint64_t w = row[i];
      if (w == 0) continue;
      const long long base = 64LL * i;
      if (w == kFull) {
        n += 64;
        u1 += 64 * base + kFullPositions;
      } else {
        const long long c = bitCount(w);
        n += c;
        u1 += c * base + positionSum(w);
      }
    }
    s0 += n;
    su += u1;
    sv += n * v;
  }
  struct { double m00, m10, m01; } mo{static_cast<double>(s0), static_cast<double>(su), static_cast<double>(sv)};
  b.pixels = static_cast<long>(s0);
  if (b.pixels == 0) return b;
  const double k = model.factor;
  b.areaPx = mo.m00 * k * k;
  b.fillFraction = model.insidePixels > 0 ? mo.m00 / static_cast<double>(model.insidePixels) : 0.0;
  b.centroidPx = model.toImage(mo.m10 / mo.m00, mo.m01 / mo.m00);
  b.centroidR = {(b.centroidPx.x - model.drum.cx) / model.drum.r, (b.centroidPx.y - model.drum.cy) / model.drum.r};
  return b;
}

}  // namespace powdertwin::drum
