// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/ShearSegmentation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "libanalysis/common/Median.h"

namespace powdertwin::shear {

using stats::median;

namespace {

// A relief of τ between two sheared phases brings it below this fraction of what it had reached
// (the tester reverses or unloads to about zero; a DEM cell's reversal stops at 1-5 %).
constexpr double kReliefDepth = 0.25;
// A rise of τ counts when it exceeds this fraction of τ's high level (and the noise; see
// significantChange): a shear at 0.2 σpre of a cohesionless bed still rises by about 20 % of τpre.
constexpr double kRiseSignificance = 0.04;
// Plateaus with no relief of τ between them are one phase when their levels are within this many
// level tolerances (an overshoot or sag of the servo; 10 % with the default 4 %).
constexpr double kJoinLevels = 2.5;

struct Plateau {
  std::size_t begin = 0, end = 0;  // [begin, end): the samples at the level
  double level = 0.0;              // mean normal stress
  ShearPhase phase = ShearPhase::Unknown;
  // The samples the phase owns: the plateau and, on each side, the part of the load change
  // nearer to its level (an overshoot right after a ramp belongs to the phase it starts).
  std::size_t phaseBegin = 0, phaseEnd = 0;
};


std::string kPa(double pa) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f kPa", pa / 1000.0);
  return buf;
}

double mean(const std::vector<double>& v, std::size_t b, std::size_t e) {
  double s = 0;
  for (std::size_t i = b; i < e; ++i) s += v[i];
  return e > b ? s / static_cast<double>(e - b) : 0.0;
}

// Visits, for every sample i, the samples [lo, hi) within `half` seconds of it.
template <class F>
void forEachWindow(const std::vector<double>& t, double half, F&& f) {
  const double reach = half * (1 + 1e-9) + 1e-12;
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    while (t[i] - t[lo] > reach) ++lo;
    if (hi <= i) hi = i + 1;
    while (hi < t.size() && t[hi] - t[i] <= reach) ++hi;
    f(i, lo, hi);
  }
}

// Running median over ±half seconds; a window of one sample keeps the sample itself. Windows
// up to 128 samples (the instrument's 1 Hz, a twin's 20 Hz) keep a sorted copy that moves
// with the window; longer ones take every k-th sample, at most about 128 of them: the level of
// σ is all that is asked of it.
std::vector<double> runningMedian(const std::vector<double>& t, const std::vector<double>& x, double half) {
  std::vector<double> out(x.size()), buffer;
  std::size_t widest = 0;
  forEachWindow(t, half, [&](std::size_t, std::size_t lo, std::size_t hi) { widest = std::max(widest, hi - lo); });
  if (widest <= 128) {
    std::size_t lo = 0, hi = 0;  // buffer holds x[lo, hi) sorted
    forEachWindow(t, half, [&](std::size_t i, std::size_t newLo, std::size_t newHi) {
      for (; hi < newHi; ++hi) buffer.insert(std::upper_bound(buffer.begin(), buffer.end(), x[hi]), x[hi]);
      for (; lo < newLo; ++lo) buffer.erase(std::lower_bound(buffer.begin(), buffer.end(), x[lo]));
      out[i] = newHi - newLo == 1 ? x[i] : buffer[buffer.size() / 2];
    });
    return out;
  }
  forEachWindow(t, half, [&](std::size_t i, std::size_t lo, std::size_t hi) {
    if (hi - lo == 1) {
      out[i] = x[i];
      return;
    }
    const std::size_t stride = std::max<std::size_t>(1, (hi - lo) / 128);
    buffer.clear();
    for (std::size_t j = lo; j < hi; j += stride) buffer.push_back(x[j]);
    out[i] = median(buffer);
  });
  return out;
}

