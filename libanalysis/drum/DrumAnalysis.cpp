// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/drum/DrumAnalysis.h"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "libanalysis/common/BlockStandardError.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/drum/BedOccupancy.h"
#include "libanalysis/drum/FroudeNumber.h"
#include "powdertwin/Version.h"

namespace powdertwin::drum {
namespace {

// Decodes on a second thread while the caller analyses, so frame k+1 is decoded while frame k is
// measured. The decoder writes every frame into the same buffer, which stays in that core's
// cache, and the thread converts it to gray there: a third of the bytes then crosses to the
// analysing core. Gray frames travel by swapping cv::Mat buffers, so neither side allocates per
// frame; a decoding error reaches the caller after the frames decoded before it, as without the
// thread.
class PrefetchedFrames {
 public:
  explicit PrefetchedFrames(FrameSource& source) : source_(source), worker_([this] { run(); }) {}
  PrefetchedFrames(const PrefetchedFrames&) = delete;
  PrefetchedFrames& operator=(const PrefetchedFrames&) = delete;
  ~PrefetchedFrames() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    changed_.notify_all();
    worker_.join();
  }

  bool next(cv::Mat& frame) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return !ready_.empty() || done_; });
    if (ready_.empty()) {
      if (error_) std::rethrow_exception(error_);
      return false;
    }
    if (++pulled_ == 2) depth_ = kDepth;  // the first frame has been analysed
    std::swap(frame, ready_.front());  // the caller's previous frame becomes a free buffer
    free_.push_back(std::move(ready_.front()));
    ready_.pop_front();
    lock.unlock();
    changed_.notify_all();
    return true;
  }

 private:
  // Frames decoded ahead. While the first frame finds the drum and calibrates the bed (several
  // ms, once) up to 32 frames or 32 MB, so decoding goes on meanwhile; then 2, so the few
  // buffers in turn stay in the cache (a deep queue of frames measurably slows the copies).
  static constexpr std::size_t kDepth = 2, kStartDepth = 32, kStartBytes = std::size_t{32} << 20;

  void run() {
    try {
      bool first = true;
      for (;;) {
        cv::Mat buffer;
        {
          std::unique_lock<std::mutex> lock(mutex_);
          changed_.wait(lock, [&] { return stop_ || ready_.size() < depth_; });
          if (stop_) break;
          if (!free_.empty()) {
            buffer = std::move(free_.back());
            free_.pop_back();
          }
        }
        const bool ok = source_.nextDecoded(decoded_);
        if (ok) grayRegion(decoded_, cv::Rect(0, 0, decoded_.cols, decoded_.rows), buffer);
        {
          const std::lock_guard<std::mutex> lock(mutex_);
          if (!ok) {
            done_ = true;
            break;
          }
          if (first) {
            const std::size_t bytes = std::max<std::size_t>(1, buffer.total() * buffer.elemSize());
            depth_ = std::clamp<std::size_t>(kStartBytes / bytes, kDepth, kStartDepth);  // nothing pulled yet
            first = false;
          }
          ready_.push_back(std::move(buffer));
        }
        changed_.notify_all();
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex_);
      error_ = std::current_exception();
      done_ = true;
    }
    changed_.notify_all();
  }

  FrameSource& source_;
  cv::Mat decoded_;  // the decoder's output, used by the worker only
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<cv::Mat> ready_, free_;
  std::size_t depth_ = kDepth;
  long pulled_ = 0;
  bool stop_ = false, done_ = false;
  std::exception_ptr error_;
  std::thread worker_;  // last: starts once everything above exists
};

// The first frames are held back until the drum and the bed model are known: both come from
// several frames, so that one bad frame (a flash, a dropped frame) does not spoil the run.
constexpr std::size_t kCalibrationFrames = 5;
// A frame whose exposure differs from the reference frame's by more than this fraction is
// segmented with the threshold map scaled by the ratio (an auto-exposure, a flicker); below it
// the map is used as it is.
constexpr double kExposureTolerance = 0.03;

