#pragma once
// One contact, composed from the laws in this folder. The composition is resolved at compile
// time: the pair and wall loops are instantiated once per feature set (rolling resistance on
// or off, cohesion on or off), and each material pair only supplies numbers, so the inner loop
// has no virtual call and no branch on a model it does not use.
#include <cstdint>

#include "libdem/contact/HertzMindlin.h"
#include "libdem/contact/RollingResistance.h"
#include "libdem/contact/SimplifiedJKR.h"
#include "libdem/contact/TangentialHistory.h"
#include "libdem/core/Material.h"
#include "libdem/core/Vec3.h"

namespace powdertwin::dem {

// Geometry and kinematics of a contact between body i (a particle) and body j (a particle or
// a wall). n is the unit normal pointing from j to i.
struct ContactInput {
  Vec3 n;
  double overlap;
  double effRadius;
  double effMass;
  double leverI;           // distance from i's centre to the contact point
  double leverJ;           // same for j (0 for a wall)
  Vec3 relativeVelocity;   // v_i - v_j (for a wall: minus the wall's surface velocity there)
  Vec3 omegaI;
  Vec3 omegaJ;             // zero for a wall
  double cohesionArea;     // A of eq. 16 / the wall area, read only with cohesion on
};

struct ContactHistoryRef {
  Vec3& tangential;
  std::uint8_t& state;
  Vec3* rolling;  // EPSD2 spring torque; null when no pair uses EPSD2
};

struct ContactOutput {
  Vec3 force;    // on i (j gets -force)
  Vec3 torqueI;
  Vec3 torqueJ;
};

template <bool Rolling, bool Cohesion, bool UpdateHistory = true>
inline ContactOutput evaluateContact(const PairCoefficients& c, const ContactInput& in,
                                     ContactHistoryRef h, double dt) {
  const Vec3& n = in.n;
  const Vec3 vc = in.relativeVelocity - (in.leverI * in.omegaI + in.leverJ * in.omegaJ).cross(n);
  const double vn = vc.dot(n);
  const Vec3 vt = vc - vn * n;
  const HertzContact hz = hertzMindlin(c, in.overlap, in.effRadius, in.effMass, vn);
  const double fnAbs = std::fabs(hz.normalForce);
  const Vec3 ft = tangentialForce<UpdateHistory>(h.tangential, h.state, n, vt, dt, hz.tangentialStiffness,
                                                 hz.tangentialDamping, fnAbs, c.staticFriction,
                                                 c.dynamicFriction);
  double fn = hz.normalForce;
  if constexpr (Cohesion) fn -= cohesionForce(c.cohesionEnergyDensity, in.cohesionArea);
  ContactOutput out;
  out.force = fn * n + ft;
  const Vec3 nxft = n.cross(ft);
  out.torqueI = -in.leverI * nxft;
  out.torqueJ = -in.leverJ * nxft;
  if constexpr (Rolling) {
    if (c.rolling != RollingModel::None) {
      Vec3 w = in.omegaI - in.omegaJ;
      w -= w.dot(n) * n;
      Vec3 m;
      if (c.rolling == RollingModel::CDT) {
        m = rollingTorqueCDT(w, c.rollingFriction, in.effRadius, fnAbs);
      } else {
        m = rollingTorqueEPSD2<UpdateHistory>(*h.rolling, n, w, dt, hz.normalStiffness,
                                              c.rollingFriction, in.effRadius, fnAbs);
      }
      out.torqueI += m;
      out.torqueJ -= m;
    }
  }
  return out;
}

}  // namespace powdertwin::dem
