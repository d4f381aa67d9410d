// SPDX-License-Identifier: Apache-2.0
// powdertwin bench drum: the speed of the embedded DEM core on the reference drum.
// Builds and settles the drum (not timed), then times N rotating steps.
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "libdem/io/AtomicFile.h"
#include "libdem/scenes/DrumScene.h"
#include "powdertwin/Version.h"
#include "tools/powdertwin/Commands.h"
#include "tools/powdertwin/OpenMpWaitPolicy.h"

namespace powdertwin::cli {
namespace {

// CPU time of the whole process: on a shared machine it shows what the cores really did.
double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct BenchDrumOptions {
  double length = 0.12;
  long long steps = 5000;
  int threads = 1;
  double rpm = 44.0;
  unsigned long long seed = 32452843ULL;
  bool json = false;
  std::string writeData;  // settled bed as a LAMMPS/LIGGGHTS data file
  std::string settled;    // checkpoint of the settled bed, reused when it exists
};

// The settled bed in the data-file format LAMMPS (atom_style sphere) and LIGGGHTS (atom_style
// granular) both read, so the reference engines start from exactly our state. Types: 1 particle;
// 2 and 3 are the wall types of the reference decks.
std::string settledDataFile(const dem::DrumScene& scene) {
  const dem::Snapshot s = scene.sim.snapshot();
  const auto& p = scene.params;
  const double pad = 0.0015;
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line,
                "PowderTwin %s settled drum bed, R %.6g m, L %.6g m, seed %llu\n\n%zu atoms\n3 atom types\n\n"
                "%.6g %.6g xlo xhi\n%.6g %.6g ylo yhi\n%.6g %.6g zlo zhi\n\nAtoms\n\n",
                kVersion, p.radius, p.length, static_cast<unsigned long long>(p.seed), s.position.size(),
                -(p.radius + pad), p.radius + pad, -pad, p.length + pad, -(p.radius + pad), p.radius + pad);
  out += line;
  for (std::size_t i = 0; i < s.position.size(); ++i) {
    std::snprintf(line, sizeof line, "%zu 1 %.17g %.17g %.17g %.17g %.17g\n", i + 1, 2.0 * s.radius[i], p.density,
                  s.position[i].x(), s.position[i].y(), s.position[i].z());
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

// Settling takes longer than the timed run: with --settled the settled bed is kept as a
// checkpoint and reused by later runs of the same drum (same version, length and seed).
void settleOrReuse(dem::DrumScene& scene, const BenchDrumOptions& o) {
  char tag[160];
  std::snprintf(tag, sizeof tag, "bench drum settled bed: version %s, length %.9g m, seed %llu", kVersion, o.length,
                o.seed);
  if (!o.settled.empty() && std::filesystem::exists(o.settled)) {
    const std::string found = dem::Simulation::readCheckpointMetadata(o.settled);
    if (found != tag)
      throw std::invalid_argument(o.settled + ": holds '" + found + "', not the bed this run needs ('" + tag +
                                  "'); delete it or name another file");
    scene.sim.loadCheckpoint(o.settled);
    return;
  }
  if (!o.json) std::fprintf(stderr, "settling %lld particles (not timed)...\n", static_cast<long long>(scene.sim.particleCount()));
  dem::settleDrum(scene);
  if (!o.settled.empty()) scene.sim.saveCheckpoint(o.settled, tag);
}

void runBenchDrum(const BenchDrumOptions& o) {
  if (o.threads > 1) preferPassiveOpenMpWait();
  if (o.steps < 1) throw std::invalid_argument("--steps must be at least 1");
  dem::DrumParameters p;
  p.length = o.length;
  p.threads = o.threads;
  p.seed = o.seed;
  dem::DrumScene scene = dem::buildDrum(p);
  settleOrReuse(scene, o);
  if (!o.writeData.empty()) writeTextAtomically(o.writeData, settledDataFile(scene));
  dem::startRotation(scene, o.rpm);
  scene.sim.prepare();
  const std::size_t buildsBefore = scene.sim.neighbourBuilds();
  const double c0 = processCpuSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  scene.sim.run(o.steps);
  const auto t1 = std::chrono::steady_clock::now();
  const double cpuSeconds = processCpuSeconds() - c0;
  const double seconds = std::chrono::duration<double>(t1 - t0).count();
  const auto n = static_cast<double>(scene.sim.particleCount());
  const double rate = n * static_cast<double>(o.steps) / seconds;
  const double bytesPerParticle = static_cast<double>(scene.sim.memoryBytes()) / n;
  const auto builds = scene.sim.neighbourBuilds() - buildsBefore;
  const double ke = scene.sim.kineticEnergy();
  if (o.json) {
    std::printf(
        "{\"particles\": %lld, \"steps\": %lld, \"seconds\": %.6g, \"particle_steps_per_s\": %.6g, "
        "\"cpu_seconds\": %.6g, \"threads\": %d, \"length\": %.6g, \"rpm\": %.6g, \"seed\": %llu, \"bytes_per_particle\": %.1f, "
        "\"neighbour_builds\": %zu, \"kinetic_energy\": %.8g, \"version\": \"%s\"}\n",
        static_cast<long long>(n), o.steps, seconds, rate, cpuSeconds, o.threads, o.length, o.rpm, o.seed, bytesPerParticle,
        builds, ke, kVersion);
  } else {
    std::printf("particles            %lld\n", static_cast<long long>(n));
    std::printf("steps                %lld\n", o.steps);
    std::printf("threads              %d\n", o.threads);
    std::printf("seconds              %.3f\n", seconds);
    std::printf("particle-steps/s     %.4g\n", rate);
    std::printf("cpu seconds          %.3f (all threads)\n", cpuSeconds);
    std::printf("memory per particle  %.0f bytes\n", bytesPerParticle);
    std::printf("neighbour builds     %zu\n", builds);
    std::printf("kinetic energy       %.6g J\n", ke);
  }
}

}  // namespace

void addBenchCommands(CLI::App& app) {
  auto* group = app.add_subcommand("bench", "Speed benchmarks of the embedded DEM core");
  group->require_subcommand(1);
  auto opts = std::make_shared<BenchDrumOptions>();
  auto* drum = group->add_subcommand(
      "drum", "Time the reference rotating drum (R 27 mm, d 2 mm, 50 % fill, 44 rpm, dt 2e-5 s)");
  drum->add_option("--length", opts->length, "axial length of the drum in m (0.12 gives 19,683 particles)")
      ->capture_default_str();
  drum->add_option("--steps", opts->steps, "timed rotating steps")->capture_default_str();
  drum->add_option("--threads", opts->threads, "OpenMP threads")->capture_default_str();
  drum->add_option("--rpm", opts->rpm, "drum speed in rev/min")->capture_default_str();
  drum->add_option("--seed", opts->seed, "seed of the particle placement")->capture_default_str();
  drum->add_option("--write-data", opts->writeData,
                   "also write the settled bed as a LAMMPS/LIGGGHTS data file (for the reference decks)");
  drum->add_option("--settled", opts->settled,
                   "checkpoint of the settled bed: written after settling, or loaded instead of settling when it exists");
  drum->add_flag("--json", opts->json, "print one JSON object (particles, steps, seconds, particle_steps_per_s, ...)");
  drum->callback([opts] { runBenchDrum(*opts); });
}

}  // namespace powdertwin::cli
