// SPDX-License-Identifier: Apache-2.0
#pragma once
// Where drum frames come from: a video file (whatever OpenCV's FFmpeg backend decodes), an
// image sequence (a folder of images or a glob such as "run/frame_*.png"), or one image
// (bmp, png, jpg, tiff; 8 or 16 bit; gray or colour; e.g. an instrument-averaged image).
// Every frame is handed out as 8-bit gray, the one form the analysis works on.
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace powdertwin::drum {

enum class SourceKind { Video, ImageSequence, Image };

// 8-bit gray from any depth/channel count. 16-bit (and float) images are stretched from their
// 0.1 / 99.9 % percentiles to 0..255 so that dim 12-bit sensors stored in 16 bit stay usable.
cv::Mat toGray8(const cv::Mat& image);

// The region roi of toGray8(frame), into gray. An 8-bit BGR frame (what videos decode to) has
// only that region converted; other frames are converted whole first (the 16-bit stretch
// depends on the whole image) and gray is then a view of the region.
void grayRegion(const cv::Mat& frame, cv::Rect roi, cv::Mat& gray);

class FrameSource {
 public:
  // Throws InputError when the path does not exist, is empty, or is neither video nor image.
  explicit FrameSource(const std::string& path);

  // Next decoded frame (8-bit gray) into gray; false at the end. A frame the decoder cannot
  // read is skipped and counted; after too many in a row the stream is taken as ended.
  // gray's buffer is reused when no other cv::Mat shares it.
  bool next(cv::Mat& gray);
  // The same frame before the gray conversion (8-bit BGR from videos, images as read), for
  // callers that convert only the part they need (grayRegion). frame's buffer is reused when
  // no other cv::Mat shares it.
  bool nextDecoded(cv::Mat& frame);

  SourceKind kind() const { return kind_; }
  const std::string& path() const { return path_; }
  // Frames per second the container declares (0 when unknown, e.g. for images).
  double fps() const { return fps_; }
  // Frame count the container declares (-1 when unknown).
  long declaredFrames() const { return declared_; }
  long decodedFrames() const { return decoded_; }
  // Frames that could not be decoded: failed reads plus frames the container declares but the
  // stream ended before (a truncated file). Final once next() has returned false.
  long skippedFrames() const;

 private:
  std::string path_;
  SourceKind kind_ = SourceKind::Image;
  cv::VideoCapture capture_;
  cv::Mat frame_;  // decoder output, reused from frame to frame
  cv::Size firstImage_;  // size of a sequence's first image
  std::vector<std::filesystem::path> images_;
  std::size_t nextImage_ = 0;
  double fps_ = 0.0;
  long declared_ = -1;
  long decoded_ = 0;
  long failed_ = 0;
  bool ended_ = false;
};

// Reads the whole source (convenience for small inputs and tests).
struct FrameSequence {
  std::vector<cv::Mat> frames;
  double fps = 0.0;
  long skippedFrames = 0;
};
FrameSequence readFrames(const std::string& path);

}  // namespace powdertwin::drum