// Running mean over ±half seconds; `samples` receives the mean number of samples per window.
std::vector<double> runningMean(const std::vector<double>& t, const std::vector<double>& x, double half, double& samples) {
  std::vector<double> out(x.size()), prefix(x.size() + 1, 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) prefix[i + 1] = prefix[i] + x[i];
  double count = 0;
  forEachWindow(t, half, [&](std::size_t i, std::size_t lo, std::size_t hi) {
    count += static_cast<double>(hi - lo);
    out[i] = hi - lo == 1 ? x[i] : (prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo);
  });
  samples = x.empty() ? 1.0 : count / static_cast<double>(x.size());
  return out;
}

std::vector<Plateau> plateausFromLabels(const ShearSeries& s) {
  std::vector<Plateau> out;
  std::size_t i = 0;
  while (i < s.size()) {
    std::size_t j = i;
    while (j < s.size() && s.phase[j] == s.phase[i]) ++j;
    if (s.phase[i] != ShearPhase::Unknown) out.push_back({i, j, mean(s.normalStress, i, j), s.phase[i], i, j});
    i = j;
  }
  return out;
}

// The span of a phase where the sample is being sheared: from the first to the last sample
// with τ ≥ half the phase's maximum (excludes the unloaded start and the unloading at the end).
std::pair<std::size_t, std::size_t> activeSpan(const std::vector<double>& tau, std::size_t b, std::size_t e) {
  double top = tau[b];
  for (std::size_t i = b; i < e; ++i) top = std::max(top, tau[i]);
  std::size_t first = b, last = e - 1;
  while (first < e && tau[first] < 0.5 * top) ++first;
  while (last > first && tau[last] < 0.5 * top) --last;
  return {first, last + 1};
}

// What segmentation needs of the whole series, computed once.
struct SeriesView {
  const ShearSeries& s;
  std::vector<double> sigma;         // σ, running median over the smoothing window
  std::vector<double> tau;           // τ, running mean over the peak window
  double tauNoise = 0;               // Pa, per sample
  double tauNoiseSmoothed = 0;       // Pa, of the running mean
  std::vector<double> tauSpikeFree;  // τ, median of each sample and its two neighbours
  double riseSignificance = 0;       // Pa, the least rise or fall of τ that is not scatter
  std::vector<std::size_t> reliefs;  // samples where τ was relieved between two sheared phases
};

// The lowest τ before the largest rise of τ in [b, e): where the phase's shearing starts (τ
// inherited from the phase before, still falling, is left out) and how far τ rises from there
// (on the spike-free τ).
struct Rise {
  std::size_t base = 0;  // the lowest sample before the rise's top
  double height = 0.0;   // Pa
};

Rise largestRise(const std::vector<double>& y, std::size_t b, std::size_t e) {
  Rise best{b, 0.0};
  std::size_t low = b;
  for (std::size_t i = b; i < e; ++i) {
    if (y[i] < y[low]) low = i;
    if (y[i] - y[low] > best.height) best = {low, y[i] - y[low]};
  }
  return best;
}

