// SPDX-License-Identifier: Apache-2.0
#pragma once
// The Rayleigh time step, paper eq. 17: dt_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766),
// G = E / (2 (1 + nu)). A stable Hertz run uses a fraction of it (LIGGGHTS practice <= 20 %).
namespace powdertwin::dem {

double rayleighTimeStep(double radius, double density, double youngsModulus, double poissonRatio);

}  // namespace powdertwin::dem
