// SPDX-License-Identifier: Apache-2.0
// The scheduler path against a real single-node SLURM (Debian's slurm-wlm and munge), started on
// this machine by tools/slurm/local_cluster.sh for these tests and stopped after them: a drum
// condition submitted as a job on the LIGGGHTS backend and on the embedded one (the program's
// own `sim drum` in the job), read back through the same camera and analysis; a cancel cancels
// the job in the queue. Skipped, with the reason, where the cluster cannot start.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "libanalysis/export/Backend.h"
#include "libanalysis/export/EngineRun.h"
#include "libanalysis/export/SlurmJob.h"
#include "tests/support/TestFolder.h"

using namespace powdertwin;
namespace fs = std::filesystem;

namespace {

const fs::path& clusterDir() {
  static const fs::path dir = powdertwin::testing::testFolder() / "cluster";  // the suite's folder
  return dir;
}

class SlurmBackend : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string script = std::string(POWDERTWIN_SOURCE_DIR) + "/tools/slurm/local_cluster.sh";
    const fs::path log = clusterDir().string() + ".log";
    const std::string cmd = script + " start " + clusterDir().string() + " > " + log.string() + " 2>&1";
    const int rc = std::system(cmd.c_str());
    if (rc != 0) {
      std::ifstream in(log);
      std::stringstream s;
      s << in.rdbuf();
      skipReason() = "no local SLURM cluster: " + s.str();
      return;
    }
    setenv("SLURM_CONF", (clusterDir() / "slurm.conf").c_str(), 1);
  }
  static void TearDownTestSuite() {
    const std::string cmd = std::string(POWDERTWIN_SOURCE_DIR) + "/tools/slurm/local_cluster.sh stop " +
                            clusterDir().string() + " > /dev/null 2>&1";
    (void)std::system(cmd.c_str());
  }
  void SetUp() override {
    if (!skipReason().empty()) GTEST_SKIP() << skipReason();
  }
  static std::string& skipReason() {
    static std::string reason;
    return reason;
  }
  static twin::DrumConditions shortRun() {
    twin::DrumConditions c;
    c.spinUp = 0.1;
    c.record = 0.2;
    return c;
  }
  exchange::Backend backend(exchange::BackendKind kind, const std::string& name) const {
    exchange::Backend b;
    b.kind = kind;
    b.scheduler = exchange::Scheduler::Slurm;
    b.runRoot = powdertwin::testing::testFolder() / ("runs-" + name);
    b.program = POWDERTWIN_CLI;
    fs::remove_all(b.runRoot);
    return b;
  }
};

}  // namespace

TEST_F(SlurmBackend, LiggghtsJobReadsBackLikeALocalRun) {
  if (exchange::engineExecutable(exchange::Engine::Liggghts).empty()) GTEST_SKIP() << "liggghts is not installed";
  const twin::DrumConditions c = shortRun();
  const drum::DrumCamera camera = twin::defaultTwinCamera();
  const auto viaSlurm = exchange::runDrumOn(backend(exchange::BackendKind::Liggghts, "lig"), params::plainModel(), c, camera);
  exchange::Backend local = backend(exchange::BackendKind::Liggghts, "lig-local");
  local.scheduler = exchange::Scheduler::Local;
  const auto here = exchange::runDrumOn(local, params::plainModel(), c, camera);
  EXPECT_EQ(viaSlurm.frames, 6);
  EXPECT_EQ(viaSlurm.particles, here.particles);
  // The same deck on the same engine: the same run.
  EXPECT_DOUBLE_EQ(viaSlurm.analysis.centroidR.x, here.analysis.centroidR.x);
  EXPECT_DOUBLE_EQ(viaSlurm.analysis.centroidR.y, here.analysis.centroidR.y);
  std::printf("SLURM path: %.2f s, here: %.2f s (overhead %.2f s per candidate)\n", viaSlurm.wallSeconds, here.wallSeconds,
              viaSlurm.wallSeconds - here.wallSeconds);
}

TEST_F(SlurmBackend, EmbeddedJobAgreesWithTheTwinHere) {
  const twin::DrumConditions c = shortRun();
  const drum::DrumCamera camera = twin::defaultTwinCamera();
  const auto viaSlurm = exchange::runDrumOn(backend(exchange::BackendKind::Embedded, "emb"), params::plainModel(), c, camera);
  const auto here = twin::runDrumTwin(params::plainModel(), c, camera);
  EXPECT_EQ(viaSlurm.frames, here.frames);
  // The job's dump keeps 9 digits: the frames agree to a fraction of a pixel.
  EXPECT_NEAR(viaSlurm.analysis.centroidR.x, here.analysis.centroidR.x, 1e-3);
  EXPECT_NEAR(viaSlurm.analysis.centroidR.y, here.analysis.centroidR.y, 1e-3);
}

