// The DEM core against LIGGGHTS 3.8 on the same drum: same particles, time step and contact law
// (Hertz-Mindlin with history, e = 0.5, mu 0.6 / 0.3 / 0.1, 12 mm long drum, 1,968 spheres).
// LIGGGHTS runs inside the test from our deck (tests/reference/liggghts/drum.in):
//  - both codes settle the bed LIGGGHTS packed at insertion: packing fraction and coordination
//    number of the settled beds agree within 2 %;
//  - both codes turn the bed LIGGGHTS settled at 44 rpm: the time-averaged dynamic angle of
//    repose, measured on frames of the virtual camera by the drum analysis, agrees within 1 deg.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "libanalysis/drum/DrumAnalysis.h"
#include "libanalysis/drum/DrumCamera.h"
#include "libdem/scenes/DrumScene.h"
#include "tests/reference/LiggghtsRun.h"

namespace fs = std::filesystem;
using namespace powdertwin;
using reference::DumpAtom;
using reference::DumpFrame;

namespace {

constexpr double kRadius = 0.027;
constexpr double kLength = 0.012;
constexpr double kRpm = 44.0;
constexpr long kSettleSteps = 17500;  // 0.35 s
constexpr long kSpinSteps = 30000;    // 0.6 s until the bed turns steadily
constexpr long kRecordSteps = 40000;  // 0.8 s averaged
constexpr long kDumpEvery = 2000;     // a frame every 0.04 s

struct Positions {
  std::vector<dem::Vec3> x;
  std::vector<double> r;
};

Positions fromDump(const DumpFrame& f) {
  Positions p;
  for (const DumpAtom& a : f.atoms) {
    p.x.emplace_back(a.x, a.y, a.z);
    p.r.push_back(a.radius);
  }
  return p;
}

Positions fromSnapshot(const dem::Snapshot& s) { return {s.position, s.radius}; }

// Solid fraction in a sampling zone well inside the settled bed: two particle diameters from
// the cylinder and the end walls, and below z = -4 mm (the free surface lies near z = 0).
double packingFraction(const Positions& p) {
  const double h = 0.2e-3;  // sampling grid spacing
  const double d = 0.002;
  long inside = 0, total = 0;
  // Bucket particles in x-z columns of 2 mm so each sample checks only its neighbourhood.
  const int nb = static_cast<int>(std::ceil(2 * kRadius / d)) + 2;
  std::vector<std::vector<std::size_t>> bucket(static_cast<std::size_t>(nb * nb));
  const auto cell = [&](double v) { return std::clamp(static_cast<int>((v + kRadius) / d) + 1, 0, nb - 1); };
  for (std::size_t i = 0; i < p.x.size(); ++i)
    bucket[static_cast<std::size_t>(cell(p.x[i].x()) * nb + cell(p.x[i].z()))].push_back(i);
  for (double y = 2 * d; y <= kLength - 2 * d; y += h)
    for (double x = -kRadius; x <= kRadius; x += h)
      for (double z = -kRadius; z <= -0.004; z += h) {
        if (std::hypot(x, z) > kRadius - 2 * d) continue;
        ++total;
        bool hit = false;
        const int cx = cell(x), cz = cell(z);
        for (int a = std::max(0, cx - 1); a <= std::min(nb - 1, cx + 1) && !hit; ++a)
          for (int b = std::max(0, cz - 1); b <= std::min(nb - 1, cz + 1) && !hit; ++b)
            for (std::size_t i : bucket[static_cast<std::size_t>(a * nb + b)]) {
              const dem::Vec3 q = p.x[i] - dem::Vec3(x, y, z);
              if (q.squaredNorm() < p.r[i] * p.r[i]) {
                hit = true;
                break;
              }
            }
        inside += hit ? 1 : 0;
      }
  return static_cast<double>(inside) / static_cast<double>(total);
}

// Mean number of particle-particle contacts (overlaps) per particle.
double coordinationNumber(const Positions& p) {
  long contacts = 0;
  for (std::size_t i = 0; i < p.x.size(); ++i)
    for (std::size_t j = i + 1; j < p.x.size(); ++j) {
      const double reach = p.r[i] + p.r[j];
      if ((p.x[i] - p.x[j]).squaredNorm() < reach * reach) ++contacts;
    }
  return 2.0 * static_cast<double>(contacts) / static_cast<double>(p.x.size());
}

cv::Mat cameraFrame(const Positions& p) {
  std::vector<drum::DrumParticle> particles;
  for (std::size_t i = 0; i < p.x.size(); ++i) particles.push_back({p.x[i].x(), p.x[i].y(), p.x[i].z(), p.r[i]});
  drum::DrumCamera camera;  // ideal camera: the same for both codes
  return renderDrumFrame(particles, camera);
}

double timeAveragedAngle(const std::vector<cv::Mat>& frames) {
  drum::DrumAnalysisOptions options;
  options.drum = drum::DrumCamera{}.drum();
  return drum::analyzeFrames(frames, 1.0 / (kDumpEvery * 2e-5), options).angleDeg;
}

dem::DrumScene drumAt(const DumpFrame& state) {
  dem::DrumParameters params;
  params.radius = kRadius;
  params.length = kLength;
  params.threads = 1;  // one thread: ctest runs other suites beside this one
  dem::DrumScene scene = dem::buildDrum(params);
  if (scene.sim.particleCount() != state.atoms.size())
    throw std::runtime_error("particle counts differ: " + std::to_string(scene.sim.particleCount()) + " vs " +
                             std::to_string(state.atoms.size()));
  for (std::size_t i = 0; i < state.atoms.size(); ++i) {
    const DumpAtom& a = state.atoms[i];
    scene.sim.setParticleState(static_cast<std::int64_t>(i), {a.x, a.y, a.z}, {a.vx, a.vy, a.vz},
                               {a.wx, a.wy, a.wz});
  }
  return scene;
}

class DrumVsLiggghts : public ::testing::Test {
 protected:
  static inline fs::path folder;
  static inline std::vector<DumpFrame> inserted, settled, rotating;

