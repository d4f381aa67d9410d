// SPDX-License-Identifier: Apache-2.0
// Crash safety from the outside: a simulation, a calibration and a diagnosis are killed with
// SIGKILL at random moments and run again with the same command until they finish; the result
// must be the one an uninterrupted run gives, and every file left at any moment must be whole.
// Ctrl-C (SIGINT) must keep the state, say where, and exit 130.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <iterator>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/TestFolder.h"
#include "tests/tools/CliRun.h"
#include "tests/tools/SmallDrumConfig.h"

extern char** environ;

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string readFile(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// One run of the program in the background: stdout and stderr to files.
struct Child {
  pid_t pid = -1;
  fs::path out, err;
};

Child start(const std::string& args, const fs::path& dir, int attempt) {
  Child r;
  r.out = dir / ("stdout." + std::to_string(attempt));
  r.err = dir / ("stderr." + std::to_string(attempt));
  const std::string cmd = "exec " + std::string(POWDERTWIN_CLI) + " " + args + " > '" + r.out.string() + "' 2> '" +
                          r.err.string() + "'";
  const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
  if (posix_spawn(&r.pid, "/bin/sh", nullptr, nullptr, const_cast<char* const*>(argv), environ) != 0) r.pid = -1;
  return r;
}

// Waits up to `seconds` for the run to end by itself; its exit code, or -1 if it still runs.
int waitFor(const Child& r, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (true) {
    int status = 0;
    if (waitpid(r.pid, &status, WNOHANG) == r.pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (std::chrono::steady_clock::now() >= until) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

int signalAndWait(const Child& r, int sig) {
  kill(r.pid, sig);
  return waitFor(r, 120.0);
}

struct KilledRuns {
  int kills = 0;       // runs stopped by SIGKILL
  int finalCode = -1;  // of the run that finished
  std::string stderrText;  // of every run, in order
  fs::path finalOut;
};

// The whole lines in these files (a history's header, simulations and trials).
std::size_t keptLines(const std::vector<fs::path>& files) {
  std::size_t n = 0;
  for (const auto& f : files) {
    std::ifstream in(f);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    n += static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  }
  return n;
}

// Runs `args` again and again, killing each run with SIGKILL after a random part of `typical`
// seconds, until a run finishes (at most `attempts` kills; then one run to the end).
// `check` sees the folder after every kill (the files left must be whole).
KilledRuns killAtRandomMoments(const std::string& args, const fs::path& dir, double typical, int attempts,
                               const std::function<void()>& check, const std::function<std::size_t()>& kept = {}) {
  std::random_device device;
  const unsigned seed = device();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> moment(0.25 * typical, 0.6 * typical);
  KilledRuns k;
  for (int attempt = 0;; ++attempt) {
    const Child r = start(args, dir, attempt);
    EXPECT_GT(r.pid, 0);
    if (r.pid <= 0) return k;
    double after = attempt < attempts ? moment(rng) : 600.0;
    int code = -1;
    if (kept && attempt < attempts) {
      // A run that continues from what the killed ones kept is shorter, by an amount no clock can
      // tell: it is killed a random moment after its history grew by a line (its header, a
      // simulation or a trial), so every kill falls inside a run.
      const std::size_t before = kept();
      const auto t0 = std::chrono::steady_clock::now();
      while ((code = waitFor(r, 0.05)) < 0 && kept() <= before) {
      }
      after = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (code < 0) {
        const double extra = std::uniform_real_distribution<double>(0.0, 0.15 * typical)(rng);
        code = waitFor(r, extra);
        after += extra;
      }
    } else {
      code = waitFor(r, after);
    }
    if (code < 0) {
      kill(r.pid, SIGKILL);
      waitFor(r, 60.0);
      ++k.kills;
      k.stderrText += readFile(r.err);
      std::printf("  run %d killed after %.2f s (random seed %u)\n", attempt + 1, after, seed);
      if (check) check();
      continue;
    }
    k.finalCode = code;
    k.stderrText += readFile(r.err);
    k.finalOut = r.out;
    return k;
  }
}

double timed(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Every line of a JSON-lines file parses (a kill never leaves half a line that stays).
void expectWholeJsonLines(const fs::path& file, bool lastMayBeCut) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lastMayBeCut && i + 1 == lines.size()) continue;
    EXPECT_NO_THROW((void)json::parse(lines[i])) << file << " line " << i + 1;
  }
}

// A small drum (about a hundred particles) turning long enough to be killed a few times.
const std::string kDrum =
    "sim drum --radius 0.012 --length 0.004 --fill 0.4 --settle-seconds 0.3 --quiet --rpm 60 --spin-up 5 "
    "--seconds 0.2 --seed 5 --threads 1";

}  // namespace

TEST(CrashSafety, SimulationKilledAtRandomMomentsEndsInTheStateOfAnUninterruptedRun) {
  const fs::path dir = powdertwin::testing::testFolder();
  const std::string fullArgs = kDrum + " --checkpoint " + (dir / "full.ck").string() + " --out " + (dir / "full.h5").string() + " --json";
  int code = -1;
  const double typical = timed([&] {
    const Child r = start(fullArgs, dir, 100);
    code = waitFor(r, 600);
  });
  ASSERT_EQ(code, 0) << readFile(dir / "stderr.100");

  const std::string args = kDrum + " --checkpoint-every 0 --out " + (dir / "run.h5").string() + " --json";
  const fs::path progress = dir / "run.h5.checkpoint";
  const KilledRuns k = killAtRandomMoments(args, dir, typical, 4, [&] {
    // Whatever the moment: no trajectory yet (it is written whole at the end), and the progress
    // checkpoint, if any, reads.
    EXPECT_FALSE(fs::exists(dir / "run.h5"));
    if (fs::exists(progress)) {
      const Child r = start("sim drum --quiet --resume " + progress.string() + " --seconds 0.001 --json", dir, 200);
      EXPECT_EQ(waitFor(r, 60), 0) << readFile(r.err);
    }
  });
  ASSERT_EQ(k.finalCode, 0) << k.stderrText;
  EXPECT_GE(k.kills, 2) << "the run was too quick to be killed (" << typical << " s)";
  EXPECT_NE(k.stderrText.find("continuing from " + progress.string()), std::string::npos) << k.stderrText;
  EXPECT_FALSE(fs::exists(progress));  // not asked for: removed once the run ended well

  // The same result as the uninterrupted run (the final state to the bit: the next test).
  const json a = json::parse(readFile(dir / "stdout.100"));
  const json b = json::parse(readFile(k.finalOut));
  EXPECT_EQ(a["analysis"], b["analysis"]);
  EXPECT_EQ(a["time"], b["time"]);
  EXPECT_EQ(a["trajectory_frames"], b["trajectory_frames"]);
}

TEST(CrashSafety, CtrlCKeepsTheStateSaysWhereAndTheSameCommandContinues) {
  const fs::path dir = powdertwin::testing::testFolder();
  const fs::path ck = dir / "run.ck";
  const std::string args = kDrum + " --checkpoint " + ck.string() + " --json";
  int fullCode = -1;
  const double typical = timed([&] {
    const Child full = start(kDrum + " --checkpoint " + (dir / "full.ck").string() + " --json", dir, 100);
    fullCode = waitFor(full, 600);
  });
  ASSERT_EQ(fullCode, 0);

  // Interrupted a third of the way through a run: on a loaded machine a fixed delay can fall
  // before the program has even loaded its libraries and taken over SIGINT.
  const Child r = start(args, dir, 0);
  std::this_thread::sleep_for(std::chrono::duration<double>(std::max(0.6, typical / 3.0)));
  const int code = signalAndWait(r, SIGINT);
  ASSERT_EQ(code, 130) << readFile(r.err);
  const std::string said = readFile(r.err);
  EXPECT_NE(said.find("kept in " + ck.string()), std::string::npos) << said;
  EXPECT_NE(said.find("run the same command again"), std::string::npos) << said;
  ASSERT_TRUE(fs::exists(ck));

  const Child again = start(args, dir, 1);
  ASSERT_EQ(waitFor(again, 600), 0) << readFile(again.err);
  EXPECT_NE(readFile(again.err).find("continuing from " + ck.string()), std::string::npos);
  EXPECT_EQ(readFile(dir / "full.ck"), readFile(ck));  // the same end state, to the bit
}

namespace {

fs::path smallConfig(const fs::path& dir) { return powdertwin::testconfig::smallDrumConfig(dir); }

}  // namespace

TEST(CrashSafety, CalibrationKilledAtRandomMomentsResumesFromItsHistory) {
  const fs::path dir = powdertwin::testing::testFolder();
  const fs::path config = smallConfig(dir);
  int code = -1;
  const double typical = timed([&] {
    const Child r = start("calibrate --quiet --json --out " + (dir / "full").string() + " " + config.string(), dir, 100);
    code = waitFor(r, 600);
  });
  ASSERT_EQ(code, 0) << readFile(dir / "stderr.100");

  const fs::path out = dir / "killed";
  const KilledRuns k = killAtRandomMoments(
      "calibrate --json --out " + out.string() + " " + config.string(), dir, typical, 3,
      [&] { expectWholeJsonLines(out / "history.jsonl", true); }, [&] { return keptLines({out / "history.jsonl"}); });
  ASSERT_EQ(k.finalCode, 0) << k.stderrText;
  EXPECT_GE(k.kills, 2);
  expectWholeJsonLines(out / "history.jsonl", false);
  const json a = json::parse(readFile(dir / "stdout.100"));
  const json b = json::parse(readFile(k.finalOut));
  EXPECT_GT(b["resumed_trials"].get<int>() + b["resumed_simulations"].get<int>(), 0) << "nothing was taken from the history";
  EXPECT_LT(b["simulations"].get<int>(), a["simulations"].get<int>());
  EXPECT_EQ(a["uncertainty"], b["uncertainty"]);
  EXPECT_EQ(a["objective"], b["objective"]);
  EXPECT_EQ(a["parameters"]["contacts"], b["parameters"]["contacts"]);
}

TEST(CrashSafety, DiagnosisKilledAtRandomMomentsResumesFromItsHistories) {
  const fs::path dir = powdertwin::testing::testFolder();
  const fs::path config = smallConfig(dir);
  const std::string common = "diagnose " + config.string() + " --json --parallel 1 --effects air_drag,rolling_resistance";
  int code = -1;
  const double typical = timed([&] {
    const Child r = start(common + " --quiet --out " + (dir / "full").string(), dir, 100);
    code = waitFor(r, 900);
  });
  ASSERT_EQ(code, 0) << readFile(dir / "stderr.100");

  const fs::path out = dir / "killed";
  const KilledRuns k = killAtRandomMoments(
      common + " --out " + out.string(), dir, typical, 3,
      [&] {
        EXPECT_FALSE(fs::exists(out / "diagnosis.json"));
        if (fs::exists(out / "history"))
          for (const auto& f : fs::directory_iterator(out / "history")) expectWholeJsonLines(f.path(), true);
      },
      [&] {
        std::vector<fs::path> files;
        if (fs::exists(out / "history"))
          for (const auto& f : fs::directory_iterator(out / "history")) files.push_back(f.path());
        return keptLines(files);
      });
  ASSERT_EQ(k.finalCode, 0) << k.stderrText;
  EXPECT_GE(k.kills, 2);
  json a = json::parse(readFile(dir / "stdout.100"));
  json b = json::parse(readFile(k.finalOut));
  EXPECT_GT(b["resumed_trials"].get<int>() + b["resumed_simulations"].get<int>(), 0) << "nothing was taken from the histories";
  a["parameters"].erase("provenance"), b["parameters"].erase("provenance");  // the date differs
  EXPECT_LT(b["simulations"].get<int>(), a["simulations"].get<int>());
  for (const char* key : {"effect", "parameters", "error_before", "error_after", "per_condition"})
    EXPECT_EQ(a[key], b[key]) << key;
}
