// SPDX-License-Identifier: Apache-2.0
#include "libdem/core/Material.h"

#include <cmath>
#include <numbers>

#include "libdem/core/Errors.h"

namespace powdertwin::dem {

double effectiveYoungModulus(const Material& a, const Material& b) {
  const double inv = (1.0 - a.poissonRatio * a.poissonRatio) / a.youngsModulus +
                     (1.0 - b.poissonRatio * b.poissonRatio) / b.youngsModulus;
  return 1.0 / inv;
}

double effectiveShearModulus(const Material& a, const Material& b) {
  const double inv = 2.0 * (2.0 - a.poissonRatio) * (1.0 + a.poissonRatio) / a.youngsModulus +
                     2.0 * (2.0 - b.poissonRatio) * (1.0 + b.poissonRatio) / b.youngsModulus;
  return 1.0 / inv;
}

double restitutionBeta(double e) {
  const double l = std::log(e);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

PairCoefficients resolvePair(const Material& a, const Material& b, const PairProperties& p) {
  PairCoefficients c;
  c.effectiveYoung = effectiveYoungModulus(a, b);
  c.effectiveShear = effectiveShearModulus(a, b);
  c.dampingFactor = 2.0 * std::sqrt(5.0 / 6.0) * std::fabs(restitutionBeta(p.restitution));
  c.tangentialDampingRatio = std::sqrt(4.0 * c.effectiveShear / c.effectiveYoung);
  c.staticFriction = p.staticFriction;
  c.dynamicFriction = p.dynamicFriction;
  c.rollingFriction = p.rollingFriction;
  c.rolling = p.rollingFriction > 0.0 ? p.rolling : RollingModel::None;
  c.cohesionEnergyDensity = p.cohesionEnergyDensity;
  return c;
}

void MaterialTable::grow() {
  const std::size_t n = materials_.size();
  std::vector<PairProperties> pairs(n * n);
  std::vector<std::uint8_t> set(n * n, 0);
  const std::size_t old = n - 1;
  for (std::size_t i = 0; i < old; ++i)
    for (std::size_t j = 0; j < old; ++j) {
      pairs[i * n + j] = pairs_[i * old + j];
      set[i * n + j] = set_[i * old + j];
    }
  pairs_ = std::move(pairs);
  set_ = std::move(set);
}

int MaterialTable::add(const Material& m) {
  materials_.push_back(m);
  grow();
  return size() - 1;
}

void MaterialTable::setPair(int a, int b, const PairProperties& p) {
  if (a < 0 || b < 0 || a >= size() || b >= size())
    throw ParameterError("material pair (" + std::to_string(a) + ", " + std::to_string(b) +
                         ") refers to a material that does not exist");
  const auto n = static_cast<std::size_t>(size());
  pairs_[static_cast<std::size_t>(a) * n + static_cast<std::size_t>(b)] = p;
  pairs_[static_cast<std::size_t>(b) * n + static_cast<std::size_t>(a)] = p;
  set_[static_cast<std::size_t>(a) * n + static_cast<std::size_t>(b)] = 1;
  set_[static_cast<std::size_t>(b) * n + static_cast<std::size_t>(a)] = 1;
}

void MaterialTable::setDefaultPair(const PairProperties& p) {
  for (int a = 0; a < size(); ++a)
    for (int b = a; b < size(); ++b)
      if (!hasPair(a, b)) setPair(a, b, p);
}

bool MaterialTable::hasPair(int a, int b) const {
  const auto n = static_cast<std::size_t>(size());
  return set_.at(static_cast<std::size_t>(a) * n + static_cast<std::size_t>(b)) != 0;
}

const PairProperties& MaterialTable::pair(int a, int b) const {
  const auto n = static_cast<std::size_t>(size());
  return pairs_.at(static_cast<std::size_t>(a) * n + static_cast<std::size_t>(b));
}

namespace {
void check(bool ok, const std::string& what) {
  if (!ok) throw ParameterError(what);
}
}  // namespace

void validate(const PairProperties& p, const std::string& who) {
  check(std::isfinite(p.restitution) && p.restitution > 0.0 && p.restitution <= 1.0,
        who + "restitution must lie in (0, 1]");
  check(std::isfinite(p.staticFriction) && p.staticFriction >= 0.0, who + "static friction must be >= 0");
  check(std::isfinite(p.dynamicFriction) && p.dynamicFriction >= 0.0, who + "dynamic friction must be >= 0");
  check(p.dynamicFriction <= p.staticFriction, who + "dynamic friction must not exceed static friction");
  check(std::isfinite(p.rollingFriction) && p.rollingFriction >= 0.0, who + "rolling friction must be >= 0");
  check(std::isfinite(p.cohesionEnergyDensity) && p.cohesionEnergyDensity >= 0.0,
        who + "cohesion energy density must be >= 0 (J/m^3)");
}

std::vector<PairCoefficients> MaterialTable::resolve() const {
  for (const auto& m : materials_) {
    const std::string who = "material '" + m.name + "': ";
    check(std::isfinite(m.youngsModulus) && m.youngsModulus > 0.0,
          who + "Young's modulus must be a positive number of Pa");
    check(std::isfinite(m.poissonRatio) && m.poissonRatio > -1.0 && m.poissonRatio < 0.5,
          who + "Poisson ratio must lie in (-1, 0.5)");
    check(std::isfinite(m.density) && m.density > 0.0, who + "density must be positive (kg/m^3)");
  }
  const auto n = static_cast<std::size_t>(size());
  std::vector<PairCoefficients> out(n * n);
  for (int a = 0; a < size(); ++a)
    for (int b = 0; b < size(); ++b) {
      const std::string who = "material pair '" + material(a).name + "'-'" + material(b).name + "': ";
      check(hasPair(a, b), who + "no contact properties given");
      const PairProperties& p = pair(a, b);
      validate(p, who);
      out[static_cast<std::size_t>(a) * n + static_cast<std::size_t>(b)] =
          resolvePair(material(a), material(b), p);
    }
  return out;
}

}  // namespace powdertwin::dem