std::vector<Plateau> plateausFromLevels(const SeriesView& v, const SegmentationOptions& o) {
  const ShearSeries& s = v.s;
  const std::vector<double>& sig = v.sigma;
  const double noise = whiteNoiseLevel(sig);
  double top = 0;
  for (double x : sig) top = std::max(top, std::abs(x));
  auto tolerance = [&](double level) { return std::max({o.levelTolerance * std::abs(level), 5.0 * noise, 1e-3 * top}); };
  auto same = [&](double a, double b) { return std::abs(a - b) <= tolerance(std::max(a, b)); };

  std::vector<Plateau> raw;
  Plateau cur{0, 1, sig[0]};
  double sum = sig[0];
  for (std::size_t i = 1; i < sig.size(); ++i) {
    const double m = sum / static_cast<double>(i - cur.begin);
    const bool off = std::abs(sig[i] - m) > tolerance(m);
    // A single outlying sample is a spike, not a load change.
    const bool nextOff = i + 1 >= sig.size() || std::abs(sig[i + 1] - m) > tolerance(m);
    if (off && nextOff) {
      cur.end = i;
      cur.level = m;
      raw.push_back(cur);
      cur = Plateau{i, i + 1, sig[i]};
      sum = sig[i];
    } else {
      sum += sig[i];
    }
  }
  cur.end = sig.size();
  cur.level = sum / static_cast<double>(cur.end - cur.begin);
  raw.push_back(cur);

  // Neighbours at the same level become one; the load change between two plateaus is split
  // where σ passes halfway between their levels.
  auto join = [](Plateau& a, const Plateau& b) {
    const double n1 = static_cast<double>(a.end - a.begin), n2 = static_cast<double>(b.end - b.begin);
    a.level = (a.level * n1 + b.level * n2) / (n1 + n2);
    a.end = b.end;
    a.phaseEnd = b.phaseEnd;
  };
  auto splitLoadChanges = [&](std::vector<Plateau>& ps) {
    for (std::size_t k = 0; k < ps.size(); ++k) {
      ps[k].phaseBegin = k == 0 ? 0 : ps[k - 1].phaseEnd;
      if (k + 1 == ps.size()) {
        ps[k].phaseEnd = sig.size();
        break;
      }
      const double half = 0.5 * (ps[k].level + ps[k + 1].level);
      std::size_t j = ps[k].end;
      while (j < ps[k + 1].begin && (sig[j] - half) * (ps[k].level - half) > 0) ++j;
      ps[k].phaseEnd = j;
    }
  };

  // Drop the short pieces made by load ramps and overshoots, then join neighbours at the same level.
  const double shortest = o.minPlateauDuration * (1 - 1e-6);
  std::vector<Plateau> out;
  for (const auto& p : raw) {
    if (p.end - p.begin < 2 || s.time[p.end - 1] - s.time[p.begin] < shortest) continue;
    if (!out.empty() && same(out.back().level, p.level))
      join(out.back(), p);
    else
      out.push_back(p);
  }
  splitLoadChanges(out);

  // A plateau in which τ never rises is not a phase of its own: the drive reversing or stopped
  // while the servo lets σ sag a few per cent (a DEM cell's reversal, 0.1 s at 3-9 % below the
  // level). Its samples go to the phase before, whose unloading they are (the split below).
  {
    std::vector<Plateau> kept;
    for (const auto& p : out) {
      const bool sheared = largestRise(v.tauSpikeFree, p.phaseBegin, p.phaseEnd).height >= v.riseSignificance;
      if (!sheared) continue;  // (at the start: the lid resting before the test)
      if (!kept.empty() && same(kept.back().level, p.level))
        join(kept.back(), p);
      else
        kept.push_back(p);
    }
    out = std::move(kept);
  }
  splitLoadChanges(out);

  // One phase is one rise of τ. Two neighbouring plateaus with no relief of τ between their tops
  // are one phase when `joinable` says so; the joined phase keeps the level of its part `first`
  // picks (true: the earlier one).
  const auto topOf = [&](const Plateau& q) {
    std::size_t j = q.phaseBegin;
    for (std::size_t i = q.phaseBegin; i < q.phaseEnd; ++i)
      if (v.tauSpikeFree[i] > v.tauSpikeFree[j]) j = i;
    return j;
  };
  const auto joinUnrelieved = [&](auto joinable, auto first) {
    std::vector<Plateau> joined;
    for (const auto& p : out) {
      if (!joined.empty() && joinable(joined.back(), p)) {
        Plateau& a = joined.back();
        const std::size_t ta = topOf(a), tb = topOf(p);
        const auto relief = std::upper_bound(v.reliefs.begin(), v.reliefs.end(), ta);
        if (relief == v.reliefs.end() || *relief >= tb) {
          const double level = first(a, ta, p, tb) ? a.level : p.level;
          a.end = p.end;
          a.phaseEnd = p.phaseEnd;
          a.level = level;
          continue;
        }
      }
      joined.push_back(p);
    }
    out = std::move(joined);
  };
  const auto longer = [](const Plateau& a, std::size_t, const Plateau& b, std::size_t) {
    return a.end - a.begin >= b.end - b.begin;
  };
  // First by level: plateaus a few per cent apart (an overshoot of σ as a phase starts, a sag or
  // the scatter of the servo, cut off as a level of their own; protocol steps are 10 % or more).
  joinUnrelieved([&](const Plateau& a, const Plateau& b) {
    return std::abs(a.level - b.level) <= kJoinLevels * tolerance(std::max(a.level, b.level));
  }, longer);
  splitLoadChanges(out);

  // Pre-shears are local maxima of the level sequence, or a level that recurs two plateaus
  // later with a lower one between (the protocol pre-shear, shear, pre-shear, ...).
  for (std::size_t k = 0; k < out.size(); ++k) {
    const double L = out[k].level;
    const bool aboveLeft = k == 0 || L >= out[k - 1].level - tolerance(L);
    const bool aboveRight = k + 1 >= out.size() || L >= out[k + 1].level - tolerance(L);
    const bool recursRight = k + 2 < out.size() && same(out[k + 2].level, L) && out[k + 1].level < L;
    const bool recursLeft = k >= 2 && same(out[k - 2].level, L) && out[k - 1].level < L &&
                            out[k - 2].phase == ShearPhase::PreShear;
    out[k].phase = (aboveLeft && aboveRight) || recursRight || recursLeft ? ShearPhase::PreShear
                                                                            : ShearPhase::ShearToFailure;
  }

  // Then by kind: neighbouring phases of one kind (τ creeping while the load is lowered, then the
  // shear at a level further off). A shear keeps the level of the part where τ is highest (its
  // peak), a pre-shear that of its longer part (its steady flow).
  joinUnrelieved([](const Plateau& a, const Plateau& b) { return a.phase == b.phase; },
                 [&](const Plateau& a, std::size_t ta, const Plateau& b, std::size_t tb) {
                   return a.phase == ShearPhase::ShearToFailure ? v.tauSpikeFree[ta] >= v.tauSpikeFree[tb]
                                                                : longer(a, ta, b, tb);
                 });
  return out;
}


