// SPDX-License-Identifier: Apache-2.0
// Drum video analysis speed: frames per second analysed (decode + drum + bed + measurements)
// next to the pure decode rate of the same H.264 file, for a 400x400 and a 1920x1080 video made
// in a temporary folder by the virtual camera. Target: analysis adds at most 25 % to decoding.
// Both sides decode with OpenCV's defaults (FFmpeg with as many threads as cores); a third
// row analyses with the drum circle given (--drum / --calibration), without the one-off search,
// and the paired rows time the two passes back to back (median of the per-pair ratios).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <unistd.h>
#include <vector>

#include <opencv2/videoio.hpp>

#include "libanalysis/drum/DrumAnalysis.h"
#include "libanalysis/drum/DrumCamera.h"
#include "tools/bench/SyntheticFootage.h"

namespace fs = std::filesystem;
using namespace powdertwin::drum;

namespace {

constexpr int kFrames = 100;
std::map<std::string, double> gDecodeFps, gAnalyseFps, gGivenFps;

fs::path makeVideo(const fs::path& dir, cv::Size size) {
  const fs::path path = dir / ("drum_" + std::to_string(size.width) + "x" + std::to_string(size.height) + ".mp4");
  const DrumCamera cam = powdertwin::benchfootage::camera(size);
  cv::VideoWriter w(path.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), 25.0, size, true);
  if (!w.isOpened()) throw std::runtime_error("cannot write H.264 " + path.string());
  for (int i = 0; i < kFrames; ++i) w.write(powdertwin::benchfootage::frame(cam, i));
  w.release();
  return path;
}

void decodeOnly(benchmark::State& state, const std::string& path) {
  long frames = 0;
  for (auto _ : state) {
    cv::VideoCapture cap(path, cv::CAP_FFMPEG);
    cv::Mat f;
    while (cap.read(f)) {
      benchmark::DoNotOptimize(f.data);
      ++frames;
    }
  }
  state.SetItemsProcessed(frames);
  state.counters["fps"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}

void analyse(benchmark::State& state, const std::string& path, bool drumGiven) {
  DrumAnalysisOptions opt;
  if (drumGiven) opt.drum = analyzeDrum(path, {}).drum;  // found once, outside the timing
  long frames = 0;
  for (auto _ : state) {
    const DrumAnalysis a = analyzeDrum(path, opt);
    benchmark::DoNotOptimize(a.centroidPx);
    frames += a.frames;
  }
  state.SetItemsProcessed(frames);
  state.counters["fps"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}

// Decoding alone and decoding + analysis of the same file, one after the other in every
// iteration; the overhead is the median over iterations of the ratio of the two passes. The
// machine's speed drifts between seconds, which moves two separately timed benchmarks apart
// more than two passes made back to back.
std::map<std::string, double> gPairedOverhead;
std::map<std::string, long> gPairedPasses;

double secondsOf(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void paired(benchmark::State& state, const std::string& label, const std::string& path) {
  std::vector<double> ratios;
  for (auto _ : state) {
    const double decode = secondsOf([&] {
      cv::VideoCapture cap(path, cv::CAP_FFMPEG);
      cv::Mat f;
      while (cap.read(f)) benchmark::DoNotOptimize(f.data);
    });
    const double analyse = secondsOf([&] { benchmark::DoNotOptimize(analyzeDrum(path, {}).centroidPx); });
    state.SetIterationTime(decode + analyse);
    ratios.push_back(analyse / decode);
  }
  std::sort(ratios.begin(), ratios.end());
  const double median = ratios.empty() ? 0.0 : ratios.size() % 2 ? ratios[ratios.size() / 2]
                                                                  : 0.5 * (ratios[ratios.size() / 2 - 1] + ratios[ratios.size() / 2]);
  gPairedOverhead[label] = (median - 1.0) * 100.0;
  gPairedPasses[label] = static_cast<long>(ratios.size());
  state.counters["overhead_pct"] = gPairedOverhead[label];
}

// Collects the fps counters to print the overhead at the end.
class Collect : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      const std::string name = r.benchmark_name();
      const auto it = r.counters.find("fps");
      if (it == r.counters.end()) continue;
      const double fps = it->second.value;  // already a rate after finalisation
      // "decode/400x400/real_time" -> "400x400"
      const std::size_t a = name.find('/') + 1, b = name.find('/', a);
      const std::string label = name.substr(a, b == std::string::npos ? std::string::npos : b - a);
      (name.rfind("decode", 0) == 0 ? gDecodeFps : name.rfind("given", 0) == 0 ? gGivenFps : gAnalyseFps)[label] = fps;
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  const fs::path dir = fs::temp_directory_path() / ("powdertwin_bench_drum_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::vector<std::pair<std::string, std::string>> videos;
  for (const cv::Size s : {cv::Size(400, 400), cv::Size(1920, 1080)})
    videos.emplace_back(std::to_string(s.width) + "x" + std::to_string(s.height), makeVideo(dir, s).string());
  for (const auto& [label, path] : videos) {
    benchmark::RegisterBenchmark(("decode/" + label).c_str(), decodeOnly, path)->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RegisterBenchmark(("analyse/" + label).c_str(), analyse, path, false)->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RegisterBenchmark(("given/" + label).c_str(), analyse, path, true)->Unit(benchmark::kMillisecond)->UseRealTime();
  }
  for (const auto& [label, path] : videos)
    benchmark::RegisterBenchmark(("paired/" + label).c_str(), paired, label, path)
        ->Unit(benchmark::kMillisecond)
        ->UseManualTime()
        ->Iterations(label == "400x400" ? 21 : 7);
  benchmark::Initialize(&argc, argv);
  Collect reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\n%-10s %12s %12s %16s\n", "video", "decode fps", "analyse fps", "analysis adds");
  for (const auto& [label, path] : videos) {
    const double d = gDecodeFps[label], a = gAnalyseFps[label];
    if (d > 0 && a > 0)
      std::printf("%-10s %12.1f %12.1f %15.1f%%   (target <= 25 %%)\n", label.c_str(), d, a, (d / a - 1.0) * 100.0);
  }
  for (const auto& [label, path] : videos) {
    const double d = gDecodeFps[label], g = gGivenFps[label];
    if (d > 0 && g > 0)
      std::printf("%-10s %12.1f %12.1f %15.1f%%   (drum circle given)\n", label.c_str(), d, g, (d / g - 1.0) * 100.0);
  }
  for (const auto& [label, path] : videos)
    if (gPairedPasses.count(label))
      std::printf("%-10s analysis adds %.1f %% (median of %ld back-to-back decode / decode+analysis pairs)\n",
                  label.c_str(), gPairedOverhead[label], gPairedPasses[label]);
  benchmark::Shutdown();
  fs::remove_all(dir);
  return 0;
}
