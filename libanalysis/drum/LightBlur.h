// SPDX-License-Identifier: Apache-2.0
#pragma once
// The light blur of the working image against sensor noise: a 3 x 3 Gaussian of sigma 0.8
// pixels on 8-bit gray, with exactly the values of cv::GaussianBlur(src, dst, {3, 3}, 0.8)
// (its bit-exact fixed-point weights 61/256, 134/256, 61/256 per direction, rounded once at the
// end; border reflected, 101). It runs on the calling thread: on ~0.1 Mpixel frames OpenCV's
// thread pool costs more in wake-ups than it gains, with the decoder busy on the other core.
#include <opencv2/core.hpp>

namespace powdertwin::drum {

// src: CV_8UC1 (a view is treated as an image of its own); dst is reused when it has the size.
void lightBlur(const cv::Mat& src, cv::Mat& dst);

}  // namespace powdertwin::drum
