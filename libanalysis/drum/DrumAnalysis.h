// SPDX-License-Identifier: Apache-2.0
#pragma once
// One drum recording from file to result: frames -> drum geometry -> bed masks -> per-frame
// measurements -> time averages. The same path evaluates lab footage and the frames of the
// virtual camera (DrumCamera), so a difference between the two is physics, not code.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "libanalysis/drum/Avalanches.h"
#include "libanalysis/drum/BedMask.h"
#include "libanalysis/drum/BedMoments.h"
#include "libanalysis/drum/DrumGeometry.h"
#include "libanalysis/drum/FrameSource.h"
#include "libanalysis/drum/FreeSurface.h"

namespace powdertwin::drum {

struct DrumAnalysisOptions {
  std::optional<DrumGeometry> drum;  // given by the user or a calibration; else found
  BedMaskOptions bed;
  SurfaceWindows windows;
  std::optional<double> rpm;         // for the Froude number
  std::optional<double> radiusM;     // inner drum radius in metres (for Fr and mm output)
  long maxFrames = -1;               // stop after this many decoded frames (-1: all)
  double avalancheThresholdDeg = 0;  // 0: automatic
  // Called after each frame with (decoded so far, declared total or -1); return false to cancel.
  std::function<bool(long, long)> progress;
};

struct FrameMeasurement {
  long index = 0;                    // decoded frame number, from 0
  BedMoments moments;
  SurfaceShape surface;
};

struct DrumAnalysis {
  std::string source;
  SourceKind kind = SourceKind::Image;
  cv::Size imageSize;
  DrumGeometry drum;
  bool darkBed = true;
  double fps = 0.0;
  long frames = 0;                   // frames analysed
  long skippedFrames = 0;            // frames that could not be decoded
  bool cancelled = false;
  std::vector<FrameMeasurement> perFrame;

  // Time averages (plain means over the frames that had a bed / a surface).
  cv::Point2d centroidPx;
  cv::Point2d centroidR;
  int bedFrames = 0;      // frames in which a bed was found (the averages are over these)
  int surfaceFrames = 0;  // frames in which its surface line was found (angles, surface shape)
  std::vector<std::string> warnings;  // valid, but worth a look (a fallback, frames without a bed)
  double bedAreaPx = 0.0;
  double fillFraction = 0.0;
  double angleDeg = 0.0, angleStdDeg = 0.0;
  double flowingAngleDeg = 0.0;
  // Standard errors of the two time-averaged angles from their frame-to-frame scatter (block
  // means of the per-frame angles, so correlated frames are not counted as independent).
  double angleUncertaintyDeg = 0.0, flowingAngleUncertaintyDeg = 0.0;
  double curvature = 0.0, sShape = 0.0, maxDeviationR = 0.0;
  AvalancheStats avalanches;
  std::optional<double> froude;
  std::string regime;
  std::optional<double> rpm, radiusM;

  cv::Mat referenceFrame;            // 8-bit gray, full size: the frame the bed model was calibrated on
  cv::Mat lastFrame;                 // the last analysed frame, and its bed mask (CV_8U, full size)
  cv::Mat lastMask;
  cv::Mat occupancy;                 // CV_32F full size: fraction of frames each pixel was bed
  // The time-averaged bed: pixels that were bed in at least half of the frames.
  cv::Mat meanMask() const;
};

// Throws InputError for unreadable input (naming the file) and when no frame decodes.
DrumAnalysis analyzeDrum(const std::string& path, const DrumAnalysisOptions& options = {});

// Analyses frames already in memory (the virtual camera's output, tests).
DrumAnalysis analyzeFrames(const std::vector<cv::Mat>& gray, double fps, const DrumAnalysisOptions& options = {},
                           const std::string& source = "<frames>");

// Bed expansion relative to a reference run (static or low-speed): fill / fill_ref - 1.
double bedExpansion(const DrumAnalysis& run, const DrumAnalysis& reference);

// The machine-readable result (keys documented in docs/drum.md).
nlohmann::json toJson(const DrumAnalysis& a, bool perFrame = false);

}  // namespace powdertwin::drum