  static void SetUpTestSuite() {
    if (reference::liggghtsExecutable().empty()) return;
    folder = fs::path(POWDERTWIN_BINARY_DIR) / "reference" / "drum-liggghts";
    fs::remove_all(folder);
    fs::create_directories(folder);
    const fs::path deck = fs::path(POWDERTWIN_SOURCE_DIR) / "tests/reference/liggghts/drum.in";
    reference::writeDrumMeshes(folder, kRadius, kLength, 240);
    reference::runLiggghts(folder, deck,
                           {{"L", std::to_string(kLength)},
                            {"npart", std::to_string(dem::drumParticleCount(dem::DrumParameters{}))},
                            {"rpm", std::to_string(kRpm)},
                            {"nsettle", std::to_string(kSettleSteps)},
                            {"nspin", std::to_string(kSpinSteps)},
                            {"nrecord", std::to_string(kRecordSteps)},
                            {"ndump", std::to_string(kDumpEvery)},
                            {"seed", "32452843"}});
    inserted = reference::readDump(folder / "dump.insert");
    settled = reference::readDump(folder / "dump.settled");
    rotating = reference::readDump(folder / "dump.rotate");
  }

  void SetUp() override {
    if (reference::liggghtsExecutable().empty()) GTEST_SKIP() << "liggghts is not installed";
    ASSERT_EQ(inserted.size(), 1u);
    ASSERT_EQ(settled.size(), 1u);
    ASSERT_GE(rotating.size(), 10u);
  }
};

TEST_F(DrumVsLiggghts, SettledPackingAndCoordinationAgreeWithin2Percent) {
  dem::DrumScene scene = drumAt(inserted.front());
  scene.sim.run(kSettleSteps - inserted.front().step);
  const Positions ours = fromSnapshot(scene.sim.snapshot());
  const Positions theirs = fromDump(settled.front());

  const double phiOurs = packingFraction(ours), phiTheirs = packingFraction(theirs);
  const double zOurs = coordinationNumber(ours), zTheirs = coordinationNumber(theirs);
  std::cout << "packing fraction: powdertwin " << phiOurs << ", LIGGGHTS " << phiTheirs << "\n"
            << "coordination number: powdertwin " << zOurs << ", LIGGGHTS " << zTheirs << "\n";
  EXPECT_GT(phiTheirs, 0.5);  // a settled random packing of spheres, not a gas
  EXPECT_NEAR(phiOurs / phiTheirs, 1.0, 0.02);
  EXPECT_GT(zTheirs, 3.0);
  EXPECT_NEAR(zOurs / zTheirs, 1.0, 0.02);
}

TEST_F(DrumVsLiggghts, DynamicAngleAt44RpmAgreesWithin1Degree) {
  dem::DrumScene scene = drumAt(settled.front());
  dem::startRotation(scene, kRpm);
  scene.sim.run(kSpinSteps);
  std::vector<cv::Mat> ours, theirs;
  // Frames at the same instants as LIGGGHTS' dump: 0, kDumpEvery, ..., kRecordSteps.
  for (long done = 0; done <= kRecordSteps; done += kDumpEvery) {
    if (done > 0) scene.sim.run(kDumpEvery);
    ours.push_back(cameraFrame(fromSnapshot(scene.sim.snapshot())));
  }
  for (const DumpFrame& f : rotating) theirs.push_back(cameraFrame(fromDump(f)));
  const double angleOurs = timeAveragedAngle(ours), angleTheirs = timeAveragedAngle(theirs);
  std::cout << "dynamic angle of repose at 44 rpm: powdertwin " << angleOurs << " deg, LIGGGHTS "
            << angleTheirs << " deg (" << ours.size() << " and " << theirs.size() << " frames)\n";
  EXPECT_GT(angleTheirs, 10.0);  // the bed does turn and form a slope
  EXPECT_NEAR(angleOurs, angleTheirs, 1.0);
}

}  // namespace
