// SPDX-License-Identifier: Apache-2.0
#pragma once
// OpenMP threads that wait at a barrier spin by default. On a machine shared with other jobs
// the spinning thread takes the core its partner needs, and a two-thread DEM run becomes
// several times slower than one thread. The wait policy is read once when the OpenMP runtime
// loads, so a multi-threaded run re-executes itself once with OMP_WAIT_POLICY=passive unless
// the user has chosen a policy.
namespace powdertwin::cli {

void preferPassiveOpenMpWait();

}  // namespace powdertwin::cli
