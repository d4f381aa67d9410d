// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/drum/FrameSource.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <system_error>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "libanalysis/common/InputError.h"

namespace powdertwin::drum {
namespace fs = std::filesystem;

namespace {

bool hasImageExtension(const fs::path& p) {
  static const std::array<const char*, 10> kExt = {".bmp", ".png", ".jpg", ".jpeg", ".tif",
                                                   ".tiff", ".pgm", ".ppm", ".pnm", ".webp"};
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return std::find(kExt.begin(), kExt.end(), ext) != kExt.end();
}

cv::Mat readImage(const fs::path& p) {
  std::error_code ec;
  if (fs::file_size(p, ec) == 0 && !ec) throw InputError(p.string(), "empty file (0 bytes), expected an image");
  cv::Mat img = cv::imread(p.string(), cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
  if (img.empty()) throw InputError(p.string(), "not a decodable image (bmp, png, jpg, tiff expected)");
  return img;
}

// Consecutive unreadable frames after which a video is taken as ended.
constexpr int kMaxConsecutiveFailures = 8;

}  // namespace

cv::Mat toGray8(const cv::Mat& image) {
  if (image.empty()) return {};
  cv::Mat gray;
  if (image.channels() == 3) {
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
  } else if (image.channels() == 1) {
    gray = image;
  } else {
    throw std::invalid_argument("image with " + std::to_string(image.channels()) + " channels");
  }
  if (gray.depth() == CV_8U) return gray;
  cv::Mat f;
  gray.convertTo(f, CV_32F);
  // Percentile stretch from a subsample: robust to a few hot or dead pixels.
  std::vector<float> sample;
  const int step = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(f.total()) / 20000.0)));
  for (int y = 0; y < f.rows; y += step) {
    const float* row = f.ptr<float>(y);
    for (int x = 0; x < f.cols; x += step)
      if (std::isfinite(row[x])) sample.push_back(row[x]);
  }
  if (sample.empty()) throw std::invalid_argument("image has no finite pixel value");
  std::sort(sample.begin(), sample.end());
  const float lo = sample[static_cast<std::size_t>(0.001 * static_cast<double>(sample.size() - 1))];
  const float hi = sample[static_cast<std::size_t>(0.999 * static_cast<double>(sample.size() - 1))];
  const double scale = hi > lo ? 255.0 / (hi - lo) : 1.0;
  cv::Mat out;
  f.convertTo(out, CV_8U, scale, -lo * scale);
  return out;
}

void grayRegion(const cv::Mat& frame, cv::Rect roi, cv::Mat& gray) {
  if ((roi & cv::Rect(0, 0, frame.cols, frame.rows)) != roi) throw std::invalid_argument("grayRegion: region outside the frame");
  if (frame.type() == CV_8UC3) {
    if (gray.u && gray.u->refcount > 1) gray.release();
    gray.create(roi.size(), CV_8U);
    // Per pixel, so the region of the whole conversion. In bands of under 1.5 * 2^16 pixels,
    // which OpenCV converts on the calling thread: for a crop its thread pool's wake-ups cost
    // more than they save while the decoder keeps the other core busy.
    const int band = std::max(1, 90000 / std::max(1, roi.width));
    for (int y = 0; y < roi.height; y += band) {
      const int h = std::min(band, roi.height - y);
      cv::Mat out = gray.rowRange(y, y + h);
      cv::cvtColor(frame(cv::Rect(roi.x, roi.y + y, roi.width, h)), out, cv::COLOR_BGR2GRAY);
    }
  } else {
    gray = toGray8(frame)(roi);
  }
}

