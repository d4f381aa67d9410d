// SPDX-License-Identifier: Apache-2.0
// What the GranuDrum calibration's bed reuse saves (DrumBeds.h), at reduced size: the sequence of
// drum simulations a calibration runs (the first simulation at 15 and 45 rpm, CANDIDATES more at
// each, then the four speeds with the calibrated set, 10 and 30 rpm held out), on one thread,
// under three policies:
//   per-speed  each speed fills and settles its own drum; a held-out speed runs the whole protocol
//              from a fresh fill (what the calibration did before one settled bed was shared);
//   shared     one settled bed for every speed; held-out speeds still from it, whole spin-up;
//   nearest    one settled bed; held-out speeds from the nearest fitted speed's steady bed (today).
// Every policy starts from a fresh folder of beds. Prints per policy the particle-steps (settling,
// runs), the process CPU seconds, and the differences. Particle-steps are exact and do not depend
// on the machine's load; CPU seconds do, a little (note the load printed beside them).
//
//   bench_bed_reuse [--particles 1000] [--candidates 2] [--spin-up 0.5] [--record 0.1] [--reuse 0.15]
//                   [--dt 2.5e-5] [--json]
#include <stdlib.h>

#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "libanalysis/calibration/Condition.h"
#include "libanalysis/params/ParameterNames.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libanalysis/twin/Instrument.h"
#include "powdertwin/Version.h"

using namespace powdertwin;
using namespace powdertwin::calibration;
namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(POWDERTWIN_SOURCE_DIR) / "data" / "granudrum";

double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string load() {
  std::ifstream in("/proc/loadavg");
  std::string a;
  in >> a;
  return a;
}

struct Options {
  long particles = 1000;
  int candidates = 2;
  double spinUp = 0.5, record = 0.1, reuse = 0.15, dt = 2.5e-5;
  bool json = false;
};

params::ParameterSet candidate(const params::ParameterSet& start, double mu, double mur) {
  return params::withParameters(start, {{"static_friction", mu}, {"dynamic_friction", mu}, {"wall_friction", mu},
                                        {"wall_dynamic_friction", mu}, {"end_wall_friction", mu},
                                        {"end_wall_dynamic_friction", mu}, {"rolling_friction", mur},
                                        {"wall_rolling_friction", mur}, {"end_wall_rolling_friction", mur}});
}