TEST_F(SlurmBackend, CancelCancelsTheJob) {
  if (exchange::engineExecutable(exchange::Engine::Liggghts).empty()) GTEST_SKIP() << "liggghts is not installed";
  twin::DrumConditions c;
  c.record = 600.0;  // ten minutes: it can only end by the cancel
  std::atomic<bool> cancel{false};
  twin::DrumTwinHooks hooks;
  hooks.cancel = &cancel;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::seconds(3));
    cancel = true;
  });
  const exchange::Backend b = backend(exchange::BackendKind::Liggghts, "cancel");
  const auto r = exchange::runDrumOn(b, params::plainModel(), c, twin::defaultTwinCamera(), hooks);
  stopper.join();
  EXPECT_TRUE(r.cancelled);
  // The queue empties within a few seconds.
  bool empty = false;
  for (int i = 0; i < 50 && !empty; ++i) {
    const std::string cmd = "squeue -h -o %i > " + (b.runRoot / "queue.txt").string() + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    empty = fs::file_size(b.runRoot / "queue.txt") == 0;
    if (!empty) std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  EXPECT_TRUE(empty) << "the cancelled job is still in the queue";
}

namespace {
// A calibration config on a bundled video (LIGGGHTS-made, data/drum/README.md) with short runs.
fs::path calibrationConfig(const fs::path& dir, double recordSeconds) {
  fs::create_directories(dir);
  const fs::path file = dir / "calibrate.json";
  std::ofstream(file) << R"({"drum": {"videos": [{"file": ")" << POWDERTWIN_SOURCE_DIR
                      << R"(/data/drum/lab-a_44rpm.mp4", "rpm": 44}], "spin_up_s": 0.2, "record_s": )" << recordSeconds
                      << R"(}, "free": {"rolling_friction": [0.0, 0.3]}, "budget": 4, "parallel": 2})";
  return file;
}

std::size_t lines(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string l; std::getline(in, l);) n += !l.empty();
  return n;
}

std::size_t queued() {
  const fs::path out = powdertwin::testing::testFolder() / "queue.txt";
  if (std::system(("squeue -h -o %i > " + out.string() + " 2>&1").c_str()) != 0) return 999;
  return lines(out);
}
}  // namespace

TEST_F(SlurmBackend, CalibrationSubmitsItsCandidatesAndACancelCancelsThem) {
  const fs::path dir = powdertwin::testing::testFolder();
  const fs::path config = calibrationConfig(dir, 0.3);
  const std::string cli = std::string(POWDERTWIN_CLI) + " calibrate " + config.string() +
                          " --scheduler slurm --quiet --run-dir " + (dir / "runs").string();
  ASSERT_EQ(std::system((cli + " --out " + (dir / "out").string() + " > " + (dir / "log.txt").string() + " 2>&1").c_str()), 0);
  std::size_t folders = 0;
  for (const auto& e : fs::directory_iterator(dir / "runs")) folders += fs::exists(e.path() / "job.sh");
  EXPECT_EQ(folders, 4u) << "one SLURM job per candidate";
  // The header, then per candidate its simulation (kept as it finishes) and its trial, as usual.
  EXPECT_EQ(lines(dir / "out" / "history.jsonl"), 9u) << "the header, a simulation and a trial per candidate";
  EXPECT_TRUE(fs::exists(dir / "out" / "calibrated.json"));

  // Ctrl-C after 6 s, with two candidates of 5 s of rotation each in the queue: the jobs go.
  const fs::path config2 = calibrationConfig(dir / "long", 5.0);
  const std::string interrupted = "timeout -s INT 6 " + std::string(POWDERTWIN_CLI) + " calibrate " + config2.string() +
                                  " --scheduler slurm --quiet --run-dir " + (dir / "runs2").string() + " --out " +
                                  (dir / "out2").string() + " > " + (dir / "log2.txt").string() + " 2>&1";
  const int status = std::system(interrupted.c_str());
  EXPECT_NE(status, 0);
  bool empty = false;
  for (int i = 0; i < 50 && !empty; ++i) {
    empty = queued() == 0;
    if (!empty) std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  EXPECT_TRUE(empty) << "the interrupted calibration's jobs are still in the queue";
  std::size_t cancelled = 0;
  for (const auto& e : fs::directory_iterator(dir / "runs2")) cancelled += fs::exists(e.path() / "scancel.txt");
  EXPECT_GE(cancelled, 1u);
  EXPECT_TRUE(fs::exists(dir / "out2" / "history.jsonl")) << "the history is kept for a resume";
}
