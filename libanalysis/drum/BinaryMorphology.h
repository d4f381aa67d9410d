// SPDX-License-Identifier: Apache-2.0
#pragma once
// Binary masks packed 64 pixels to a word, and their erosion and dilation by a union of centred
// rectangles (what the elliptic cleaning kernel decomposes into). A rectangle's horizontal run
// is a few word shifts per row and its vertical run an AND (OR) of whole rows, so one pass over
// a 342 x 342 mask costs some thousand word operations instead of one per pixel and kernel row.
// The results are those of cv::erode / cv::dilate with the same kernel and their default
// border (pixels outside the mask take no part).
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace powdertwin::drum {

// Pixel (x, y) is bit x % 64 of word x / 64 of row y. Bits past the last column are kept 0, so
// whole-word counts and scans need no special last word.
struct BitMask {
  int rows = 0, cols = 0;
  int words = 0;  // words per row
  std::vector<std::uint64_t> bits;

  // Sizes the mask (contents unspecified); keeps the buffer when it is large enough.
  void create(int newRows, int newCols);
  std::uint64_t* row(int y) { return bits.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(words); }
  const std::uint64_t* row(int y) const {
    return bits.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(words);
  }
  bool at(int x, int y) const { return (row(y)[x >> 6] >> (x & 63)) & 1U; }
  // The valid bits of a row's last word.
  std::uint64_t lastWordBits() const {
    const int used = cols - 64 * (words - 1);
    return used >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << used) - 1;
  }
};

// Nonzero bytes p[0..cols) -> the bits of one row (out has (cols + 63) / 64 words).
void packRow(const unsigned char* p, int cols, std::uint64_t* out);
// Nonzero pixels of a CV_8UC1 mask -> set bits.
void packMask(const cv::Mat& mask, BitMask& out);
BitMask packMask(const cv::Mat& mask);
// Set bits -> 255, others 0 (CV_8UC1).
void unpackMask(const BitMask& mask, cv::Mat& out);
cv::Mat unpackMask(const BitMask& mask);

// Bits set in a word (portable: the build does not assume the POPCNT instruction).
inline int bitCount(std::uint64_t x) {
  x = x - ((x >> 1) & 0x5555555555555555ULL);
  x = (x & 0x3333333333333333ULL) + ((x >> 2) & 0x3333333333333333ULL);
  x = (x + (x >> 4)) & 0x0F0F0F0F0F0F0F0FULL;
  return static_cast<int>((x * 0x0101010101010101ULL) >> 56);
}

// Odd-sized rectangles, centred on the kernel's centre, whose union is the kernel: one per
// distinct row width when every row is one centred run that widens towards the middle (the
// ellipse, the cross, the rectangle). Empty when the kernel is not such a union.
std::vector<cv::Size> rectangleCover(const cv::Mat& kernel);

// dst = src eroded (dilated) by the union of the centred rectangles `parts`. dst must not be
// src; scratch holds each rectangle's horizontal pass.
void erodeByRectangles(const BitMask& src, const std::vector<cv::Size>& parts, BitMask& dst, BitMask& scratch);
void dilateByRectangles(const BitMask& src, const std::vector<cv::Size>& parts, BitMask& dst, BitMask& scratch);

}  // namespace powdertwin::drum