// The steady part after `from`: ends at the last sample still near the late level (before
// unloading; judged on the smoothed τ); the steady value is the mean over its final fraction.
struct Steady {
  double tau = 0, sigma = 0, time = 0;
  std::size_t count = 0;
  std::size_t begin = 0, end = 0;  // the samples averaged
};

Steady steadyValue(const SeriesView& v, std::size_t from, std::size_t end, double fraction) {
  const auto& tau = v.s.shearStress;
  std::vector<double> late(tau.begin() + static_cast<std::ptrdiff_t>(from + (end - from) / 2),
                           tau.begin() + static_cast<std::ptrdiff_t>(end));
  const double level = median(late);
  std::size_t last = end;
  while (last > from + 1 && std::abs(v.tau[last - 1] - level) > 0.02 * std::abs(level) + 4 * v.tauNoiseSmoothed) --last;
  const std::size_t span = last - from;
  std::size_t n = std::max<std::size_t>(3, static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(span))));
  n = std::min(n, span);
  Steady st;
  st.tau = mean(tau, last - n, last);
  st.sigma = mean(v.s.normalStress, last - n, last);
  st.time = v.s.time[last - n + n / 2];
  st.count = n;
  st.begin = last - n;
  st.end = last;
  return st;
}

// Mean σ over [a, e) without the samples whose smoothed σ is off the level (the overshoot as
// the shear starts); with none off, exactly the plain mean.
double shearSigma(const SeriesView& v, std::size_t a, std::size_t e, double levelTolerance) {
  std::vector<double> span(v.sigma.begin() + static_cast<std::ptrdiff_t>(a), v.sigma.begin() + static_cast<std::ptrdiff_t>(e));
  const double level = median(span);
  for (double& x : span) x = std::abs(x - level);
  const double tolerance = std::max(5 * 1.4826 * median(span), 0.5 * levelTolerance * std::abs(level));
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t i = a; i < e; ++i)
    if (std::abs(v.sigma[i] - level) <= tolerance) {
      sum += v.s.normalStress[i];
      ++count;
    }
  return count ? sum / static_cast<double>(count) : mean(v.s.normalStress, a, e);
}