nlohmann::json runPolicy(const std::string& policy, const params::ParameterSet& start, const Options& o) {
  std::string pattern = (fs::temp_directory_path() / "powdertwin-bench-bed-reuse-XXXXXX").string();
  const fs::path folder = mkdtemp(pattern.data());
  twin::DrumConditions c = twin::withInstrument({}, twin::instrument("granudrum"));
  c.particles = o.particles;
  c.spinUp = o.spinUp;
  c.record = o.record;
  c.fps = 100;
  c.timeStep = o.dt;
  c.settleTime = 0.3;
  const bool shared = policy != "per-speed";
  auto beds = std::make_shared<DrumBeds>(folder / "shared", 1);
  const auto store = [&](int rpm) {
    return shared ? beds : std::make_shared<DrumBeds>(folder / std::to_string(rpm), 1);
  };
  const auto photo = [&](int rpm, std::vector<double> from) {
    return std::make_shared<DrumCondition>(kData / ("gd_nature_" + std::to_string(rpm) + "rpm_averaged.bmp"), rpm, c,
                                           exchange::Backend{}, o.reuse, store(rpm), std::move(from));
  };
  const auto at15 = photo(15, {}), at45 = photo(45, {});
  const std::vector<double> fitted = policy == "nearest" ? std::vector<double>{15, 45} : std::vector<double>{};
  // Held-out speeds share the fitted speeds' store (per-speed: their own, as a fresh fill).
  const auto at10 = photo(10, fitted), at30 = photo(30, fitted);
  double runSteps = 0.0, settle = 0.0;
  int recordings = 0, simulations = 0;
  nlohmann::json runs = nlohmann::json::array();
  const double c0 = cpuSeconds();
  const auto simulate = [&](const DrumCondition& d, const params::ParameterSet& set, const std::string& what) {
    const Simulated s = d.simulate(set, 1, nullptr);
    const double n = s.detail.value("particles", 0.0);
    runSteps += n * s.detail["steps"]["total"].get<double>();
    recordings += s.detail.value("recordings", 1);
    ++simulations;
    runs.push_back({{"run", what},
                    {"started_from", s.detail["started_from"]},
                    {"steps", s.detail["steps"]},
                    {"recordings", s.detail["recordings"]}});
  };
  // The calibration: the start set at both speeds first, then the candidates.
  for (int k = 0; k <= o.candidates; ++k) {
    const params::ParameterSet set = candidate(start, 0.6 - 0.1 * k, 0.5 - 0.08 * k);
    simulate(*at15, set, "candidate " + std::to_string(k) + " at 15 rpm");
    simulate(*at45, set, "candidate " + std::to_string(k) + " at 45 rpm");
  }
  // The four speeds with the calibrated set.
  const params::ParameterSet calibrated = candidate(start, 0.45, 0.35);
  for (const auto& [d, what] : {std::pair{at15, "15 rpm (fitted)"}, std::pair{at45, "45 rpm (fitted)"},
                                std::pair{at10, "10 rpm (held out)"}, std::pair{at30, "30 rpm (held out)"}})
    simulate(*d, calibrated, std::string("calibrated set, ") + what);
  const double cpu = cpuSeconds() - c0;
  if (shared) {
    settle = beds->settlingParticleSteps();
  } else {
    for (const auto& d : {at15, at45, at10, at30}) settle += d->beds()->settlingParticleSteps();
  }
  fs::remove_all(folder);
  return {{"policy", policy},       {"simulations", simulations},     {"recordings", recordings},
          {"settling_particle_steps", settle}, {"run_particle_steps", runSteps},
          {"particle_steps", settle + runSteps}, {"cpu_seconds", cpu}, {"load", load()}, {"runs", runs}};
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int k = 1; k < argc; ++k) {
    const auto is = [&](const char* flag) { return std::strcmp(argv[k], flag) == 0 && k + 1 < argc; };
    if (is("--particles")) o.particles = std::atol(argv[++k]);
    else if (is("--candidates")) o.candidates = std::atoi(argv[++k]);
    else if (is("--spin-up")) o.spinUp = std::atof(argv[++k]);
    else if (is("--record")) o.record = std::atof(argv[++k]);
    else if (is("--reuse")) o.reuse = std::atof(argv[++k]);
    else if (is("--dt")) o.dt = std::atof(argv[++k]);
    else if (std::strcmp(argv[k], "--json") == 0) o.json = true;
    else {
      std::fprintf(stderr, "bench_bed_reuse: unknown or incomplete option '%s' (see the head of bench_bed_reuse.cpp)\n",
                   argv[k]);
      return 2;
    }
  }
  try {
    // The bundled start set with particles three times the measured size, as the reduced pipeline.
    params::ParameterSet start = params::readParameterSet(kData / "mcc-start.json");
    for (auto& s : start.particles.sizes) s.diameter *= 3.0;
    nlohmann::json all = nlohmann::json::array();
    for (const char* policy : {"per-speed", "shared", "nearest"}) all.push_back(runPolicy(policy, start, o));
    if (o.json) {
      std::printf("%s\n", nlohmann::json{{"policies", all}, {"version", kVersion}, {"particles", o.particles}}.dump(2).c_str());
      return 0;
    }
    std::printf("GranuDrum bed reuse at %ld particles (3x size), %d candidates, spin-up %g s, record %g s, reuse %g s\n",
                o.particles, o.candidates, o.spinUp, o.record, o.reuse);
    std::printf("%-10s %6s %10s %16s %16s %16s %10s %6s\n", "policy", "sims", "recordings", "settling p-steps",
                "run p-steps", "total p-steps", "cpu s", "load");
    for (const auto& p : all)
      std::printf("%-10s %6d %10d %16.4g %16.4g %16.4g %10.2f %6s\n", p["policy"].get<std::string>().c_str(),
                  p["simulations"].get<int>(), p["recordings"].get<int>(), p["settling_particle_steps"].get<double>(),
                  p["run_particle_steps"].get<double>(), p["particle_steps"].get<double>(),
                  p["cpu_seconds"].get<double>(), p["load"].get<std::string>().c_str());
    const double base = all[0]["particle_steps"], baseCpu = all[0]["cpu_seconds"];
    for (std::size_t k = 1; k < all.size(); ++k)
      std::printf("%s saves %.1f %% of the particle-steps and %.1f %% of the CPU time of per-speed\n",
                  all[k]["policy"].get<std::string>().c_str(), 100.0 * (1.0 - all[k]["particle_steps"].get<double>() / base),
                  100.0 * (1.0 - all[k]["cpu_seconds"].get<double>() / baseCpu));
    for (const auto& p : all) {
      std::printf("%s:\n", p["policy"].get<std::string>().c_str());
      for (const auto& r : p["runs"])
        std::printf("  %-36s from %-20s spin-up %6lld steps, %lld in all, %d recording(s)\n",
                    r["run"].get<std::string>().c_str(), r["started_from"].get<std::string>().c_str(),
                    r["steps"]["spin_up"].get<long long>(), r["steps"]["total"].get<long long>(), r["recordings"].get<int>());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_bed_reuse: %s\n", e.what());
    return 1;
  }
  return 0;
}