FrameSource::FrameSource(const std::string& path) : path_(path) {
  const bool isGlob = path.find_first_of("*?") != std::string::npos;
  std::error_code ec;
  if (isGlob || fs::is_directory(path, ec)) {
    kind_ = SourceKind::ImageSequence;
    std::vector<cv::String> names;
    if (isGlob) {
      cv::glob(path, names, false);
    } else {
      for (const auto& entry : fs::directory_iterator(path))
        if (entry.is_regular_file() && hasImageExtension(entry.path())) names.push_back(entry.path().string());
    }
    for (const auto& n : names)
      if (hasImageExtension(n)) images_.emplace_back(n);
    std::sort(images_.begin(), images_.end());
    if (images_.empty()) throw InputError(path, "no image files (bmp, png, jpg, tiff) in this sequence");
    declared_ = static_cast<long>(images_.size());
    return;
  }
  if (!fs::exists(path, ec)) throw InputError(path, "no such file");
  if (fs::is_regular_file(path, ec) && fs::file_size(path, ec) == 0)
    throw InputError(path, "empty file (0 bytes), expected a video or an image");
  if (hasImageExtension(path)) {
    kind_ = SourceKind::Image;
    images_.emplace_back(path);
    declared_ = 1;
    return;
  }
  capture_.open(path, cv::CAP_FFMPEG);
  if (capture_.isOpened()) {
    kind_ = SourceKind::Video;
    fps_ = capture_.get(cv::CAP_PROP_FPS);
    if (!(fps_ > 0.0 && fps_ < 1e5)) fps_ = 0.0;
    const double n = capture_.get(cv::CAP_PROP_FRAME_COUNT);
    declared_ = n >= 1.0 && n < 1e9 ? static_cast<long>(n) : -1;
    return;
  }
  // Not a container FFmpeg knows: an image with an unusual extension, or not media at all.
  cv::Mat probe = cv::imread(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
  if (probe.empty())
    throw InputError(path, "neither a video (mp4, avi, mov, ...) nor an image (bmp, png, jpg, tiff) that can be decoded");
  kind_ = SourceKind::Image;
  images_.emplace_back(path);
  declared_ = 1;
}

bool FrameSource::nextDecoded(cv::Mat& frame) {
  if (ended_) return false;
  if (kind_ != SourceKind::Video) {
    if (nextImage_ >= images_.size()) {
      ended_ = true;
      return false;
    }
    const fs::path& p = images_[nextImage_++];
    cv::Mat img = readImage(p);
    if (decoded_ == 0) firstImage_ = img.size();
    if (img.size() != firstImage_)
      throw InputError(p.string(), "image size " + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                                       " differs from the sequence's first image");
    frame = img;
    ++decoded_;
    return true;
  }
  int failures = 0;
  while (failures < kMaxConsecutiveFailures) {
    // Decode into frame's own buffer unless the caller still shares it elsewhere.
    if (frame.u && frame.u->refcount > 1) frame.release();
    if (capture_.read(frame) && !frame.empty()) {
      failed_ += failures;  // unreadable frames followed by a good one were skipped
      ++decoded_;
      return true;
    }
    ++failures;
    // Past the declared end a failed read simply means the end.
    if (declared_ >= 0 && decoded_ + failed_ + failures >= declared_) break;
  }
  ended_ = true;
  return false;
}

bool FrameSource::next(cv::Mat& gray) {
  if (!nextDecoded(frame_)) return false;
  if (kind_ != SourceKind::Video) {
    gray = toGray8(frame_);
    return true;
  }
  // Convert into gray's own buffer unless the caller still shares it elsewhere.
  if (gray.u && gray.u->refcount > 1) gray.release();
  if (frame_.type() == CV_8UC3)
    cv::cvtColor(frame_, gray, cv::COLOR_BGR2GRAY);
  else
    gray = toGray8(frame_).clone();  // clone: never alias the decoder's buffer
  return true;
}

long FrameSource::skippedFrames() const {
  const long missing = declared_ >= 0 ? declared_ - decoded_ : 0;
  return std::max(failed_, missing);
}

FrameSequence readFrames(const std::string& path) {
  FrameSource source(path);
  FrameSequence seq;
  cv::Mat g;
  while (source.next(g)) seq.frames.push_back(g.clone());
  if (seq.frames.empty()) throw InputError(path, "no frame could be decoded");
  seq.fps = source.fps();
  seq.skippedFrames = source.skippedFrames();
  return seq;
}

}  // namespace powdertwin::drum
