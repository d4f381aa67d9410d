// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/ShearEvaluation.h"

#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "libanalysis/common/InputError.h"

namespace powdertwin::shear {

std::vector<EvaluatedLocus> evaluateShearExport(const ShearExport& ex, const SegmentationOptions& options,
                                                const EvaluationOptions& evaluation) {
  std::vector<ShearPoints> loci;
  try {
    loci = ex.kind == ShearExport::Kind::TimeSeries ? segmentShearSeries(ex.series, options) : ex.loci;
  } catch (const std::invalid_argument& e) {
    throw InputError(ex.file, std::string("cannot segment the shear test: ") + e.what());
  }
  return evaluateShearPoints(loci, ex.file, ex.metadata, evaluation);
}

std::vector<EvaluatedLocus> evaluateShearPoints(const std::vector<ShearPoints>& loci, const std::string& file,
                                                const ShearMetadata& metadata, const EvaluationOptions& evaluation) {
  std::vector<EvaluatedLocus> out;
  for (std::size_t i = 0; i < loci.size(); ++i) {
    EvaluatedLocus l;
    l.source = file;
    l.sample = metadata.sample;
    l.index = i;
    try {
      l.result = evaluateLocus(loci[i], evaluation);
    } catch (const std::exception& e) {
      throw InputError(file, "locus " + std::to_string(i + 1) + ": " + e.what());
    }
    const double measured = loci[i].preshear.sigma;
    const auto declared = metadata.preshearNormalStress;
    l.nominalPreshear = declared && loci.size() == 1 && std::abs(*declared - measured) < 0.1 * *declared
                            ? *declared
                            : std::round(measured / 100.0) * 100.0;
    out.push_back(std::move(l));
  }
  return out;
}

std::vector<EvaluatedLocus> evaluateShearSeries(const ShearSeries& series, const std::string& name,
                                                const SegmentationOptions& options, const EvaluationOptions& evaluation) {
  ShearExport ex;
  ex.file = name;
  ex.metadata = series.metadata;
  ex.series = series;
  return evaluateShearExport(ex, options, evaluation);
}

std::vector<RepeatSummary> summarizeRepeats(const std::vector<EvaluatedLocus>& loci) {
  std::map<std::pair<std::string, long>, std::vector<const EvaluatedLocus*>> groups;
  for (const auto& l : loci)
    if (l.result.valid()) groups[{l.sample, std::lround(l.nominalPreshear)}].push_back(&l);
  std::vector<RepeatSummary> out;
  for (const auto& group : groups) {
    // Named, not a structured binding: clang 14 does not let lambdas capture those.
    const auto& key = group.first;
    const auto& members = group.second;
    RepeatSummary s;
    s.sample = key.first;
    s.nominalPreshear = static_cast<double>(key.second);
    s.repeats = members.size();
    auto collect = [&](auto getter) {
      std::vector<double> v;
      for (const auto* m : members) v.push_back(getter(m->result));
      return meanStd(v);
    };
    s.sigmaPre = collect([](const LocusEvaluation& r) { return r.points.preshear.sigma; });
    s.tauPre = collect([](const LocusEvaluation& r) { return r.points.preshear.tau; });
    s.sigma1 = collect([](const LocusEvaluation& r) { return r.sigma1; });
    s.sigma2 = collect([](const LocusEvaluation& r) { return r.sigma2; });
    s.sigmaC = collect([](const LocusEvaluation& r) { return r.sigmaC; });
    s.ffc = collect([](const LocusEvaluation& r) { return r.ffc; });
    s.phiE = collect([](const LocusEvaluation& r) { return r.phiE; });
    s.phiLin = collect([](const LocusEvaluation& r) { return r.phiLin; });
    s.phiSf = collect([](const LocusEvaluation& r) { return r.phiSf; });
    s.tauC = collect([](const LocusEvaluation& r) { return r.tauC; });
    s.staticFriction = collect([](const LocusEvaluation& r) { return r.friction.staticMean; });
    s.dynamicFriction = collect([](const LocusEvaluation& r) { return r.friction.dynamicMean; });
    out.push_back(s);
  }
  return out;
}

std::vector<FlowFunction> flowFunctions(const std::vector<EvaluatedLocus>& loci) {
  std::map<std::string, FlowFunction> bySample;
  for (const auto& l : loci) {
    if (!l.result.valid() || !std::isfinite(l.result.sigmaC)) continue;
    auto& f = bySample[l.sample];
    f.sample = l.sample;
    f.points.push_back({l.result.sigma1, l.result.sigmaC});
  }
  std::vector<FlowFunction> out;
  for (auto& [name, f] : bySample) {
    std::sort(f.points.begin(), f.points.end(), [](auto& a, auto& b) { return a.sigma1 < b.sigma1; });
    // A line needs consolidations that differ (repeats at one stress only scatter around a point).
    if (f.points.size() >= 2 && f.points.back().sigma1 > 1.2 * f.points.front().sigma1) {
      std::vector<double> x, y;
      for (const auto& p : f.points) {
        x.push_back(p.sigma1);
        y.push_back(p.sigmaC);
      }
      double c0, c1, c00, c01, c11, ss;
      gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &c00, &c01, &c11, &ss);
      f.intercept = c0;
      f.slope = c1;
    }
    out.push_back(f);
  }
  return out;
}

}  // namespace powdertwin::shear
