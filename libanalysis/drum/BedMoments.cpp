#include "libanalysis/drum/BedMoments.h"

#include <opencv2/imgproc.hpp>

namespace powdertwin::drum {

BedMoments bedMoments(const cv::Mat& workMask, const BedModel& model) {
  BedMoments b;
  // Only the zeroth and first moments are needed: integer sums over the nonzero pixels (exact,
  // the same values cv::moments gives, without its higher orders).
  if (workMask.type() != CV_8UC1) {
    cv::Mat m8;
    cv::compare(workMask, 0, m8, cv::CMP_NE);
    return bedMoments(m8, model);
  }
  long long s0 = 0, su = 0, sv = 0;
  for (int v = 0; v < workMask.rows; ++v) {
    const uchar* row = workMask.ptr<uchar>(v);
    // Branch-free, so the compiler vectorises it.
    long long n = 0, u1 = 0;
    for (int u = 0; u < workMask.cols; ++u) {
      const long long on = row[u] != 0;
      n += on;
      u1 += on * u;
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
