// SPDX-License-Identifier: Apache-2.0
#pragma once
// One drum recording as the views show it: the drum analysis of libanalysis (analyzeDrum, what
// `powdertwin drum analyze` and `drum compare` print), the bed model the analysis calibrated
// (rebuilt from the same reference frame and options, for drawing each frame's bed) and the
// decoded frames for a scrubber. The Drum view and the Compare view's drum page share it.
#include <QFileInfo>
#include <QImage>
#include <QString>

#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "gui/app/DrumFrameView.h"
#include "libanalysis/drum/DrumAnalysis.h"

namespace powdertwin::gui {

class TaskContext;

struct DrumRecording {
  QString path;
  drum::DrumAnalysisOptions options;
  drum::DrumAnalysis analysis;
  drum::BedModel model;
  std::vector<cv::Mat> frames;  // 8-bit gray; a long video is kept over its start only

  // The bed of one kept frame in full-image pixels (CV_8U, 255 = bed).
  cv::Mat bedMask(int frame) const;
};

// Whether a file is a drum video or image by its name, and the file-dialog filter of those.
bool isDrumRecordingFile(const QFileInfo& file);
// A single picture (a time-averaged photograph), not a video.
bool isDrumPicture(const QFileInfo& file);
QString drumRecordingFilter();

// Analyses path with options (the progress callback is set here) and keeps its frames. For the
// background task: reports progress from `from` to `from + span` and stops when cancelled.
std::shared_ptr<DrumRecording> loadDrumRecording(const QString& path, const drum::DrumAnalysisOptions& options,
                                                 TaskContext& context, double from = 0.0, double span = 1.0);

// A recording of frames in memory (the twin's camera while it runs), analysed with the given
// result; the bed model is calibrated here.
std::shared_ptr<DrumRecording> drumRecordingOf(const QString& path, drum::DrumAnalysis analysis,
                                               std::vector<cv::Mat> frames, const drum::DrumAnalysisOptions& options);

// A kept frame with what the analysis found drawn over it: the drum, the bed tinted, the free
// surface, the fitted angle line, the centroid and a caption.
struct DrumPicture {
  QImage image;
  DrumOverlay overlay;
};
DrumPicture detectionPicture(const DrumRecording& recording, int frame, QColor tint = QColor(255, 150, 0, 95));
// The time-averaged picture: white where the bed never was, black where it always was, the
// time-averaged bed tinted and its centroid marked.
DrumPicture averagePicture(const DrumRecording& recording);

// BGR or gray 8-bit cv::Mat to a QImage that owns its pixels.
QImage matToImage(const cv::Mat& image);

}  // namespace powdertwin::gui
