// SPDX-License-Identifier: Apache-2.0
// Evaluating 1,000 shear-test exports: read (decode, detect the dialect, parse), segment,
// fit the locus, construct both Mohr circles. Prints files per second, from memory and from
// files in a temporary folder.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "libanalysis/shear/ShearEvaluation.h"
#include "libanalysis/shear/ShearExportReader.h"
#include "libanalysis/shear/ShearExportWriter.h"
#include "libanalysis/shear/SyntheticShearTest.h"

using namespace powdertwin::shear;
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kExports = 1000;

// 1,000 virtual tests: random consolidation, friction angle and ffc, the four dialects in turn.
const std::vector<std::string>& exports() {
  static const std::vector<std::string> texts = [] {
    std::vector<std::string> out;
    std::mt19937_64 rng(1234);
    std::uniform_real_distribution<double> stress(2e3, 20e3), phi(25, 40), ffc(3, 12);
    const ExportStyle styles[] = {germanSemicolonStyle(), englishTabStyle(), commaKpaMinutesStyle(), forceColumnsStyle()};
    for (std::size_t i = 0; i < kExports; ++i) {
      const LocusTruth t = locusFromFlowability(stress(rng), phi(rng), ffc(rng));
      ShearSeries s = synthesizeShearTest({t}, SynthesisOptions{}, rng());
      s.metadata.sample = "bench";
      s.metadata.shearArea = 24e-4;
      out.push_back(writeShearSeries(s, styles[i % 4]));
    }
    return out;
  }();
  return texts;
}

void BM_EvaluateExportsInMemory(benchmark::State& state) {
  const auto& texts = exports();
  std::size_t loci = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < texts.size(); ++i) {
      const auto evaluated = evaluateShearExport(parseShearExport(texts[i], "bench.txt"));
      loci += evaluated.size();
      benchmark::DoNotOptimize(evaluated.front().result.ffc);
    }
  }
  state.counters["files/s"] = benchmark::Counter(static_cast<double>(texts.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["loci"] = static_cast<double>(loci) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_EvaluateExportsInMemory)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_EvaluateExportsFromFiles(benchmark::State& state) {
  const auto& texts = exports();
  const fs::path dir = fs::temp_directory_path() / "powdertwin_bench_shear";
  fs::create_directories(dir);
  std::vector<fs::path> files;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    files.push_back(dir / ("export_" + std::to_string(i) + ".txt"));
    std::ofstream(files.back(), std::ios::binary) << texts[i];
  }
  for (auto _ : state) {
    for (const auto& f : files) {
      const auto evaluated = evaluateShearExport(readShearExport(f));
      benchmark::DoNotOptimize(evaluated.front().result.sigma1);
    }
  }
  state.counters["files/s"] = benchmark::Counter(static_cast<double>(files.size()), benchmark::Counter::kIsIterationInvariantRate);
  fs::remove_all(dir);
}
BENCHMARK(BM_EvaluateExportsFromFiles)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
