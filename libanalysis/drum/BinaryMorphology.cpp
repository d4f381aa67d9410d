// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/drum/BinaryMorphology.h"

#include <algorithm>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace powdertwin::drum {

void BitMask::create(int newRows, int newCols) {
  if (newRows < 0 || newCols < 0) throw std::invalid_argument("BitMask: negative size");
  rows = newRows;
  cols = newCols;
  words = (newCols + 63) / 64;
  bits.resize(static_cast<std::size_t>(rows) * static_cast<std::size_t>(words));
}

void packRow(const unsigned char* p, int cols, std::uint64_t* out) {
  int x = 0;
#if defined(__SSE2__)
  // 16 bytes -> 16 bits per compare: the sign bits of (p == 0), inverted.
  const __m128i zero = _mm_setzero_si128();
  for (; x + 64 <= cols; x += 64) {
    std::uint64_t bitsOf = 0;
    for (int k = 0; k < 4; ++k) {
      const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + x + 16 * k));
      const unsigned isZero = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(v, zero)));
      bitsOf |= static_cast<std::uint64_t>(~isZero & 0xFFFFU) << (16 * k);
    }
    out[x >> 6] = bitsOf;
  }
#endif
  for (; x < cols; x += 64) {
    std::uint64_t bitsOf = 0;
    const int n = std::min(64, cols - x);
    for (int k = 0; k < n; ++k) bitsOf |= static_cast<std::uint64_t>(p[x + k] != 0) << k;
    out[x >> 6] = bitsOf;
  }
}

void packMask(const cv::Mat& mask, BitMask& out) {
  if (mask.type() != CV_8UC1) throw std::invalid_argument("packMask: expected a CV_8UC1 mask");
  out.create(mask.rows, mask.cols);
  for (int y = 0; y < mask.rows; ++y) packRow(mask.ptr<uchar>(y), mask.cols, out.row(y));
}

BitMask packMask(const cv::Mat& mask) {
  BitMask m;
  packMask(mask, m);
  return m;
}

void unpackMask(const BitMask& mask, cv::Mat& out) {
  out.create(mask.rows, mask.cols, CV_8U);
  for (int y = 0; y < mask.rows; ++y) {
    const std::uint64_t* w = mask.row(y);
    uchar* p = out.ptr<uchar>(y);
    for (int x = 0; x < mask.cols; ++x) p[x] = ((w[x >> 6] >> (x & 63)) & 1U) ? 255 : 0;
  }
}

cv::Mat unpackMask(const BitMask& mask) {
  cv::Mat m;
  unpackMask(mask, m);
  return m;
}

std::vector<cv::Size> rectangleCover(const cv::Mat& kernel) {
  std::vector<cv::Size> out;
  if (kernel.type() != CV_8UC1 || kernel.rows % 2 == 0 || kernel.cols % 2 == 0) return out;
  std::vector<int> width(static_cast<std::size_t>(kernel.rows), 0);
  for (int y = 0; y < kernel.rows; ++y) {
    const uchar* k = kernel.ptr<uchar>(y);
    int w = 0;
    for (int x = 0; x < kernel.cols; ++x) w += k[x] != 0;
    const int x0 = (kernel.cols - w) / 2;
    for (int x = 0; x < kernel.cols; ++x)
      if ((k[x] != 0) != (x >= x0 && x < x0 + w)) return out;  // not one centred run
    width[static_cast<std::size_t>(y)] = w;
  }
  std::vector<int> widths(width);
  std::sort(widths.begin(), widths.end());
  widths.erase(std::unique(widths.begin(), widths.end()), widths.end());
  cv::Mat painted = cv::Mat::zeros(kernel.size(), CV_8U);
  for (const int w : widths) {
    if (w == 0) continue;
    int h = 0;
    for (const int wy : width) h += wy >= w;
    if (h % 2 == 0 || w % 2 == 0) return {};
    out.emplace_back(w, h);
    painted(cv::Rect((kernel.cols - w) / 2, (kernel.rows - h) / 2, w, h)).setTo(cv::Scalar(255));
  }
  cv::Mat ones;
  cv::compare(kernel, 0, ones, cv::CMP_NE);
  if (out.empty() || cv::countNonZero(painted != ones) != 0) return {};  // the union is not the kernel
  return out;
}

namespace {

struct And {
  static constexpr std::uint64_t kNeutral = ~std::uint64_t{0};
  static std::uint64_t apply(std::uint64_t a, std::uint64_t b) { return a & b; }
};
struct Or {
  static constexpr std::uint64_t kNeutral = 0;
  static std::uint64_t apply(std::uint64_t a, std::uint64_t b) { return a | b; }
};

// out[i] = op(out[i], in[i]) over n words.
template <class Op>
void combine(std::uint64_t* out, const std::uint64_t* in, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) out[i] = Op::apply(out[i], in[i]);
}

// One word of a row combined with its pixels shifted by 1..half (< 64) left and right, given
// the words before and after it.
template <class Op>
std::uint64_t shiftedWord(std::uint64_t before, std::uint64_t w, std::uint64_t after, int half) {
  std::uint64_t acc = w;
  for (int k = 1; k <= half; ++k)
    acc = Op::apply(acc, Op::apply((w >> k) | (after << (64 - k)), (w << k) | (before >> (64 - k))));
  return acc;
}

