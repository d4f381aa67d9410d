// SPDX-License-Identifier: Apache-2.0
#pragma once
// Writes frames to a video file as the lab's cameras do (H.264 in .mp4, Motion-JPEG in .avi),
// atomically: frames go to a temporary file beside the target, which replaces the target only
// when finish() is called, so an interrupted run never leaves half a video.
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace powdertwin::drum {

class VideoFileWriter {
 public:
  // Throws InputError (naming the file) when the container is not one of .mp4, .avi, .mkv or
  // when the codec cannot be opened.
  VideoFileWriter(const std::filesystem::path& target, double fps, cv::Size size, bool colour);
  ~VideoFileWriter();  // removes the temporary file unless finished
  VideoFileWriter(const VideoFileWriter&) = delete;
  VideoFileWriter& operator=(const VideoFileWriter&) = delete;

  // A frame of the writer's size (gray or BGR; converted to what the file holds).
  void write(const cv::Mat& frame);
  // Closes the file and moves it over the target.
  void finish();
  long frames() const { return frames_; }
  const std::filesystem::path& target() const { return target_; }

 private:
  std::filesystem::path target_, temporary_;
  cv::VideoWriter writer_;
  cv::Size size_;
  bool colour_ = false, finished_ = false;
  long frames_ = 0;
};

}  // namespace powdertwin::drum