// Each sample replaced by the median of itself and its two neighbours: a single spike (a dropped
// or glitched sample) goes, every step and ramp stays.
std::vector<double> spikeFree(const std::vector<double>& x) {
  std::vector<double> y = x;
  for (std::size_t i = 1; i + 1 < x.size(); ++i)
    y[i] = std::max(std::min(x[i - 1], x[i]), std::min(std::max(x[i - 1], x[i]), x[i + 1]));
  return y;
}

// The least rise or fall of τ that is a change of the test, not its scatter: 8 × the sensor
// noise, and `fraction` of τ's high level (the 95th percentile, about the pre-shear's).
double significantChange(const std::vector<double>& tau, const std::vector<double>& spikeFreeTau, double fraction) {
  if (spikeFreeTau.empty()) return 0.0;
  std::vector<double> v = spikeFreeTau;
  const auto at = v.begin() + static_cast<std::ptrdiff_t>(0.95 * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), at, v.end());
  return std::max(8.0 * whiteNoiseLevel(tau), fraction * std::abs(*at));
}

// The reliefs of τ: between two sheared phases the tester takes τ away (reversing the drive, or
// unloading), down to below `depth` of what it had reached; the next phase's shearing starts
// from the lowest sample there. Returned: that sample of every relief that a rise of at least
// `significant` (and to `1/depth` of the low, when the low is positive) follows. Counted in
// samples, so no time scale is needed: the series' own structure gives it
// (segmentationTimeScale).
std::vector<std::size_t> tauReliefs(const std::vector<double>& y, double depth, double significant) {
  std::vector<std::size_t> out;
  if (y.size() < 3) return out;
  bool relieved = true;  // the series starts unsheared
  std::size_t low = 0;
  double high = y[0];
  for (std::size_t i = 1; i < y.size(); ++i) {
    if (relieved) {
      if (y[i] < y[low]) {
        low = i;
      } else if (y[i] - y[low] >= significant && y[low] <= depth * y[i]) {
        out.push_back(low);
        relieved = false;
        high = y[i];
      }
    } else if (y[i] > high) {
      high = y[i];
    } else if (y[i] <= depth * high && high - y[i] >= significant) {
      relieved = true;
      low = i;
    }
  }
  return out;
}

}  // namespace

double whiteNoiseLevel(const std::vector<double>& x) {
  if (x.size() < 5) return 0.0;
  std::vector<double> d;
  d.reserve(x.size());
  for (std::size_t i = 1; i + 1 < x.size(); ++i) d.push_back(std::abs(x[i + 1] - 2 * x[i] + x[i - 1]));
  return 1.4826 * median(std::move(d)) / std::sqrt(6.0);  // moved: a long series is not copied twice
}