// Each row of src combined with itself shifted by 1..half pixels left and right, into dst.
// Pixels past either end of a row are neutral. For half < 64 the rows are treated as one long
// word array (each shift a loop over all words, which vectorises) and the words at the ends of
// the rows, which saw their neighbouring rows, are redone; wider kernels go row by row between
// guard words.
template <class Op>
void horizontalPass(const BitMask& src, int half, BitMask& dst, std::vector<std::uint64_t>& line) {
  dst.create(src.rows, src.cols);
  const int W = src.words;
  const std::size_t n = src.bits.size();
  const std::uint64_t last = src.lastWordBits(), pad = Op::kNeutral & ~last;
  if (half < 64) {
    // line = [neutral, src with neutral padding bits, neutral]
    line.resize(n + 2);
    line[0] = line[n + 1] = Op::kNeutral;
    std::copy(src.bits.begin(), src.bits.end(), line.begin() + 1);
    for (int y = 0; y < src.rows; ++y) line[static_cast<std::size_t>(y) * W + W] |= pad;
    const std::uint64_t* t = line.data() + 1;
    std::uint64_t* d = dst.bits.data();
    std::copy(t, t + n, d);
    for (int k = 1; k <= half; ++k)
      for (std::size_t j = 0; j < n; ++j)
        d[j] = Op::apply(d[j], Op::apply((t[j] >> k) | (t[j + 1] << (64 - k)), (t[j] << k) | (t[j - 1] >> (64 - k))));
    for (int y = 0; y < src.rows; ++y) {
      const std::size_t first = static_cast<std::size_t>(y) * W, end = first + W - 1;
      const std::uint64_t next = W > 1 ? t[first + 1] : Op::kNeutral;
      d[first] = shiftedWord<Op>(Op::kNeutral, t[first], next, half);
      if (W > 1) d[end] = shiftedWord<Op>(t[end - 1], t[end], Op::kNeutral, half);
      d[end] &= last;
    }
    return;
  }
  const int guard = half / 64 + 1;
  line.assign(static_cast<std::size_t>(W + 2 * guard), Op::kNeutral);
  std::uint64_t* const buf = line.data() + guard;
  for (int y = 0; y < src.rows; ++y) {
    const std::uint64_t* s = src.row(y);
    std::copy(s, s + W, buf);
    buf[W - 1] = (s[W - 1] & last) | pad;
    std::uint64_t* d = dst.row(y);
    for (int i = 0; i < W; ++i) {
      std::uint64_t acc = buf[i];
      for (int k = 1; k <= half; ++k) {
        const int q = k >> 6, r = k & 63;
        // Pixel x + k brought to x, and pixel x - k brought to x.
        const std::uint64_t right = r == 0 ? buf[i + q] : (buf[i + q] >> r) | (buf[i + q + 1] << (64 - r));
        const std::uint64_t left = r == 0 ? buf[i - q] : (buf[i - q] << r) | (buf[i - q - 1] >> (64 - r));
        acc = Op::apply(acc, Op::apply(right, left));
      }
      d[i] = acc;
    }
    d[W - 1] &= last;
  }
}

// out = in combined with itself shifted by 1..half rows up and down (rows outside take no
// part): a row shift is a shift by whole rows of the word array.
template <class Op>
void verticalPass(const std::uint64_t* in, int rows, int words, int half, std::uint64_t* out) {
  const std::size_t n = static_cast<std::size_t>(rows) * static_cast<std::size_t>(words);
  std::copy(in, in + n, out);
  for (int k = 1; k <= half && k < rows; ++k) {
    const std::size_t off = static_cast<std::size_t>(k) * static_cast<std::size_t>(words);
    combine<Op>(out, in + off, n - off);  // row y with row y + k
    combine<Op>(out + off, in, n - off);  // row y with row y - k
  }
}

template <class Op>
void byRectangles(const BitMask& src, const std::vector<cv::Size>& parts, BitMask& dst, BitMask& scratch) {
  if (&src == &dst || &scratch == &src || &scratch == &dst)
    throw std::invalid_argument("morphology on packed masks: src, dst and scratch must differ");
  dst.create(src.rows, src.cols);
  if (src.rows == 0 || src.words == 0) return;
  if (parts.empty()) {
    dst.bits = src.bits;
    return;
  }
  thread_local std::vector<std::uint64_t> line, part;
  const std::size_t n = src.bits.size();
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const int halfW = parts[p].width / 2, halfH = parts[p].height / 2;
    const std::uint64_t* along = src.bits.data();
    if (halfW > 0) {
      horizontalPass<Op>(src, halfW, scratch, line);
      along = scratch.bits.data();
    }
    if (p == 0) {
      verticalPass<Op>(along, src.rows, src.words, halfH, dst.bits.data());
    } else {
      part.resize(n);
      verticalPass<Op>(along, src.rows, src.words, halfH, part.data());
      combine<Op>(dst.bits.data(), part.data(), n);
    }
  }
}

}  // namespace

void erodeByRectangles(const BitMask& src, const std::vector<cv::Size>& parts, BitMask& dst, BitMask& scratch) {
  byRectangles<And>(src, parts, dst, scratch);
}

void dilateByRectangles(const BitMask& src, const std::vector<cv::Size>& parts, BitMask& dst, BitMask& scratch) {
  byRectangles<Or>(src, parts, dst, scratch);
}

}  // namespace powdertwin::drum
