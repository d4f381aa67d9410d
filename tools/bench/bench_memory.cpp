// SPDX-License-Identifier: Apache-2.0
// Peak memory of the command-line program on large inputs: a ring shear export of about 200 MB
// and a ten-minute 1920x1080 drum video, both made here in a temporary folder. Each is processed
// by `powdertwin` in a child process, whose peak resident set (wait4's ru_maxrss) is printed
// with its wall time. Target: under 200 MB for either.
//
//   bench_memory [--shear-mb 200] [--video-minutes 10] [--keep DIR] [--skip-shear] [--skip-video]
// --keep DIR keeps the inputs there, and takes them from there when they are present already.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "libanalysis/drum/VideoFileWriter.h"
#include "libanalysis/shear/ShearExportWriter.h"
#include "libanalysis/shear/SyntheticShearTest.h"
#include "tools/bench/SyntheticFootage.h"

extern char** environ;

namespace fs = std::filesystem;
using namespace powdertwin;

namespace {

struct Peak {
  double megabytes = 0.0;
  double seconds = 0.0;
  int status = -1;
};

// Runs the program with these arguments, its output discarded; peak RSS and wall time. The
// kernel counts in a child's peak what it held before its exec (a forked copy of this process,
// or this process's own peak for a spawned one), so this process never grows: the inputs are
// made in children of their own (makeApart).
Peak measure(const fs::path& program, const std::vector<std::string>& args) {
  std::vector<char*> argv{const_cast<char*>(program.c_str())};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = -1;
  Peak p;
  if (posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ) != 0) return p;
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  p.megabytes = static_cast<double>(usage.ru_maxrss) / 1024.0;  // kilobytes on Linux
  p.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return p;
}

// Runs make() in a child process, so that its memory never becomes this process's peak.
void makeApart(const std::function<void()>& make) {
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    try {
      make();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      std::fflush(stdout);
      _exit(1);
    }
    std::fflush(stdout);
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("making the input failed");
}

// A long flow-function series, sampled at 100 Hz: loci of four shear points at 3 to 10 kPa in
// turn, as many as make an export of about `mb` MB.
fs::path makeShearExport(const fs::path& dir, double mb) {
  const shear::ExportStyle style = shear::germanSemicolonStyle();
  shear::SynthesisOptions o;
  o.sampleInterval = 0.01;
  const double levels[] = {3000.0, 5000.0, 8000.0, 10000.0};
  const std::size_t perLocus =
      shear::writeShearSeries(shear::synthesizeShearTest({shear::locusFromFlowability(5000.0, 30.0, 6.0)}, o, 7), style)
          .size();
  const auto count = static_cast<std::size_t>(std::ceil(1.05 * mb * 1e6 / static_cast<double>(perLocus)));
  std::vector<shear::LocusTruth> loci;
  for (std::size_t k = 0; k < count; ++k) loci.push_back(shear::locusFromFlowability(levels[k % 4], 30.0, 6.0));
  const shear::ShearSeries series = shear::synthesizeShearTest(loci, o, 7);
  const std::string text = shear::writeShearSeries(series, style);
  const fs::path file = dir / "large_export.txt";
  std::ofstream(file, std::ios::binary) << text;
  std::printf("shear export: %.1f MB, %zu loci, %zu samples every %.3g s (%.1f h of test)\n",
              static_cast<double>(text.size()) / 1e6, loci.size(), series.size(), o.sampleInterval,
              series.time.back() / 3600.0);
  return file;
}

// Ten minutes (or `minutes`) of 1920x1080 footage at 25 fps: 50 rendered frames, repeated.
fs::path makeVideo(const fs::path& dir, double minutes) {
  const cv::Size size(1920, 1080);
  const drum::DrumCamera cam = benchfootage::camera(size);
  std::vector<cv::Mat> frames;
  for (int i = 0; i < 50; ++i) frames.push_back(benchfootage::frame(cam, i));
  const fs::path file = dir / "long_1080p.mp4";
  drum::VideoFileWriter w(file, 25.0, size, true);
  const long total = static_cast<long>(minutes * 60.0 * 25.0);
  for (long i = 0; i < total; ++i) w.write(frames[static_cast<std::size_t>(i % 50)]);
  w.finish();
  std::printf("drum video: %ld frames of 1920x1080 (%.1f min at 25 fps), %.1f MB\n", total, minutes,
              static_cast<double>(fs::file_size(file)) / 1e6);
  return file;
}

void report(const char* what, const Peak& p) {
  std::printf("%-44s peak RSS %7.1f MB  wall %7.1f s  exit %d  %s\n", what, p.megabytes, p.seconds, p.status,
              p.status == 0 && p.megabytes < 200.0 ? "(target < 200 MB: met)" : "(target < 200 MB: NOT met)");
}

}  // namespace

int main(int argc, char** argv) {
  double shearMb = 200.0, videoMinutes = 10.0;
  bool shear = true, video = true;
  fs::path keep;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--shear-mb") shearMb = std::stod(value());
    else if (a == "--video-minutes") videoMinutes = std::stod(value());
    else if (a == "--keep") keep = value();
    else if (a == "--skip-shear") shear = false;
    else if (a == "--skip-video") video = false;
    else {
      std::fprintf(stderr, "usage: bench_memory [--shear-mb MB] [--video-minutes MIN] [--keep DIR] [--skip-shear] [--skip-video]\n");
      return 2;
    }
  }
  const fs::path program = fs::canonical("/proc/self/exe").parent_path() / "powdertwin";
  const fs::path dir = keep.empty() ? fs::temp_directory_path() / ("powdertwin-bench-memory-" + std::to_string(getpid())) : keep;
  fs::create_directories(dir);
  if (shear) {
    const fs::path f = dir / "large_export.txt";
    if (keep.empty() || !fs::exists(f)) makeApart([&] { makeShearExport(dir, shearMb); });
    report("powdertwin shear analyze (export)", measure(program, {"shear", "analyze", f.string(), "--json"}));
  }
  if (video) {
    const fs::path f = dir / "long_1080p.mp4";
    if (keep.empty() || !fs::exists(f)) makeApart([&] { makeVideo(dir, videoMinutes); });
    report("powdertwin drum analyze (video)", measure(program, {"drum", "analyze", f.string(), "--json"}));
  }
  if (keep.empty()) fs::remove_all(dir);
  return 0;
}
