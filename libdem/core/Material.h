// SPDX-License-Identifier: Apache-2.0
#pragma once
// Materials (bulk elastic properties) and the contact properties of each pair of materials.
// A particle type and every wall carry a material index; the table resolves every pair once
// into PairCoefficients so the contact loop only reads numbers.
#include <cstdint>
#include <string>
#include <vector>

namespace powdertwin::dem {

struct Material {
  std::string name;
  double youngsModulus = 5e6;  // Pa
  double poissonRatio = 0.3;
  double density = 4700.0;     // kg/m^3 (unused for walls)
};

enum class RollingModel : std::uint8_t { None, CDT, EPSD2 };

// What the user states for one pair of materials.
struct PairProperties {
  double restitution = 0.5;
  double staticFriction = 0.5;   // mu_s: stick limit
  double dynamicFriction = 0.5;  // mu_d: sliding force
  double rollingFriction = 0.0;  // mu_r (dimensionless, times R* |Fn| gives the torque cap)
  RollingModel rolling = RollingModel::None;
  double cohesionEnergyDensity = 0.0;  // J/m^3, simplified JKR (0 = off)
};

// Throws ParameterError when a value is out of range; messages start with `who` ("drum:
// particle-particle ").
void validate(const PairProperties& p, const std::string& who);

// Everything the contact laws need for one material pair, computed once.
struct PairCoefficients {
  double effectiveYoung = 0.0;  // Y*, eq. 11
  double effectiveShear = 0.0;  // G*, eq. 12
  double dampingFactor = 0.0;   // 2 sqrt(5/6) |beta|, beta from eq. 10
  double tangentialDampingRatio = 0.0;  // gamma_t / gamma_n = sqrt(St / Sn) = sqrt(4 G* / Y*)
  double staticFriction = 0.0;
  double dynamicFriction = 0.0;
  double rollingFriction = 0.0;
  RollingModel rolling = RollingModel::None;
  double cohesionEnergyDensity = 0.0;
};

// Y* and G* as the paper's eqs. 11-12 (the LIGGGHTS definitions).
double effectiveYoungModulus(const Material& a, const Material& b);
double effectiveShearModulus(const Material& a, const Material& b);
// beta of eq. 10; restitution must lie in (0, 1].
double restitutionBeta(double restitution);
PairCoefficients resolvePair(const Material& a, const Material& b, const PairProperties& p);

class MaterialTable {
 public:
  // Returns the new material's index.
  int add(const Material& m);
  // Sets the properties for the (symmetric) pair; every pair must be set before use.
  void setPair(int a, int b, const PairProperties& p);
  // Sets the same properties for every pair not yet set.
  void setDefaultPair(const PairProperties& p);

  int size() const { return static_cast<int>(materials_.size()); }
  const Material& material(int i) const { return materials_.at(static_cast<std::size_t>(i)); }
  const PairProperties& pair(int a, int b) const;
  bool hasPair(int a, int b) const;
  // Validates every material and pair (throws ParameterError naming the offender) and returns
  // the resolved coefficients as a size() x size() row-major matrix.
  std::vector<PairCoefficients> resolve() const;

 private:
  std::vector<Material> materials_;
  std::vector<PairProperties> pairs_;
  std::vector<std::uint8_t> set_;
  void grow();
};

}  // namespace powdertwin::dem
