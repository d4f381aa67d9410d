#pragma once
// Coarse graining (paper eq. 18): simulated particles are f = d_sim / d_real times larger.
// How each law carries over (same E, nu, rho, e, friction coefficients):
//   Hertz-Mindlin + restitution damping: self-similar; contact time grows with f, e unchanged.
//   sliding and rolling friction: dimensionless, unchanged.
//   SJKR cohesion: A ~ f^2 against weight ~ f^3, so k_sim = f k_real keeps the Bond number.
//   air drag: the force per mass drops as 1/f; the paper compensates with alpha_CG (75-100),
//   a calibrated constant, so no automatic scaling is applied to it.
namespace powdertwin::dem {

struct CoarseGraining {
  double factor = 1.0;

  double radius(double realRadius) const { return factor * realRadius; }
  double cohesionEnergyDensity(double realValue) const { return factor * realValue; }
};

}  // namespace powdertwin::dem
