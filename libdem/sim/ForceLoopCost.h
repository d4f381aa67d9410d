// SPDX-License-Identifier: Apache-2.0
#pragma once
// The cost model of the force pass (ForceLoop.cpp), in units of one listed pair of the half
// list: what the threads' split (ThreadBalance.cpp) balances. A particle's own share (summing
// the pair buffers, gravity, air drag, the final kick) costs kParticleCost listed pairs, each
// wall it may reach kWallCost more. Measured on the drum with a profiler.
namespace powdertwin::dem {

inline constexpr double kParticleCost = 1.5;
inline constexpr double kWallCost = 3.0;

}  // namespace powdertwin::dem
