// SPDX-License-Identifier: Apache-2.0
// The speed of the embedded DEM core on the GranuDrum bed (tools/bench/GranuDrumBed.h: 29,000
// spheres of 1.05-1.50 mm, CDT rolling friction on every contact, the drum turning at 45 rpm,
// dt 1e-5 s). Builds and settles the bed (not timed; --settled keeps it as a checkpoint and
// reuses it), then times N rotating steps and prints particle-steps per second.
//
//   bench_granudrum [--steps 2000] [--threads 1] [--settled bed.ptchk] [--write-data bed.data]
//                   [--seed N] [--json]
//
// --write-data writes the settled bed as a LIGGGHTS data file (atom_style granular, the box of
// granudrum.sim's `region domain`), from which tools/bench/granudrum_vs_liggghts.sh runs the
// instrument's own deck.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>

#include "libdem/io/AtomicFile.h"
#include "libdem/scenes/DrumScene.h"
#include "powdertwin/Version.h"
#include "tools/bench/GranuDrumBed.h"

using namespace powdertwin;

namespace {

double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string liggghtsData(const dem::DrumScene& scene) {
  const dem::Snapshot s = scene.sim.snapshot();
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line,
                "PowderTwin %s settled GranuDrum bed, seed %llu\n\n%zu atoms\n2 atom types\n\n"
                "-0.043 0.043 xlo xhi\n-0.001 0.021 ylo yhi\n-0.043 0.043 zlo zhi\n\nAtoms\n\n",
                kVersion, static_cast<unsigned long long>(scene.params.seed), s.position.size());
  out += line;
  for (std::size_t i = 0; i < s.position.size(); ++i) {
    std::snprintf(line, sizeof line, "%zu 1 %.17g %.17g %.17g %.17g %.17g\n", i + 1, 2.0 * s.radius[i],
                  scene.params.density, s.position[i].x(), s.position[i].y(), s.position[i].z());
    out += line;
  }
  out += "\nVelocities\n\n";
  for (std::size_t i = 0; i < s.position.size(); ++i) {
    std::snprintf(line, sizeof line, "%zu %.17g %.17g %.17g %.17g %.17g %.17g\n", i + 1, s.velocity[i].x(),
                  s.velocity[i].y(), s.velocity[i].z(), s.angularVelocity[i].x(), s.angularVelocity[i].y(),
                  s.angularVelocity[i].z());
    out += line;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  long long steps = 2000;
  int threads = 1;
  unsigned long long seed = 32452843ULL;
  std::string settled, writeData;
  bool json = false;
  for (int k = 1; k < argc; ++k) {
    const auto is = [&](const char* flag) { return std::strcmp(argv[k], flag) == 0 && k + 1 < argc; };
    if (is("--steps")) steps = std::atoll(argv[++k]);
    else if (is("--threads")) threads = std::atoi(argv[++k]);
    else if (is("--settled")) settled = argv[++k];
    else if (is("--write-data")) writeData = argv[++k];
    else if (is("--seed")) seed = std::strtoull(argv[++k], nullptr, 10);
    else if (std::strcmp(argv[k], "--json") == 0) json = true;
    else {
      std::fprintf(stderr, "bench_granudrum: unknown or incomplete option '%s' (see the head of bench_granudrum.cpp)\n",
                   argv[k]);
      return 2;
    }
  }
  if (steps < 1 || threads < 1) {
    std::fprintf(stderr, "bench_granudrum: --steps and --threads must be at least 1\n");
    return 2;
  }
  try {
    dem::DrumScene scene = dem::buildDrum(benchbeds::granuDrumBed(threads, seed));
    const std::string tag = std::string("bench_granudrum settled bed: version ") + kVersion + ", seed " +
                            std::to_string(seed);
    if (!settled.empty() && std::filesystem::exists(settled)) {
      if (dem::Simulation::readCheckpointMetadata(settled) != tag) {
        std::fprintf(stderr, "bench_granudrum: %s holds another bed than '%s'\n", settled.c_str(), tag.c_str());
        return 2;
      }
      scene.sim.loadCheckpoint(settled);
    } else {
      if (!json) std::fprintf(stderr, "settling %zu particles (not timed)...\n", scene.sim.particleCount());
      dem::settleDrum(scene);
      if (!settled.empty()) scene.sim.saveCheckpoint(settled, tag);
    }
    if (!writeData.empty()) writeTextAtomically(writeData, liggghtsData(scene));
    dem::startRotation(scene, benchbeds::kGranuDrumRpm);
    scene.sim.prepare();
    const double c0 = processCpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    scene.sim.run(steps);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = processCpuSeconds() - c0;
    const auto n = static_cast<double>(scene.sim.particleCount());
    const double rate = n * static_cast<double>(steps) / seconds;
    const double bytes = static_cast<double>(scene.sim.memoryBytes()) / n;
    if (json) {
      std::printf(
          "{\"particles\": %.0f, \"steps\": %lld, \"threads\": %d, \"seconds\": %.6g, \"cpu_seconds\": %.6g, "
          "\"particle_steps_per_s\": %.6g, \"bytes_per_particle\": %.1f, \"contacts\": %zu, \"kinetic_energy\": %.17g, "
          "\"seed\": %llu, \"version\": \"%s\"}\n",
          n, steps, threads, seconds, cpu, rate, bytes, scene.sim.contactCount(), scene.sim.kineticEnergy(), seed,
          kVersion);
    } else {
      std::printf("particles            %.0f\nsteps                %lld\nthreads              %d\n", n, steps, threads);
      std::printf("seconds              %.3f\nparticle-steps/s     %.4g\ncpu seconds          %.3f\n", seconds, rate, cpu);
      std::printf("memory per particle  %.0f bytes\n", bytes);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_granudrum: %s\n", e.what());
    return 1;
  }
  return 0;
}