double segmentationTimeScale(const ShearSeries& s) {
  if (s.size() < 2) return 1.0;
  const double total = s.time.back() - s.time.front();
  std::vector<double> durations;
  if (s.phase.size() == s.size()) {
    for (std::size_t i = 0; i < s.size();) {
      std::size_t j = i;
      while (j < s.size() && s.phase[j] == s.phase[i]) ++j;
      if (s.phase[i] != ShearPhase::Unknown) durations.push_back(s.time[j - 1] - s.time[i]);
      i = j;
    }
  }
  if (durations.size() < 2) {
    // Unlabelled: from one relief of τ to the next, a sheared phase with the load changes around it.
    const std::vector<double> tau = spikeFree(s.shearStress);
    const std::vector<std::size_t> reliefs =
        tauReliefs(tau, kReliefDepth, significantChange(s.shearStress, tau, kRiseSignificance));
    durations.clear();
    for (std::size_t k = 1; k < reliefs.size(); ++k) durations.push_back(s.time[reliefs[k]] - s.time[reliefs[k - 1]]);
  }
  // Without two phases to go by: a test of about ten phases.
  const double typical = durations.size() >= 2 ? median(durations) : total / 10.0;
  // Phases of ten seconds or more are an instrument's: its durations hold as they are.
  if (typical >= 10.0) return 1.0;
  const double dt = total / static_cast<double>(s.size() - 1);
  // The shortest window (the 1 s peak average) keeps at least three samples.
  return std::clamp(typical / kInstrumentPhaseSeconds, std::min(1.0, 3.0 * dt), 1.0);
}

namespace {

// The options with every duration scaled to the series, and what segmentation needs of it.
struct Prepared {
  SegmentationOptions o;
  SeriesView view;
};

Prepared prepare(const ShearSeries& s, const SegmentationOptions& given) {
  if (s.normalStress.size() != s.size() || s.shearStress.size() != s.size())
    throw std::invalid_argument("the series' columns differ in length");
  SegmentationOptions o = given;
  const double scale = o.timeScale > 0.0 ? o.timeScale : segmentationTimeScale(s);
  o.minPlateauDuration *= scale;
  o.smoothingWindow *= scale;
  o.peakWindow *= scale;
  o.minSteadyDuration *= scale;
  if (s.size() < 12 || !(s.time.back() - s.time.front() >= 2 * o.minPlateauDuration))
    throw std::invalid_argument("the series has only " + std::to_string(s.size()) + " samples over " +
                                (s.size() ? std::to_string(s.time.back() - s.time.front()) : std::string("0")) +
                                " s: too few for a pre-shear and a shear to failure");
  Prepared p{o, SeriesView{s, runningMedian(s.time, s.normalStress, 0.5 * o.smoothingWindow), {}, 0, 0, {}, 0, {}}};
  double perWindow = 1;
  p.view.tau = runningMean(s.time, s.shearStress, 0.5 * o.peakWindow, perWindow);
  p.view.tauNoise = whiteNoiseLevel(s.shearStress);
  p.view.tauNoiseSmoothed = p.view.tauNoise / std::sqrt(std::max(1.0, perWindow));
  p.view.tauSpikeFree = spikeFree(s.shearStress);
  p.view.riseSignificance = significantChange(s.shearStress, p.view.tauSpikeFree, kRiseSignificance);
  p.view.reliefs = tauReliefs(p.view.tauSpikeFree, kReliefDepth, p.view.riseSignificance);
  return p;
}

// The phases in which the sample is sheared, in order (load ramps and unsheared stretches left out).
std::vector<PhaseSpan> spansOf(const Prepared& p) {
  const ShearSeries& s = p.view.s;
  const bool labelled = s.phase.size() == s.size() &&
                        std::any_of(s.phase.begin(), s.phase.end(), [](ShearPhase ph) { return ph != ShearPhase::Unknown; });
  const std::vector<Plateau> plateaus = labelled ? plateausFromLabels(s) : plateausFromLevels(p.view, p.o);
  std::vector<PhaseSpan> out;
  for (const auto& pl : plateaus) {
    if (pl.phaseEnd - pl.phaseBegin < 3) continue;
    // The shearing starts at the lowest τ before its largest rise: τ still falling from the
    // phase before (an unloading that overlaps the load change) is not this phase's.
    const std::size_t base = largestRise(p.view.tauSpikeFree, pl.phaseBegin, pl.phaseEnd).base;
    if (pl.phaseEnd - base < 3) continue;
    const auto [a, e] = activeSpan(s.shearStress, base, pl.phaseEnd);
    if (e - a < 3) continue;  // never sheared (e.g. the lid resting before the test starts)
    PhaseSpan span{pl.phase, a, e, a, pl.level, pl.phaseBegin, pl.phaseEnd};
    if (pl.phase == ShearPhase::ShearToFailure)
      for (std::size_t i = a; i < e; ++i)
        if (p.view.tau[i] > p.view.tau[span.peak]) span.peak = i;
    out.push_back(span);
  }
  return out;
}

}  // namespace

