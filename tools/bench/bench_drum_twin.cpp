// SPDX-License-Identifier: Apache-2.0
// The drum twin as a user runs it: the plain model, 1,968 spheres, settle, 1.5 s spin-up and
// 2 s recorded at 25 fps through the virtual camera and the drum analysis. Prints wall seconds
// of one condition on two engine threads, of one condition on one thread, and of three
// conditions (44, 98, 132 rpm) side by side, one per core (twin::runDrumTwins).
// Options of Google Benchmark apply (--benchmark_filter=...); POWDERTWIN_TWIN_SPIN_UP and
// POWDERTWIN_TWIN_RECORD (s) shorten the runs for a quick look. Besides wall time it prints
// cpu_s, the CPU seconds of every thread of the process: on a machine shared with other jobs
// wall time says little, CPU time how much work a run was.
#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "libanalysis/twin/DrumTwinBatch.h"
#include "tools/powdertwin/OpenMpWaitPolicy.h"

using namespace powdertwin;

namespace {

double seconds(const char* variable, double fallback) {
  const char* v = std::getenv(variable);
  return v && *v ? std::stod(v) : fallback;
}

twin::DrumConditions condition(double rpm, int threads) {
  twin::DrumConditions c;
  c.rpm = rpm;
  c.spinUp = seconds("POWDERTWIN_TWIN_SPIN_UP", 1.5);
  c.record = seconds("POWDERTWIN_TWIN_RECORD", 2.0);
  c.threads = threads;
  return c;
}

double processCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return s(u.ru_utime) + s(u.ru_stime);
}

void report(benchmark::State& state, const std::vector<twin::DrumTwinResult>& results, double cpu) {
  double steps = 0;
  for (const auto& r : results) steps += static_cast<double>(r.steps);
  state.counters["cpu_s"] = cpu;
  state.counters["conditions"] = static_cast<double>(results.size());
  state.counters["steps"] = steps;
  state.counters["particles"] = static_cast<double>(results.front().particles);
  state.counters["angle_deg"] = results.front().analysis.angleDeg;
}

void BM_OneCondition(benchmark::State& state) {
  const auto threads = static_cast<int>(state.range(0));
  std::vector<twin::DrumTwinResult> r;
  const double cpu = processCpuSeconds();
  for (auto _ : state) {
    r = {twin::runDrumTwin(params::plainModel(), condition(98, threads), twin::defaultTwinCamera())};
  }
  report(state, r, processCpuSeconds() - cpu);
}
BENCHMARK(BM_OneCondition)->Arg(2)->Arg(1)->ArgName("threads")->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_ThreeConditionsSideBySide(benchmark::State& state) {
  std::vector<twin::DrumTwinJob> jobs;
  for (double rpm : {44.0, 98.0, 132.0}) jobs.push_back({params::plainModel(), condition(rpm, 1), twin::defaultTwinCamera()});
  std::vector<twin::DrumTwinResult> r;
  twin::DrumTwinBatchOptions options;
  options.workers = static_cast<int>(state.range(0));
  const double cpu = processCpuSeconds();
  for (auto _ : state) r = twin::runDrumTwins(jobs, options);
  state.counters["workers"] = twin::drumTwinWorkers(options, jobs.size());
  report(state, r, processCpuSeconds() - cpu);
}
BENCHMARK(BM_ThreeConditionsSideBySide)->Arg(0)->Arg(3)->ArgName("workers")->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

// As `powdertwin sim`: two threads wait passively (the process re-executes itself once with
// OMP_WAIT_POLICY=passive unless a policy is set). Spinning waits on a machine shared with other
// jobs made the two-thread run here 26 times the CPU time of one thread.
int main(int argc, char** argv) {
  powdertwin::cli::preferPassiveOpenMpWait();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
