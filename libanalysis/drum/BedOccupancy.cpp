// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/drum/BedOccupancy.h"

#include <algorithm>
#include <stdexcept>

namespace powdertwin::drum {

void BedOccupancy::add(const BitMask& bed) {
  if (frames_ == 0) {
    rows_ = bed.rows;
    cols_ = bed.cols;
    words_ = bed.words;
    planes_.clear();
  } else if (bed.rows != rows_ || bed.cols != cols_) {
    throw std::invalid_argument("BedOccupancy: mask size differs from the first mask's");
  }
  ++frames_;
  const std::size_t n = bed.bits.size();
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t carry = bed.bits[i];
    for (std::size_t k = 0; carry != 0; ++k) {
      if (k == planes_.size()) planes_.emplace_back(n, 0);  // a count reaches 2^k
      std::uint64_t& plane = planes_[k][i];
      const std::uint64_t old = plane;
      plane = old ^ carry;
      carry &= old;
    }
  }
}

cv::Mat BedOccupancy::counts() const {
  if (frames_ == 0) return {};
  cv::Mat out = cv::Mat::zeros(rows_, cols_, CV_32S);
  for (std::size_t k = 0; k < planes_.size(); ++k) {
    const std::int32_t weight = static_cast<std::int32_t>(1) << k;
    for (int y = 0; y < rows_; ++y) {
      const std::uint64_t* w = planes_[k].data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(words_);
      std::int32_t* c = out.ptr<std::int32_t>(y);
      for (int x = 0; x < cols_; ++x)
        if ((w[x >> 6] >> (x & 63)) & 1U) c[x] += weight;
    }
  }
  return out;
}

void BedOccupancy::scaledCounts(float scale, cv::Mat& out) const {
  if (frames_ == 0) {
    out.release();
    return;
  }
  out.create(rows_, cols_, CV_32F);
  std::vector<std::int32_t> row(static_cast<std::size_t>(cols_));
  for (int y = 0; y < rows_; ++y) {
    std::fill(row.begin(), row.end(), 0);
    for (std::size_t k = 0; k < planes_.size(); ++k) {
      const std::int32_t weight = static_cast<std::int32_t>(1) << k;
      const std::uint64_t* w = planes_[k].data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(words_);
      for (int x = 0; x < cols_; ++x)  // without a branch: the bits are as good as random
        row[static_cast<std::size_t>(x)] += static_cast<std::int32_t>((w[x >> 6] >> (x & 63)) & 1U) * weight;
    }
    float* o = out.ptr<float>(y);
    for (int x = 0; x < cols_; ++x) o[x] = static_cast<float>(row[static_cast<std::size_t>(x)]) * scale;
  }
}

void BedOccupancy::atLeast(long minimum, BitMask& out) const {
  if (frames_ == 0) {
    out = BitMask{};
    return;
  }
  const cv::Mat c = counts();
  cv::Mat set;
  cv::compare(c, static_cast<double>(minimum), set, cv::CMP_GE);
  packMask(set, out);
}

}  // namespace powdertwin::drum