std::vector<PhaseSpan> shearPhaseSpans(const ShearSeries& s, const SegmentationOptions& options) {
  return spansOf(prepare(s, options));
}

std::vector<ShearPoints> segmentShearSeries(const ShearSeries& s, const SegmentationOptions& given) {
  const Prepared prepared = prepare(s, given);
  const SegmentationOptions& o = prepared.o;
  const SeriesView& view = prepared.view;
  std::vector<ShearPoints> loci;
  double level = NAN;
  auto sameLevel = [&](double a, double b) { return std::abs(a - b) <= o.levelTolerance * std::max(std::abs(a), std::abs(b)); };
  for (const PhaseSpan& span : spansOf(prepared)) {
    const std::size_t a = span.begin, e = span.end;
    if (span.phase == ShearPhase::PreShear) {
      const Steady st = steadyValue(view, a, e, o.steadyFraction);
      if (loci.empty() || !sameLevel(level, st.sigma)) {
        loci.emplace_back();
        level = st.sigma;
      }
      loci.back().preshears.push_back({st.sigma, st.tau});
      loci.back().preshearTimes.push_back(st.time);
      loci.back().preshearChecks.push_back(
          checkSteadyState(s.time, s.shearStress, st.begin, st.end, view.tauNoise, o.steadyTolerance));
    } else {
      if (loci.empty()) continue;  // a shear before any pre-shear has no consolidation
      const std::size_t peak = span.peak;
      ShearToFailure f;
      f.tauPeak = view.tau[peak];
      f.timePeak = s.time[peak];
      f.preshear = loci.back().preshears.back();
      f.sigma = shearSigma(view, a, e, o.levelTolerance);
      if (e - peak >= 4 && s.time[e - 1] - s.time[peak] >= o.minSteadyDuration) {
        const Steady st = steadyValue(view, peak, e, o.steadyFraction);
        f.tauSteady = st.tau;
        f.timeSteady = st.time;
        f.steadyCheck = checkSteadyState(s.time, s.shearStress, st.begin, st.end, view.tauNoise, o.steadyTolerance);
        // Only a stretch that levels off is a steady value (not a shear stopped at or just
        // after its peak, not τ still falling).
        f.hasSteady = st.count >= 2 && f.steadyCheck.reached;
      }
      if (!(f.sigma < level)) {
        throw std::invalid_argument("a shear at " + kPa(f.sigma) + " (t = " + std::to_string(s.time[a]) +
                                    " s) is not below its pre-shear stress " + kPa(level));
      }
      loci.back().points.push_back(f);
    }
  }
  if (loci.empty())
    throw std::invalid_argument("no pre-shear found: expected a phase at the consolidation stress where the shear "
                                "stress reaches a steady value");
  std::vector<ShearPoints> out;
  for (auto& l : loci) {
    l.preshear = consolidationPoint(l);
    if (l.points.empty()) continue;  // a trailing pre-shear only, e.g. an aborted locus
    if (l.points.size() < 2)
      throw std::invalid_argument("the locus pre-sheared at " + kPa(l.preshear.sigma) +
                                  " has only one shear to failure: a yield locus needs at least two");
    out.push_back(std::move(l));
  }
  if (out.empty())
    throw std::invalid_argument("no shear to failure found: expected phases at a lower normal stress than the "
                                "pre-shear with a shear-stress peak");
  return out;
}

}  // namespace powdertwin::shear
