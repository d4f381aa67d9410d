// SPDX-License-Identifier: Apache-2.0
#pragma once
// Coarse graining (paper eq. 18): simulated particles are f = d_sim / d_real times larger.
// Only the radius is scaled; every other parameter is used as given, as LIGGGHTS 3.8 does and as
// the paper did with its table values (same E, nu, rho, e, friction, rolling and cohesion):
//   Hertz-Mindlin + restitution damping: self-similar; contact time grows with f, e unchanged.
//   sliding and rolling friction: dimensionless, unchanged.
//   SJKR cohesion: k (J/m^3) is not scaled. A grows with f^2 and the weight with f^3, so the
//   cohesion-to-weight ratio (Bond number) falls as 1/f; a calibration absorbs it into k.
//   air drag: the force per mass drops as 1/f; the paper compensates with alpha_CG (75-100),
//   a calibrated constant, so no automatic scaling is applied to it.
namespace powdertwin::dem {

struct CoarseGraining {
  double factor = 1.0;

  double radius(double realRadius) const { return factor * realRadius; }
};

}  // namespace powdertwin::dem
