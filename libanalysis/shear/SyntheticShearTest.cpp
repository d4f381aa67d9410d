// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/SyntheticShearTest.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>

namespace powdertwin::shear {

LocusTruth locusFromFlowability(double sigmaPre, double phiLinDeg, double ffc, double steadyRatio, double alphaDeg) {
  constexpr double kDeg = M_PI / 180.0;
  const double phi = phiLinDeg * kDeg, alpha = alphaDeg * kDeg;
  const double sp = std::sin(phi), cp = std::cos(phi);
  if (!(ffc > 1) || !(phi > 0) || !(phi < M_PI / 2) || !(sigmaPre > 0))
    throw std::invalid_argument("locusFromFlowability: need σ_pre > 0, 0 < φ < 90°, ffc > 1");
  if (!(alpha < M_PI / 2 + phi))
    throw std::invalid_argument("locusFromFlowability: the pre-shear point must lie right of the tangent point");
  LocusTruth t;
  const double s = (2 * ffc * sp + 1 - sp) / (2 * ffc - 1 + sp);  // sin φe
  t.center = sigmaPre / (1 + s * std::cos(alpha));
  t.radius = s * t.center;
  t.sigmaPre = sigmaPre;
  t.tauPre = t.radius * std::sin(alpha);
  t.phiLin = phi;
  t.slope = std::tan(phi);
  t.cohesion = t.center * (s - sp) / cp;  // the line at distance R from the centre
  t.tensileStrength = t.cohesion / t.slope;
  t.sigma1 = t.center + t.radius;
  t.sigma2 = t.center - t.radius;
  t.sigmaC = 2 * t.cohesion * cp / (1 - sp);
  t.ffc = t.sigma1 / t.sigmaC;
  t.phiE = std::asin(s);
  t.steadyRatio = steadyRatio;
  return t;
}

namespace {

struct Piece {
  double begin = 0, end = 0;
  ShearPhase phase = ShearPhase::Unknown;
  std::function<double(double)> sigma, tau;  // of the time since `begin`
};

}  // namespace

ShearSeries synthesizeShearTest(const std::vector<LocusTruth>& loci, const SynthesisOptions& o, std::uint64_t seed) {
  if (loci.empty()) throw std::invalid_argument("synthesizeShearTest: no locus");
  std::vector<Piece> pieces;
  double t = 0;
  // Every duration may scatter about its set value (its own stream of the seed, so the series
  // without jitter stays the same).
  std::mt19937_64 durationRng(seed ^ 0xD1B54A32D192ED03ull);
  std::normal_distribution<double> durationScatter(0.0, 1.0);
  auto jittered = [&](double d) {
    return o.durationJitter > 0 ? d * std::clamp(1.0 + o.durationJitter * durationScatter(durationRng), 0.3, 3.0) : d;
  };
  auto add = [&](double duration, ShearPhase phase, std::function<double(double)> sig, std::function<double(double)> tau) {
    pieces.push_back({t, t + duration, phase, std::move(sig), std::move(tau)});
    t += duration;
  };
  auto constant = [](double v) { return [v](double) { return v; }; };
  auto ramp = [](double a, double b, double d) { return [=](double x) { return a + (b - a) * std::min(1.0, x / d); }; };
  // x e^(1 - x): 0 at the start, 1 at x = 1, then decaying (the shape of both overshoots).
  auto bump = [](double x) { return x * std::exp(1 - x); };
  // σ of a sheared phase: the set value, overshooting as the shear starts when asked.
  auto sheared = [&](double level) -> std::function<double(double)> {
    if (!(o.normalOvershoot > 0)) return constant(level);
    const double a = o.normalOvershoot, scale = o.overshootTime;
    return [=](double x) { return level * (1 + a * bump(x / scale)); };
  };
  // τ creeping towards `c` while the load changes with the drive stopped, and what it has reached
  // after `duration`.
  auto creep = [&](double c) -> std::function<double(double)> {
    if (!(c > 0)) return constant(0.0);
    const double scale = o.creepTime;
    return [=](double x) { return c * (1 - std::exp(-x / scale)); };
  };
  auto creepAfter = [&](double c, double duration) { return c > 0 ? c * (1 - std::exp(-duration / o.creepTime)) : 0.0; };
  // σ while τ is relieved: the set value, sagging by reliefSag as the drive reverses.
  auto relieving = [&](double level, double duration) -> std::function<double(double)> {
    if (!(o.reliefSag > 0)) return constant(level);
    const double sag = o.reliefSag, scale = 0.3 * duration;
    return [=](double x) { return level * (1 - sag * std::min(1.0, x / scale)); };
  };
  const double tauRise = o.preshearRise;
  double lastSigma = 0;
  for (std::size_t li = 0; li < loci.size(); ++li) {
    const LocusTruth& L = loci[li];
    const double sp = L.sigmaPre, tp = L.tauPre;
    if (li > 0) add(jittered(o.ramp), ShearPhase::Unknown, ramp(lastSigma, sp, o.ramp), constant(0.0));
    // A pre-shear from `from` (what the reload's creep left), then τ relieved; `overlap` seconds of
    // the relief are left to the load change after it (returned: τ where the relief stops here).
    auto preshear = [&](double duration, double from, double overlap) {
      duration = jittered(duration);
      std::function<double(double)> tau = [=](double x) { return from + (tp - from) * (1 - std::exp(-x / tauRise)); };
      if (o.preshearOvershoot > 0) {
        const double a = o.preshearOvershoot, scale = o.preshearPeakTime;
        tau = [=](double x) { return from + (tp - from) * (1 - std::exp(-x / tauRise)) + a * tp * bump(x / scale); };
      }
      const double end = o.preshearOvershoot > 0 || from != 0.0 ? tau(duration) : tp;
      add(duration, ShearPhase::PreShear, sheared(sp), tau);
      const double unload = jittered(o.unload), here = std::max(0.0, unload - overlap);
      const double left = unload > 0 ? end * (1 - here / unload) : 0.0;
      if (here > 0) add(here, ShearPhase::PreShear, relieving(sp, here), ramp(end, left, here));
      return left;
    };
    double left = preshear(li == 0 ? o.firstPreshear : o.preshear, 0.0, L.shearFractions.empty() ? 0.0 : o.unloadOverlap);
    for (std::size_t k = 0; k < L.shearFractions.size(); ++k) {
      const double ss = L.shearFractions[k] * sp;
      const double peak = L.tauPeakAt(ss), steady = L.steadyRatio * peak;
      const double shear = jittered(o.shear), tpk = o.peakTime * (shear / o.shear), width = 0.2 * (shear - tpk);
      // The load is lowered (τ relieved the rest of the way first when the relief overlaps it);
      // the shear starts from what the creep left (zero without it).
      const double lowerFor = std::max(jittered(o.ramp), o.unloadOverlap);
      const double overlap = o.unloadOverlap;
      const std::function<double(double)> creeping = creep(o.unloadCreep);
      add(lowerFor, ShearPhase::Unknown, ramp(sp, ss, o.ramp), [=](double x) {
        return (overlap > 0 ? left * std::max(0.0, 1 - x / overlap) : 0.0) + creeping(x);
      });
      const double start = creepAfter(o.unloadCreep, lowerFor);
      add(shear, ShearPhase::ShearToFailure, sheared(ss), [=](double x) {
        if (x <= tpk) {
          const double u = 1 - x / tpk;
          return start + (peak - start) * (1 - u * u);
        }
        const double v = (x - tpk) / width;
        return steady + (peak - steady) * std::exp(-v * v);
      });
      const double unload = jittered(o.unload);
      add(unload, ShearPhase::ShearToFailure, relieving(ss, unload), ramp(steady, 0.0, unload));
      const bool last = k + 1 == L.shearFractions.size();
      if (!last || o.finalPreshear) {
        const double raiseFor = jittered(o.ramp);
        add(raiseFor, ShearPhase::Unknown, ramp(ss, sp, o.ramp), creep(o.reloadCreep));
        left = preshear(o.preshear, creepAfter(o.reloadCreep, raiseFor), last ? 0.0 : o.unloadOverlap);
      }
      lastSigma = last && !o.finalPreshear ? ss : sp;
    }
  }

  ShearSeries s;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> tauNoise(0.0, o.tauNoise > 0 ? o.tauNoise : 1.0);
  std::normal_distribution<double> sigmaNoise(0.0, o.sigmaNoise > 0 ? o.sigmaNoise : 1.0);
  // The twin's scatter: unit-variance AR(1) processes (white when the correlation time is 0).
  std::mt19937_64 scatterRng(seed ^ 0x9E3779B97F4A7C15ull);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double rho = o.scatterCorrelation > 0 ? std::exp(-o.sampleInterval / o.scatterCorrelation) : 0.0;
  const double innovation = std::sqrt(1 - rho * rho);
  double tauState = 0, sigmaState = 0;
  bool firstScatter = true;
  const std::size_t n = static_cast<std::size_t>(std::floor(t / o.sampleInterval));
  double sigmaMax = 0;
  for (const auto& L : loci) sigmaMax = std::max(sigmaMax, L.sigmaPre);
  std::size_t piece = 0;
  for (std::size_t i = 0; i <= n; ++i) {
    const double ti = static_cast<double>(i) * o.sampleInterval;
    while (piece + 1 < pieces.size() && ti >= pieces[piece].end) ++piece;
    const Piece& p = pieces[piece];
    const double x = std::min(ti, p.end) - p.begin;
    double sig = p.sigma(x), tau = p.tau(x);
    if (o.tauScatter > 0 || o.sigmaScatter > 0) {
      tauState = firstScatter ? unit(scatterRng) : rho * tauState + innovation * unit(scatterRng);
      sigmaState = firstScatter ? unit(scatterRng) : rho * sigmaState + innovation * unit(scatterRng);
      firstScatter = false;
      tau += o.tauScatter * std::abs(tau) * tauState;
      sig += o.sigmaScatter * std::abs(sig) * sigmaState;
    }
    if (o.sigmaNoise > 0) sig += sigmaNoise(rng);
    if (o.tauNoise > 0) tau += tauNoise(rng);
    s.time.push_back(ti);
    s.normalStress.push_back(sig);
    s.shearStress.push_back(tau);
    // The lid settles under load and rises a little while the sample dilates in shear.
    const double settle = 0.35e-3 * std::sqrt(std::max(0.0, p.sigma(x)) / sigmaMax) + 0.05e-3 * (1 - std::exp(-ti / 300));
    s.lidHeight.push_back(o.lidHeight - settle + 0.01e-3 * std::max(0.0, p.tau(x)) / std::max(1.0, sigmaMax));
    if (o.labelPhases) s.phase.push_back(p.phase);
  }
  return s;
}

}  // namespace powdertwin::shear
