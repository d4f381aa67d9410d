// SPDX-License-Identifier: Apache-2.0
#pragma once
// One contact, composed from the laws in this folder. The composition is resolved at compile
// time: the pair and wall loops are instantiated once per feature set (rolling resistance on
// or off, cohesion on or off), and each material pair only supplies numbers, so the inner loop
// has no virtual call and no branch on a model it does not use. The law is a pure function of
// the contact and its history; the caller decides whether to keep the new history.
#include "libdem/contact/ContactVector.h"
#include "libdem/contact/HertzMindlin.h"
#include "libdem/contact/RollingResistance.h"
#include "libdem/contact/SimplifiedJKR.h"
#include "libdem/contact/TangentialHistory.h"
#include "libdem/core/Material.h"

namespace powdertwin::dem {

// Geometry and kinematics of a contact between body i (a particle) and body j (a particle or
// a wall). n is the unit normal pointing from j to i.
struct ContactInput {
  CVec3 n;
  double overlap;
  double effRadius;
  double effMass;
  double leverI;           // distance from i's centre to the contact point, r_i - delta/2
  double leverJ;           // same for j (0 for a wall)
  CVec3 relativeVelocity;  // v_i - v_j (for a wall: minus the wall's surface velocity there)
  CVec3 omegaI;
  CVec3 omegaJ;            // zero for a wall
  double cohesionArea;     // A of eq. 16 / the wall area, read only with cohesion on
  // Factor on w in the EPSD2 spring increment: 1 for a pair; at a wall (r - delta/2) / (r - delta),
  // the contact lever over the centre distance, as LIGGGHTS 3.8 scales the spin it hands to its
  // wall rolling models (CDT only takes the direction).
  double rollingSpinScale;
};

// What a contact remembers from one step to the next (all zero for a new contact).
struct ContactHistory {
  CVec3 tangential;    // tangential spring displacement
  bool sliding;        // dynamic friction applies
  CVec3 rolling;       // EPSD2 spring torque
};

struct ContactOutput {
  CVec3 force;    // on i (j gets -force)
  CVec3 torqueI;
  CVec3 torqueJ;
  ContactHistory next;
};

inline RollingModel rollingModel(const PairCoefficients& c) { return c.rolling; }

// Pair: PairCoefficients, or any type with the same members and a rollingModel() overload (the
// batched pair loop passes plain doubles from its lanes).
// Advance = false evaluates the forces of a state without stepping it (after a set-up or a
// change of state): the tangential spring is then taken as it is, not advanced by v_t dt, while
// the EPSD2 increment is still applied (LIGGGHTS' set-up pass does the same).
template <bool Rolling, bool Cohesion, bool Advance = true, class Pair = PairCoefficients>
inline ContactOutput evaluateContact(const Pair& c, const ContactInput& in, const ContactHistory& h, double dt) {
  const CVec3 n = in.n;
  const CVec3 vc = in.relativeVelocity - cross(in.leverI * in.omegaI + in.leverJ * in.omegaJ, n);
  const double vn = dot(vc, n);
  const CVec3 vt = vc - vn * n;
  const HertzContact hz = hertzMindlin(c, in.overlap, in.effRadius, in.effMass, vn);
  const double fnAbs = std::fabs(hz.normalForce);
  const TangentialResult t = tangentialForce(h.tangential, h.sliding, n, vt, Advance ? dt : 0.0, hz.tangentialStiffness,
                                             hz.tangentialDamping, fnAbs, c.staticFriction, c.dynamicFriction);
  double fn = hz.normalForce;
  if constexpr (Cohesion) fn -= cohesionForce(c.cohesionEnergyDensity, in.cohesionArea);
  ContactOutput out;
  out.force = fn * n + t.force;
  const CVec3 nxft = cross(n, t.force);
  out.torqueI = -in.leverI * nxft;
  out.torqueJ = -in.leverJ * nxft;
  out.next = {t.spring, t.sliding, h.rolling};
  if constexpr (Rolling) {
    const CVec3 w = in.omegaI - in.omegaJ;
    CVec3 m;
    if (rollingModel(c) == RollingModel::CDT) {
      m = rollingTorqueCDT(w, n, c.rollingFriction, in.effRadius, hz.normalStiffness * in.overlap);
    } else if (rollingModel(c) == RollingModel::EPSD2) {
      m = rollingTorqueEPSD2(h.rolling, n, in.rollingSpinScale * w, dt, hz.tangentialStiffness, c.rollingFriction,
                             in.effRadius, fnAbs);
      out.next.rolling = m;
    }
    out.torqueI = out.torqueI + m;
    out.torqueJ = out.torqueJ - m;
  }
  return out;
}

}  // namespace powdertwin::dem
