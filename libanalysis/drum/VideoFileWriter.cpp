// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/drum/VideoFileWriter.h"

#include <unistd.h>

#include <opencv2/imgproc.hpp>
#include <system_error>

#include "libanalysis/common/InputError.h"

namespace powdertwin::drum {

namespace fs = std::filesystem;

VideoFileWriter::VideoFileWriter(const fs::path& target, double fps, cv::Size size, bool colour)
    : target_(target), size_(size), colour_(colour) {
  const std::string ext = target.extension().string();
  int fourcc = 0;
  if (ext == ".mp4" || ext == ".mkv") fourcc = cv::VideoWriter::fourcc('a', 'v', 'c', '1');
  else if (ext == ".avi") fourcc = cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  else throw InputError(target.string(), "a video must end in .mp4, .mkv (H.264) or .avi (Motion-JPEG)");
  if (!(fps > 0.0)) throw InputError(target.string(), "the frame rate must be positive");
  // The temporary keeps the extension, from which FFmpeg picks the container.
  temporary_ = target;
  temporary_.replace_filename("." + target.stem().string() + ".part" + std::to_string(::getpid()) + ext);
  writer_.open(temporary_.string(), cv::CAP_FFMPEG, fourcc, fps, size, colour);
  if (!writer_.isOpened())
    throw InputError(target.string(), "cannot write the video (is the folder writable and FFmpeg's H.264 encoder installed?)");
}

VideoFileWriter::~VideoFileWriter() {
  if (finished_) return;
  writer_.release();
  std::error_code ec;
  fs::remove(temporary_, ec);
}

void VideoFileWriter::write(const cv::Mat& frame) {
  if (frame.size() != size_)
    throw std::invalid_argument("video frame of " + std::to_string(frame.cols) + "x" + std::to_string(frame.rows) +
                                " px, the file is " + std::to_string(size_.width) + "x" + std::to_string(size_.height));
  if (colour_ && frame.channels() == 1) {
    cv::Mat bgr;
    cv::cvtColor(frame, bgr, cv::COLOR_GRAY2BGR);
    writer_.write(bgr);
  } else if (!colour_ && frame.channels() == 3) {
    cv::Mat gray;
    cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
    writer_.write(gray);
  } else {
    writer_.write(frame);
  }
  ++frames_;
}

void VideoFileWriter::finish() {
  writer_.release();
  fs::rename(temporary_, target_);
  finished_ = true;
}

}  // namespace powdertwin::drum