// The drum circle of several frames: each frame's search, then the one nearest the component-wise
// median. Frames in which no drum is found are skipped; none found rethrows the first error.
DrumGeometry drumOfFrames(const std::vector<cv::Mat>& frames, const std::string& source) {
  std::vector<DrumGeometry> found;
  std::exception_ptr first;
  for (const cv::Mat& f : frames) {
    try {
      found.push_back(findDrum(f, source));
    } catch (const InputError&) {
      if (!first) first = std::current_exception();
    }
  }
  if (found.empty()) std::rethrow_exception(first);
  auto median = [&](auto field) {
    std::vector<double> v;
    for (const auto& d : found) v.push_back(field(d));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const double mx = median([](const DrumGeometry& d) { return d.cx; });
  const double my = median([](const DrumGeometry& d) { return d.cy; });
  const double mr = median([](const DrumGeometry& d) { return d.r; });
  return *std::min_element(found.begin(), found.end(), [&](const DrumGeometry& p, const DrumGeometry& q) {
    return std::abs(p.cx - mx) + std::abs(p.cy - my) + std::abs(p.r - mr) <
           std::abs(q.cx - mx) + std::abs(q.cy - my) + std::abs(q.r - mr);
  });
}

// The brightness and spread of a frame over the drum's crop: what an exposure change scales.
struct Exposure {
  double mean = 0.0, spread = 0.0;
};
Exposure exposureOf(const cv::Mat& gray, const cv::Rect& crop) {
  cv::Scalar mean, sd;
  cv::meanStdDev(gray(crop), mean, sd);
  return {mean[0], sd[0]};
}

// Streams frames through the analysis; `pull` yields the next frame in 8-bit gray or false.
DrumAnalysis runAnalysis(const std::function<bool(cv::Mat&)>& pull, long declared, const DrumAnalysisOptions& opt,
                         const std::string& source) {
  DrumAnalysis a;
  a.source = source;
  a.rpm = opt.rpm;
  a.radiusM = opt.radiusM;
  BedModel model, exposed;  // exposed: the model with its threshold map scaled to a frame's exposure
  Exposure reference;
  BedWorkspace ws;  // kept across frames: the per-frame path does not allocate
  cv::Mat frame;
  BitMask mask;
  BedOccupancy occupancy;  // in working pixels
  long unusable = 0;       // frames too far from the reference's exposure or contrast to segment
  // Reserve what the container declares (capped: a corrupt header may declare anything).
  long expect = std::min(declared, 1L << 16);
  if (opt.maxFrames >= 0) expect = std::min(expect, opt.maxFrames);
  if (expect > 0) a.perFrame.reserve(static_cast<std::size_t>(expect));

  std::vector<cv::Mat> head;
  const std::size_t headFrames = opt.maxFrames >= 0 ? std::min<std::size_t>(kCalibrationFrames, static_cast<std::size_t>(opt.maxFrames))
                                                    : kCalibrationFrames;
  while (head.size() < headFrames && pull(frame)) {
    if (!head.empty() && frame.size() != head.front().size())
      throw InputError(source, "frame " + std::to_string(head.size()) + " has a different size than frame 0");
    head.push_back(frame.clone());
  }
  if (!head.empty()) {
    a.imageSize = head.front().size();
    a.drum = opt.drum ? *opt.drum : drumOfFrames(head, source);
    if (!a.drum.valid() || !std::isfinite(a.drum.cx) || !std::isfinite(a.drum.cy) || !std::isfinite(a.drum.r))
      throw InputError(source, "drum geometry must have finite centre and a radius > 0");
    if (a.drum.cx + a.drum.r < 0 || a.drum.cy + a.drum.r < 0 || a.drum.cx - a.drum.r > a.imageSize.width ||
        a.drum.cy - a.drum.r > a.imageSize.height)
      throw InputError(source, "drum circle lies outside the " + std::to_string(a.imageSize.width) + "x" +
                                   std::to_string(a.imageSize.height) + " frame");
    // The reference frame: of the held-back frames, the one of median brightness over the drum
    // (a flash or a dark frame is never it).
    const cv::Rect crop = a.drum.bounds(a.imageSize);
    std::vector<std::pair<double, std::size_t>> brightness;
    for (std::size_t k = 0; k < head.size(); ++k) brightness.emplace_back(exposureOf(head[k], crop).mean, k);
    std::nth_element(brightness.begin(), brightness.begin() + static_cast<std::ptrdiff_t>(brightness.size() / 2),
                     brightness.end());
    const cv::Mat& ref = head[brightness[brightness.size() / 2].second];
    a.referenceFrame = ref.clone();
    try {
      model = calibrateBed(ref, a.drum, opt.bed);
    } catch (const std::invalid_argument& e) {
      throw InputError(source, e.what());
    }
    a.darkBed = model.darkBed;
    reference = exposureOf(ref, model.roi);
    exposed = model;
    exposed.threshold = model.threshold.clone();
  }

  const auto analyse = [&](const cv::Mat& f) {
    if (f.size() != a.imageSize)
      throw InputError(source, "frame " + std::to_string(a.frames) + " has a different size than frame 0");
    FrameMeasurement fm;
    fm.index = a.frames;
    const Exposure e = exposureOf(f, model.roi);
    const double gain = reference.mean > 0.0 ? e.mean / reference.mean : 1.0;
    if (!(gain > 0.4 && gain < 2.5) || e.spread < 0.3 * reference.spread) {
      ++unusable;  // a flash, a dropped frame: nothing in it is measured
    } else {
      const bool scaled = std::abs(gain - 1.0) > kExposureTolerance;
      if (scaled) model.threshold.convertTo(exposed.threshold, CV_8U, gain);
      // No view of the frame outlives this call: once its buffer goes back to the decoding
      // thread nothing else may share it, or that thread would have to allocate a new one.
      segmentBed(f, scaled ? exposed : model, ws, mask);
      occupancy.add(mask);
      fm.moments = bedMoments(mask, model);
      fm.surface = surfaceShape(freeSurfaceProfile(mask, model), a.drum, opt.windows);
    }
    a.perFrame.push_back(fm);
    ++a.frames;
    return !(opt.progress && !opt.progress(a.frames, declared));
  };
  bool going = true;
  for (std::size_t k = 0; k < head.size() && going; ++k) going = analyse(head[k]);
  while (going && (opt.maxFrames < 0 || a.frames < opt.maxFrames) && pull(frame)) going = analyse(frame);
  if (!going) a.cancelled = true;
  if (head.size() == static_cast<std::size_t>(a.frames) && !head.empty()) frame = head.back();
  if (unusable > 0)
    a.warnings.push_back(std::to_string(unusable) + " of " + std::to_string(a.frames) +
                         " frames too far from the reference frame's exposure or contrast (a flash, a dropped frame): "
                         "not measured");
  if (a.frames == 0) throw InputError(source, "no frame could be decoded");

  // Time averages.
  double n = 0, ns = 0;
  std::vector<double> angles;
  for (const auto& f : a.perFrame) {
    angles.push_back(f.surface.valid ? f.surface.angleDeg : std::numeric_limits<double>::quiet_NaN());
    if (f.moments.valid()) {
      n += 1;
      a.centroidPx += f.moments.centroidPx;
      a.centroidR += f.moments.centroidR;
      a.bedAreaPx += f.moments.areaPx;
      a.fillFraction += f.moments.fillFraction;
    }
    if (f.surface.valid) {
      ns += 1;
      a.angleDeg += f.surface.angleDeg;
      a.flowingAngleDeg += std::isfinite(f.surface.flowingAngleDeg) ? f.surface.flowingAngleDeg : f.surface.angleDeg;
      a.curvature += f.surface.curvature;
      a.sShape += f.surface.sShape;
      a.maxDeviationR += f.surface.maxDeviationR;
    }
  }
  if (n > 0) {
    a.centroidPx /= n;
    a.centroidR /= n;
    a.bedAreaPx /= n;
    a.fillFraction /= n;
  }
  if (ns > 0) {
    a.angleDeg /= ns;
    a.flowingAngleDeg /= ns;
    a.curvature /= ns;
    a.sShape /= ns;
    a.maxDeviationR /= ns;
    double v = 0;
    for (const auto& f : a.perFrame)
      if (f.surface.valid) v += (f.surface.angleDeg - a.angleDeg) * (f.surface.angleDeg - a.angleDeg);
    a.angleStdDeg = ns > 1 ? std::sqrt(v / (ns - 1)) : 0.0;
    std::vector<double> flowing;
    for (const auto& f : a.perFrame)
      flowing.push_back(!f.surface.valid                              ? std::numeric_limits<double>::quiet_NaN()
                        : std::isfinite(f.surface.flowingAngleDeg) ? f.surface.flowingAngleDeg
                                                                   : f.surface.angleDeg);
    // The angles of the time-averaged surface (the means of the frames' where it has none), each
    // with the standard error of the frames' angles (block means: neighbouring frames are alike).
    const SurfaceShape mean = meanSurfaceShape(occupancy, model, opt.windows);
    if (mean.valid) {
      a.angleDeg = mean.angleDeg;
      if (std::isfinite(mean.flowingAngleDeg)) a.flowingAngleDeg = mean.flowingAngleDeg;
    }
    a.angleUncertaintyDeg = stats::blockStandardError(angles);
    a.flowingAngleUncertaintyDeg = stats::blockStandardError(flowing);
  }
  a.bedFrames = static_cast<int>(n);
  a.surfaceFrames = static_cast<int>(ns);
  if (!a.drum.refined)
    a.warnings.push_back("the drum circle is the search's first estimate: the rim's edge was not found along enough "
                         "rays; check it, or give --drum cx,cy,r");
  if (n == 0) a.warnings.push_back("no bed found in any frame");
  else if (n < a.frames) a.warnings.push_back("no bed found in " + std::to_string(a.frames - static_cast<long>(n)) + " of " +
                                              std::to_string(a.frames) + " frames");
  if (n > 0 && ns == 0) a.warnings.push_back("no surface line found in any frame: no angle");
  a.avalanches = detectAvalanches(angles, a.fps, opt.avalancheThresholdDeg);
  if (opt.rpm && opt.radiusM) {
    a.froude = froudeNumber(*opt.rpm, *opt.radiusM);
    a.regime = flowRegime(*a.froude);
  }
  // The last frame's buffer is handed over unless something else (the caller's frames) shares
  // it. Fresh images cost page faults per run; the results below are written in place.
  a.lastFrame = frame.u && frame.u->refcount == 1 && frame.isContinuous() ? frame : frame.clone();
  a.lastMask = maskToImage(unpackMask(mask), model, a.imageSize);
  // As the sum of 0/255 per frame was (exact in float up to 65793 frames), then normalised;
  // in working pixels, straight into the crop when those are full pixels.
  a.occupancy = cv::Mat::zeros(a.imageSize, CV_32F);
  cv::Mat crop = a.occupancy(model.roi), occ;
  const bool fullPixels = mask.rows == model.roi.height && mask.cols == model.roi.width;
  cv::Mat& work = fullPixels ? crop : occ;
  occupancy.scaledCounts(255.0f, work);
  work /= (255.0 * static_cast<double>(std::max(1L, occupancy.frames())));
  if (!fullPixels) cv::resize(occ, crop, model.roi.size(), 0, 0, cv::INTER_NEAREST);
  return a;
}

}  // namespace

