// SPDX-License-Identifier: Apache-2.0
// Several drum-twin conditions side by side: the same results as one after the other, in the
// order of the jobs, and a cancellation stops them.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <set>
#include <stdexcept>

#include "libdem/core/Errors.h"
#include "libanalysis/twin/DrumTwinBatch.h"

using namespace powdertwin;

namespace {

twin::DrumTwinJob job(double rpm) {
  twin::DrumTwinJob j;
  j.set = params::plainModel();
  j.conditions.length = 0.004;  // about 650 particles
  j.conditions.rpm = rpm;
  j.conditions.settleTime = 0.06;
  j.conditions.spinUp = 0.06;
  j.conditions.record = 0.04;  // two frames
  return j;
}

}  // namespace

TEST(DrumTwinBatch, SideBySideGivesTheSerialResultsInJobOrder) {
  const std::vector<twin::DrumTwinJob> jobs{job(30), job(120), job(60)};
  twin::DrumTwinBatchOptions options;
  options.workers = 2;
  std::set<std::size_t> reported;
  options.progress = [&](std::size_t k, const char*, double) { reported.insert(k); };
  const std::vector<twin::DrumTwinResult> batch = twin::runDrumTwins(jobs, options);
  ASSERT_EQ(batch.size(), jobs.size());
  EXPECT_EQ(reported.size(), jobs.size());
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    twin::DrumConditions c = jobs[k].conditions;
    c.threads = 1;
    const twin::DrumTwinResult alone = twin::runDrumTwin(jobs[k].set, c, jobs[k].camera);
    EXPECT_FALSE(batch[k].cancelled);
    EXPECT_EQ(batch[k].steps, alone.steps);
    EXPECT_EQ(batch[k].frames, 2);
    // One engine thread per job: bit-identical to the run on its own.
    EXPECT_EQ(batch[k].analysis.angleDeg, alone.analysis.angleDeg) << "job " << k;
    EXPECT_EQ(batch[k].analysis.centroidR, alone.analysis.centroidR) << "job " << k;
  }
  // The speeds give different beds, so a result in the wrong place would have shown above.
  EXPECT_NE(batch[0].analysis.angleDeg, batch[1].analysis.angleDeg);
  EXPECT_NE(batch[1].analysis.angleDeg, batch[2].analysis.angleDeg);
}

TEST(DrumTwinBatch, CancelledBeforeTheStartRunsNothing) {
  std::atomic<bool> cancel{true};
  twin::DrumTwinBatchOptions options;
  options.cancel = &cancel;
  const auto results = twin::runDrumTwins({job(30), job(60), job(90)}, options);
  ASSERT_EQ(results.size(), 3u);
  for (const auto& r : results) {
    EXPECT_TRUE(r.cancelled);
    EXPECT_EQ(r.steps, 0);
  }
}

TEST(DrumTwinBatch, CancelledWhileRunningStopsEveryJob) {
  std::atomic<bool> cancel{false};
  twin::DrumTwinBatchOptions options;
  options.workers = 2;
  options.cancel = &cancel;
  options.progress = [&](std::size_t, const char* phase, double) {
    if (std::string(phase) == "spin-up") cancel = true;
  };
  const auto results = twin::runDrumTwins({job(30), job(60), job(90)}, options);
  for (const auto& r : results) EXPECT_TRUE(r.cancelled);
  // Stopped in the spin-up, before the recording.
  const twin::DrumConditions c = job(30).conditions;
  for (const auto& r : results) EXPECT_LE(r.steps, std::llround((c.settleTime + c.spinUp) / c.timeStep) + 1);
}

TEST(DrumTwinBatch, AnErrorOfOneJobReachesTheCaller) {
  twin::DrumTwinJob bad = job(30);
  bad.conditions.timeStep = 1e-3;  // far beyond the Rayleigh limit
  twin::DrumTwinBatchOptions options;
  options.workers = 2;
  EXPECT_THROW(twin::runDrumTwins({job(30), bad}, options), dem::ParameterError);
  EXPECT_TRUE(twin::runDrumTwins({}, options).empty());
}
