#include "libanalysis/drum/BedMoments.h"

#include <opencv2/imgproc.hpp>

namespace powdertwin::drum {

BedMoments bedMoments(const cv::Mat& workMask, const BedModel& model) {
  BedMoments b;
  const cv::Moments mo = cv::moments(workMask, true);
  b.pixels = static_cast<long>(std::lround(mo.m00));
  if (b.pixels == 0) return b;
  const double k = model.factor;
  b.areaPx = mo.m00 * k * k;
  b.fillFraction = model.insidePixels > 0 ? mo.m00 / static_cast<double>(model.insidePixels) : 0.0;
  b.centroidPx = model.toImage(mo.m10 / mo.m00, mo.m01 / mo.m00);
  b.centroidR = {(b.centroidPx.x - model.drum.cx) / model.drum.r, (b.centroidPx.y - model.drum.cy) / model.drum.r};
  return b;
}

}  // namespace powdertwin::drum