cv::Mat DrumAnalysis::meanMask() const {
  cv::Mat m;
  cv::compare(occupancy, 0.5, m, cv::CMP_GE);
  return m;
}

DrumAnalysis analyzeDrum(const std::string& path, const DrumAnalysisOptions& options) {
  FrameSource src(path);
  DrumAnalysis a;
  {
    PrefetchedFrames frames(src);
    a = runAnalysis([&](cv::Mat& g) { return frames.next(g); }, src.declaredFrames(), options, path);
  }  // the decoding thread has ended here, so the source's counts are final
  a.kind = src.kind();
  a.fps = src.fps();
  a.skippedFrames = a.cancelled || (options.maxFrames >= 0 && a.frames >= options.maxFrames) ? 0 : src.skippedFrames();
  // Avalanche frequency needs the frame rate, known only now.
  a.avalanches = detectAvalanches([&] {
    std::vector<double> ang;
    for (const auto& f : a.perFrame) ang.push_back(f.surface.valid ? f.surface.angleDeg : std::nan(""));
    return ang;
  }(), a.fps, options.avalancheThresholdDeg);
  return a;
}

DrumAnalysis analyzeFrames(const std::vector<cv::Mat>& gray, double fps, const DrumAnalysisOptions& options,
                           const std::string& source) {
  std::size_t i = 0;
  DrumAnalysis a = runAnalysis(
      [&](cv::Mat& g) {
        if (i >= gray.size()) return false;
        g = gray[i].type() == CV_8UC1 ? gray[i] : toGray8(gray[i]);
        ++i;
        return true;
      },
      static_cast<long>(gray.size()), options, source);
  a.kind = gray.size() == 1 ? SourceKind::Image : SourceKind::ImageSequence;
  a.fps = fps;
  std::vector<double> ang;
  for (const auto& f : a.perFrame) ang.push_back(f.surface.valid ? f.surface.angleDeg : std::nan(""));
  a.avalanches = detectAvalanches(ang, fps, options.avalancheThresholdDeg);
  return a;
}

