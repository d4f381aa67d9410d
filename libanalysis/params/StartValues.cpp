// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/params/StartValues.h"

#include <cmath>
#include <set>
#include <stdexcept>

namespace powdertwin::params {

namespace {

struct Running {
  double sum = 0, sum2 = 0;
  std::size_t n = 0;
  void add(double v) {
    sum += v;
    sum2 += v * v;
    ++n;
  }
  double mean() const { return n ? sum / static_cast<double>(n) : NAN; }
  double sd() const {
    if (n < 2) return 0.0;
    const double m = mean();
    return std::sqrt(std::max(0.0, (sum2 - static_cast<double>(n) * m * m) / static_cast<double>(n - 1)));
  }
};

}  // namespace

ShearStartValues startValuesFromShear(const std::vector<shear::EvaluatedLocus>& loci, const ParameterSet& base) {
  Running mus, mud, k;
  std::size_t withoutSteady = 0;
  std::set<std::string> files;
  for (const auto& l : loci) {
    const auto& r = l.result;
    if (!r.valid() || !std::isfinite(r.locus.slope) || r.locus.slope <= 0.0) continue;
    files.insert(l.source);
    mus.add(r.locus.slope);
    if (r.steadyLocus && r.steadyLocus->slope > 0.0) {
      mud.add(std::min(r.steadyLocus->slope, r.locus.slope));
    } else {
      mud.add(r.locus.slope);
      ++withoutSteady;
    }
    k.add(std::max(0.0, r.locus.intercept));
  }
  if (mus.n == 0) throw std::invalid_argument("no valid yield locus among the exports: no start values");
  ShearStartValues out;
  out.set = base;
  out.loci = mus.n;
  out.staticFriction = mus.mean();
  out.staticSpread = mus.sd();
  out.dynamicFriction = std::min(mud.mean(), out.staticFriction);
  out.dynamicSpread = mud.sd();
  out.cohesion = k.mean();
  out.cohesionSpread = k.sd();
  out.set.particleParticle.staticFriction = out.staticFriction;
  out.set.particleParticle.dynamicFriction = out.dynamicFriction;
  out.set.particleParticle.cohesionEnergyDensity = out.cohesion;
  if (withoutSteady > 0)
    out.notes.push_back(std::to_string(withoutSteady) + " locus/loci had no steady values after the peaks: mu_d = mu_s there");
  out.notes.push_back("wall contacts, restitution and rolling resistance are not measured by the tester: kept from the base set");
  out.set.provenance.measurements.assign(files.begin(), files.end());
  out.set.provenance.objective = "start values from the ring shear tester (mu = tan phi of the loci, k = tau_c)";
  return out;
}

}  // namespace powdertwin::params
