// SPDX-License-Identifier: Apache-2.0
#include "gui/app/DrumRecording.h"

#include <QObject>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "gui/app/BackgroundTask.h"
#include "gui/app/Quantity.h"
#include "libanalysis/drum/FrameSource.h"

namespace powdertwin::gui {
namespace {

// Frames kept for the scrubber; a longer video is analysed whole but scrubbed over its start.
constexpr std::size_t kMaxFrameBytes = std::size_t(1) << 30;

QStringList pictureSuffixes() { return {"png", "bmp", "jpg", "jpeg", "tif", "tiff"}; }

QStringList drumSuffixes() { return QStringList{"mp4", "avi", "mov", "mkv", "m4v", "wmv"} + pictureSuffixes(); }

// A picture that so far shows only the drum circle the analysis found.
DrumPicture drumCirclePicture(const drum::DrumAnalysis& a) {
  DrumPicture picture;
  picture.overlay.hasDrum = true;
  picture.overlay.drumCentre = QPointF(a.drum.cx, a.drum.cy);
  picture.overlay.drumRadius = a.drum.r;
  return picture;
}

}  // namespace

bool isDrumRecordingFile(const QFileInfo& file) { return drumSuffixes().contains(file.suffix().toLower()); }

bool isDrumPicture(const QFileInfo& file) { return pictureSuffixes().contains(file.suffix().toLower()); }

QString drumRecordingFilter() {
  QStringList globs;
  for (const QString& s : drumSuffixes()) globs << "*." + s;
  return QObject::tr("Drum videos and images (%1)").arg(globs.join(' '));
}

cv::Mat DrumRecording::bedMask(int frame) const {
  const cv::Mat& gray = frames.at(static_cast<std::size_t>(frame));
  return drum::maskToImage(drum::segmentBed(gray, model), model, gray.size());
}

std::shared_ptr<DrumRecording> loadDrumRecording(const QString& path, const drum::DrumAnalysisOptions& options,
                                                 TaskContext& context, double from, double span) {
  auto recording = std::make_shared<DrumRecording>();
  recording->path = path;
  recording->options = options;
  drum::DrumAnalysisOptions run = options;
  const QString name = QFileInfo(path).fileName();
  run.progress = [&context, from, span, name](long done, long total) {
    context.reportProgress(total > 0 ? from + 0.8 * span * double(done) / double(total) : -1.0,
                           QObject::tr("Analysing %1: frame %2").arg(name).arg(done));
    return !context.cancelRequested();
  };
  recording->analysis = drum::analyzeDrum(path.toStdString(), run);
  if (recording->analysis.cancelled) throw TaskCancelled{};
  // The same model the analysis built from the same reference frame, for drawing each frame.
  recording->model = drum::calibrateBed(recording->analysis.referenceFrame, recording->analysis.drum, options.bed);
  drum::FrameSource source(path.toStdString());
  cv::Mat gray;
  std::size_t bytes = 0;
  const double total = double(std::max<long>(1, recording->analysis.frames));
  while (bytes < kMaxFrameBytes && source.next(gray)) {
    context.checkCancelled();
    recording->frames.push_back(gray.clone());
    bytes += gray.total();
    context.reportProgress(from + span * (0.8 + 0.2 * double(recording->frames.size()) / total),
                           QObject::tr("Loading the frames of %1").arg(name));
  }
  return recording;
}

std::shared_ptr<DrumRecording> drumRecordingOf(const QString& path, drum::DrumAnalysis analysis,
                                               std::vector<cv::Mat> frames, const drum::DrumAnalysisOptions& options) {
  auto recording = std::make_shared<DrumRecording>();
  recording->path = path;
  recording->options = options;
  recording->analysis = std::move(analysis);
  recording->model = drum::calibrateBed(recording->analysis.referenceFrame, recording->analysis.drum, options.bed);
  recording->frames = std::move(frames);
  return recording;
}

DrumPicture detectionPicture(const DrumRecording& rec, int index, QColor tint) {
  const drum::DrumAnalysis& a = rec.analysis;
  DrumPicture picture = drumCirclePicture(a);
  DrumOverlay& overlay = picture.overlay;
  if (rec.frames.empty()) return picture;
  const int frame = std::clamp(index, 0, static_cast<int>(rec.frames.size()) - 1);
  const cv::Mat& gray = rec.frames[static_cast<std::size_t>(frame)];
  picture.image = grayToImage(gray.data, gray.cols, gray.rows, gray.step);
  const cv::Mat work = drum::segmentBed(gray, rec.model);
  const cv::Mat full = drum::maskToImage(work, rec.model, gray.size());
  overlay.bedMask = maskToTint(full.data, full.cols, full.rows, full.step, tint);
  const drum::SurfaceProfile profile = drum::freeSurfaceProfile(work, rec.model);
  for (std::size_t i = 0; i < profile.x.size(); ++i) overlay.surface << QPointF(profile.x[i], profile.y[i]);
  QString caption = QObject::tr("Frame %1 / %2").arg(frame + 1).arg(a.frames);
  if (a.fps > 0) caption += QObject::tr(" · t = %1").arg(formatQuantity(frame / a.fps, "s", 2));
  if (frame < static_cast<int>(a.perFrame.size())) {
    const drum::FrameMeasurement& m = a.perFrame[static_cast<std::size_t>(frame)];
    if (m.moments.valid()) overlay.centroid = QPointF(m.moments.centroidPx.x, m.moments.centroidPx.y);
    if (m.surface.valid && std::isfinite(m.surface.angleDeg)) {
      caption += QObject::tr(" · angle %1").arg(formatAngle(m.surface.angleDeg));
      // The fitted line, through the mean of the profile inside the angle window. The angle
      // rises to the left, i.e. image y grows with x.
      const double half = rec.options.windows.angleWindow * a.drum.r;
      double sx = 0, sy = 0;
      int n = 0;
      for (std::size_t i = 0; i < profile.x.size(); ++i)
        if (std::abs(profile.x[i] - a.drum.cx) <= half) {
          sx += profile.x[i];
          sy += profile.y[i];
          ++n;
        }
      if (n > 0) {
        const double slope = std::tan(m.surface.angleDeg * M_PI / 180.0);
        const QPointF mid(sx / n, sy / n);
        overlay.angleLine = QLineF(mid.x() - half, mid.y() - slope * half, mid.x() + half, mid.y() + slope * half);
      }
    }
  }
  overlay.caption = caption;
  return picture;
}

DrumPicture averagePicture(const DrumRecording& rec) {
  const drum::DrumAnalysis& a = rec.analysis;
  DrumPicture picture = drumCirclePicture(a);
  DrumOverlay& overlay = picture.overlay;
  if (a.occupancy.empty()) return picture;
  cv::Mat gray;
  a.occupancy.convertTo(gray, CV_8U, -255.0, 255.0);
  picture.image = grayToImage(gray.data, gray.cols, gray.rows, gray.step);
  const cv::Mat mean = a.meanMask();
  overlay.bedMask = maskToTint(mean.data, mean.cols, mean.rows, mean.step, QColor(0, 114, 178, 70));
  overlay.centroid = QPointF(a.centroidPx.x, a.centroidPx.y);
  overlay.caption = QObject::tr("Time average of %n frame(s) · angle %1 · fill %2", nullptr, static_cast<int>(a.frames))
                        .arg(formatAngle(a.angleDeg), formatQuantity(a.fillFraction * 100, "%", 1));
  return picture;
}

QImage matToImage(const cv::Mat& image) {
  if (image.type() == CV_8UC1) return grayToImage(image.data, image.cols, image.rows, image.step);
  if (image.type() != CV_8UC3) return {};
  QImage out(image.cols, image.rows, QImage::Format_RGB888);
  for (int y = 0; y < image.rows; ++y) {
    const unsigned char* in = image.ptr<unsigned char>(y);
    unsigned char* line = out.scanLine(y);
    for (int x = 0; x < image.cols; ++x) {
      // OpenCV keeps BGR; Qt's RGB888 is R, G, B.
      line[3 * x] = in[3 * x + 2];
      line[3 * x + 1] = in[3 * x + 1];
      line[3 * x + 2] = in[3 * x];
    }
  }
  return out;
}

}  // namespace powdertwin::gui