double bedExpansion(const DrumAnalysis& run, const DrumAnalysis& reference) {
  if (!(reference.fillFraction > 0)) throw std::invalid_argument("reference run has no bed (fill fraction 0)");
  return run.fillFraction / reference.fillFraction - 1.0;
}

nlohmann::json toJson(const DrumAnalysis& a, bool perFrame) {
  using nlohmann::json;
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json j;
  j["source"] = a.source;
  j["kind"] = a.kind == SourceKind::Video ? "video" : a.kind == SourceKind::ImageSequence ? "image_sequence" : "image";
  j["version"] = powdertwin::kVersion;
  j["image"] = {{"width", a.imageSize.width}, {"height", a.imageSize.height}};
  j["frames"] = a.frames;
  j["skipped_frames"] = a.skippedFrames;
  j["fps"] = a.fps;
  j["drum"] = {{"cx", a.drum.cx}, {"cy", a.drum.cy}, {"r", a.drum.r}};
  j["bed_polarity"] = a.darkBed ? "dark_on_light" : "light_on_dark";
  // What was not found is null, never 0 (a bed centred on the axis, a flat surface).
  const bool bed = a.bedFrames > 0, surface = a.surfaceFrames > 0;
  const json none(nullptr);
  j["drum"]["refined"] = a.drum.refined;
  j["bed_frames"] = a.bedFrames;
  j["surface_frames"] = a.surfaceFrames;
  j["centroid_px"] = bed ? json{a.centroidPx.x, a.centroidPx.y} : none;
  j["centroid_r"] = bed ? json{a.centroidR.x, a.centroidR.y} : none;
  j["bed_area_px"] = bed ? json(a.bedAreaPx) : none;
  j["fill_fraction"] = bed ? json(a.fillFraction) : none;
  j["angle_deg"] = surface ? num(a.angleDeg) : none;
  j["angle_std_deg"] = surface ? num(a.angleStdDeg) : none;
  j["flowing_angle_deg"] = surface ? num(a.flowingAngleDeg) : none;
  j["dynamic_angle_uncertainty_deg"] = surface ? num(a.angleUncertaintyDeg) : none;
  j["flowing_angle_uncertainty_deg"] = surface ? num(a.flowingAngleUncertaintyDeg) : none;
  j["surface"] = surface ? json{{"curvature", a.curvature}, {"s_shape", a.sShape}, {"max_deviation_r", a.maxDeviationR}}
                         : json{{"curvature", none}, {"s_shape", none}, {"max_deviation_r", none}};
  j["warnings"] = a.warnings;
  json av = {{"count", a.avalanches.count()},
             {"frequency_hz", a.avalanches.frequencyHz},
             {"mean_amplitude_deg", a.avalanches.meanAmplitudeDeg},
             {"threshold_deg", a.avalanches.thresholdDeg}};
  j["avalanches"] = av;
  if (a.rpm) j["rpm"] = *a.rpm;
  if (a.radiusM) {
    j["radius_mm"] = *a.radiusM * 1e3;
    j["centroid_mm"] = bed ? json{a.centroidR.x * *a.radiusM * 1e3, a.centroidR.y * *a.radiusM * 1e3} : none;
  }
  if (a.froude) {
    j["froude"] = *a.froude;
    j["regime"] = a.regime;
  }
  if (perFrame) {
    json frames = json::array();
    for (const auto& f : a.perFrame)
      frames.push_back({{"index", f.index},
                        {"centroid_px", f.moments.valid() ? json{f.moments.centroidPx.x, f.moments.centroidPx.y} : none},
                        {"bed_area_px", f.moments.valid() ? json(f.moments.areaPx) : none},
                        {"fill_fraction", f.moments.valid() ? json(f.moments.fillFraction) : none},
                        {"angle_deg", f.surface.valid ? num(f.surface.angleDeg) : json(nullptr)},
                        {"flowing_angle_deg", f.surface.valid ? num(f.surface.flowingAngleDeg) : json(nullptr)}});
    j["per_frame"] = frames;
  }
  return j;
}

}  // namespace powdertwin::drum
