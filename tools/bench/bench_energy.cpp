// SPDX-License-Identifier: Apache-2.0
// The energies of a drum bed after a fixed number of steps, printed to the last digit, so that
// two builds of the DEM core can be compared on the same problem (speed work must not change
// the physics). The settled bed is a checkpoint: made once (by whichever build runs first) and
// loaded by every later run, so both builds start from the same state bit for bit.
//
//   bench_energy [--bed anchor|granudrum] [--length 0.12] [--steps 2000] [--threads 1]
//                [--settled bed.ptchk] [--nudge 1e-15] [--seed N]
//
// --bed anchor: the reference drum of `powdertwin bench drum` (44 rpm); granudrum: the
// GranuDrum bed of bench_granudrum (CDT rolling friction, 45 rpm). --nudge moves particle 0
// by that many metres along x after loading: the round-off sensitivity of the run, against
// which a difference between builds is judged (compare with --nudge -0, which takes the same
// path with no displacement). Uses only libdem's public API, so the same
// source builds against an older tree (tools/bench/energy_vs_build.sh does that).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "libdem/scenes/DrumScene.h"
#include "tools/bench/GranuDrumBed.h"

using namespace powdertwin;

int main(int argc, char** argv) {
  std::string bed = "anchor", settled;
  double length = 0.12, nudge = 0.0;
  long long steps = 2000;
  int threads = 1;
  unsigned long long seed = 32452843ULL;
  for (int k = 1; k < argc; ++k) {
    const auto is = [&](const char* flag) { return std::strcmp(argv[k], flag) == 0 && k + 1 < argc; };
    if (is("--bed")) bed = argv[++k];
    else if (is("--length")) length = std::atof(argv[++k]);
    else if (is("--steps")) steps = std::atoll(argv[++k]);
    else if (is("--threads")) threads = std::atoi(argv[++k]);
    else if (is("--settled")) settled = argv[++k];
    else if (is("--nudge")) nudge = std::atof(argv[++k]);
    else if (is("--seed")) seed = std::strtoull(argv[++k], nullptr, 10);
    else {
      std::fprintf(stderr, "bench_energy: unknown or incomplete option '%s' (see the head of bench_energy.cpp)\n",
                   argv[k]);
      return 2;
    }
  }
  if (bed != "anchor" && bed != "granudrum") {
    std::fprintf(stderr, "bench_energy: --bed must be anchor or granudrum, not '%s'\n", bed.c_str());
    return 2;
  }
  try {
    dem::DrumParameters p;
    double rpm = 44.0;
    if (bed == "granudrum") {
      p = benchbeds::granuDrumBed(threads, seed);
      rpm = benchbeds::kGranuDrumRpm;
    } else {
      p.length = length;
      p.threads = threads;
      p.seed = seed;
    }
    dem::DrumScene scene = dem::buildDrum(p);
    const std::string tag = "bench_energy settled bed: " + bed + " length " + std::to_string(p.length) + " seed " +
                            std::to_string(seed);
    if (!settled.empty() && std::filesystem::exists(settled)) {
      if (dem::Simulation::readCheckpointMetadata(settled) != tag) {
        std::fprintf(stderr, "bench_energy: %s holds another bed than '%s'\n", settled.c_str(), tag.c_str());
        return 2;
      }
      scene.sim.loadCheckpoint(settled);
    } else {
      dem::settleDrum(scene);
      if (!settled.empty()) scene.sim.saveCheckpoint(settled, tag);
    }
    dem::startRotation(scene, rpm);
    if (std::signbit(nudge) || nudge != 0.0) {
      // Through the same path as an unnudged run with --nudge 0 would take (setParticleState
      // rebuilds the list and re-evaluates the forces): only the nudge differs.
      const dem::Snapshot s = scene.sim.snapshot();
      scene.sim.setParticleState(0, s.position[0] + dem::Vec3(nudge, 0.0, 0.0), s.velocity[0], s.angularVelocity[0]);
    }
    scene.sim.run(steps);
    std::printf(
        "{\"bed\": \"%s\", \"particles\": %zu, \"steps\": %lld, \"threads\": %d, \"nudge\": %.3g, "
        "\"kinetic_energy\": %.17g, \"rotational_energy\": %.17g, \"contacts\": %zu}\n",
        bed.c_str(), scene.sim.particleCount(), steps, threads, nudge, scene.sim.kineticEnergy(),
        scene.sim.rotationalEnergy(), scene.sim.contactCount());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_energy: %s\n", e.what());
    return 1;
  }
  return 0;
}
