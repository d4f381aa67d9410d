// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/ShearFileEvaluation.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>

#include "libanalysis/common/InputError.h"

namespace powdertwin::shear {

namespace {

// The first sample of the last phase before which the series can be cut without changing its
// segmentation: a pre-shear that starts a new locus at a clearly different level, after a locus
// that was sheared, with a shear after it and a phase after it (the buffer's last phase may still
// be growing). 0: no such place yet.
std::size_t safeCut(const std::vector<PhaseSpan>& spans, double levelTolerance) {
  auto apart = [](double a, double b, double tolerance) {
    return std::abs(a - b) > tolerance * std::max(std::abs(a), std::abs(b));
  };
  std::size_t cut = 0, lastShear = 0;
  for (std::size_t k = 0; k < spans.size(); ++k)
    if (spans[k].phase == ShearPhase::ShearToFailure) lastShear = k;
  double level = NAN;
  bool sheared = false;
  for (std::size_t k = 0; k + 1 < spans.size(); ++k) {
    const PhaseSpan& span = spans[k];
    if (span.phase != ShearPhase::PreShear) {
      sheared = sheared || !std::isnan(level);
      continue;
    }
    if (!std::isnan(level) && sheared && lastShear > k && apart(level, span.sigma, 2.0 * levelTolerance))
      cut = span.phaseBegin;
    if (std::isnan(level) || apart(level, span.sigma, levelTolerance)) {
      level = span.sigma;
      sheared = false;
    }
  }
  return cut;
}

// Moves the samples [0, cut) of every column of `s` into a series of their own.
ShearSeries splitOff(ShearSeries& s, std::size_t cut) {
  ShearSeries head;
  head.metadata = s.metadata;
  auto move = [cut](auto& from, auto& to) {
    if (from.empty()) return;
    const auto end = from.begin() + static_cast<std::ptrdiff_t>(cut);
    to.assign(from.begin(), end);
    from.erase(from.begin(), end);
  };
  move(s.time, head.time);
  move(s.normalStress, head.normalStress);
  move(s.shearStress, head.shearStress);
  move(s.phase, head.phase);
  move(s.lidHeight, head.lidHeight);
  return head;
}

// Takes the series from the reader part by part.
class LocusByLocus {
 public:
  LocusByLocus(const std::string& file, const SegmentationOptions& options) : file_(file), options_(options) {}

  void take(ShearSeries& s) {
    // Every part is cut to the time scale of the first: one set of windows for the whole file.
    if (!(options_.timeScale > 0.0)) options_.timeScale = segmentationTimeScale(s);
    std::vector<PhaseSpan> spans;
    try {
      spans = shearPhaseSpans(s, options_);
    } catch (const std::invalid_argument&) {
      return;  // too short yet to hold a test
    }
    const std::size_t cut = safeCut(spans, options_.levelTolerance);
    if (cut == 0) return;
    segment(splitOff(s, cut));
    ++parts_;
  }

  // The rest of the series after the last part; the loci of the whole file.
  std::vector<ShearPoints> finish(const ShearSeries& rest) {
    segment(rest);
    return std::move(loci_);
  }
  std::size_t parts() const { return parts_ + 1; }

 private:
  void segment(const ShearSeries& part) {
    try {
      auto loci = segmentShearSeries(part, options_);
      std::move(loci.begin(), loci.end(), std::back_inserter(loci_));
    } catch (const std::invalid_argument& e) {
      throw InputError(file_, std::string("cannot segment the shear test: ") + e.what());
    }
  }

  const std::string& file_;
  SegmentationOptions options_;
  std::vector<ShearPoints> loci_;
  std::size_t parts_ = 0;
};

}  // namespace

ShearFileEvaluation evaluateShearFile(const std::filesystem::path& path, const ReadOptions& read,
                                      const SegmentationOptions& segmentation, const EvaluationOptions& evaluation,
                                      std::size_t batch) {
  const std::string file = path.string();
  LocusByLocus parts(file, segmentation);
  SeriesDrain drain;
  drain.batch = batch;
  drain.take = [&parts](ShearSeries& s) { parts.take(s); };
  ShearFileEvaluation out;
  out.exported = readShearExport(path, read, drain);
  if (out.exported.kind == ShearExport::Kind::TimeSeries) {
    const std::vector<ShearPoints> loci = parts.finish(out.exported.series);
    out.parts = parts.parts();
    out.loci = evaluateShearPoints(loci, out.exported.file, out.exported.metadata, evaluation);
  } else {
    out.loci = evaluateShearExport(out.exported, segmentation, evaluation);
  }
  out.exported.series = ShearSeries{};
  return out;
}

}  // namespace powdertwin::shear
