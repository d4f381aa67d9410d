// SPDX-License-Identifier: Apache-2.0
// The free surface as the 0.5 iso-density line of the bed: on beds of known surface, dense and
// with a spray of loose particles above it (the cascade of a fast drum), against the surface
// drawn; and the angles' uncertainty from the frame-to-frame scatter.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "libanalysis/common/BlockStandardError.h"
#include "libanalysis/drum/DrumAnalysis.h"
#include "libanalysis/drum/DrumCamera.h"
#include "libanalysis/drum/FreeSurface.h"
#include "tests/libanalysis/drum/SyntheticDrum.h"

using namespace powdertwin::drum;

namespace {

// Loose spheres above the bed `bed` of drumtest::tiltedBed(.., angleDeg): `n` of them along the
// lower part of its surface (where a cascade lands), each at a gap above the bed's top there
// drawn from an exponential of mean `gap` (m), so that some touch the bed and others fly above it.
std::vector<DrumParticle> spray(const std::vector<DrumParticle>& bed, double angleDeg, int n, double gap, unsigned seed,
                                double R = 0.027) {
  const double a = angleDeg * M_PI / 180, nx = std::sin(a), nz = std::cos(a);  // up, out of the bed
  const double d = 2 * bed.front().radius;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> along(-0.1 * R, 0.75 * R);
  std::exponential_distribution<double> above(1.0 / gap);
  std::vector<DrumParticle> p;
  for (int tries = 0; static_cast<int>(p.size()) < n && tries < 100 * n; ++tries) {
    // t runs along the surface, down to the right in the image; the bed's top at t is the
    // highest sphere within half a diameter of it
    const double t = along(rng);
    double top = -R;
    for (const DrumParticle& b : bed)
      if (std::abs(b.x * nz - b.z * nx - t) < d / 2) top = std::max(top, b.x * nx + b.z * nz + d / 2);
    const double s = top + d / 2 + above(rng);
    const double x = t * nz + s * nx, z = -t * nx + s * nz;
    if (std::hypot(x, z) <= R - d / 2) p.push_back({x, 0.003, z, d / 2});
  }
  return p;
}

struct Measured {
  double angle = NAN, topmostAngle = NAN;
};

Measured measure(const std::vector<DrumParticle>& particles, const DrumCamera& cam) {
  const cv::Mat frame = renderDrumFrame(particles, cam, 0);
  const BedModel model = calibrateBed(frame, cam.drum());
  BedWorkspace ws;
  BitMask mask;
  segmentBed(frame, model, ws, mask);
  Measured m;
  m.angle = profileAngleDeg(freeSurfaceProfile(mask, model), cam.centrePx.x, 0.5 * cam.drumRadiusPx);
  m.topmostAngle = profileAngleDeg(topmostSurfaceProfile(mask, model), cam.centrePx.x, 0.5 * cam.drumRadiusPx);
  return m;
}

}  // namespace

// A straight edge: the 0.5 line of a point-symmetric window is the edge itself.
TEST(FreeSurface, TheIsoDensityLineOfAStraightEdgeIsTheEdge) {
  for (const double angle : {0.0, 25.0, 42.0, -30.0}) {
    drumtest::Bed bed;
    bed.fill = 0.55;
    bed.angleDeg = angle;
    const cv::Mat frame = drumtest::drawFrame(bed);
    const DrumGeometry drum{bed.cx, bed.cy, bed.r};
    const BedModel model = calibrateBed(frame, drum);
    const SurfaceProfile p = freeSurfaceProfile(segmentBed(frame, model), model);
    // The line drawn: through the point h n from the centre, normal n (into the bed).
    const double hOff = drumtest::surfaceOffset(bed.r, bed.fill);
    const cv::Point2d n = drumtest::normal(angle);
    int used = 0;
    double worst = 0, sum = 0;
    for (std::size_t i = 0; i < p.x.size(); ++i) {
      if (std::abs(p.x[i] - bed.cx) > 0.8 * bed.r) continue;
      // the drawn line's y at this column
      const double y = bed.cy + (hOff - (p.x[i] - bed.cx) * n.x) / n.y;
      worst = std::max(worst, std::abs(p.y[i] - y));
      sum += std::abs(p.y[i] - y);
      ++used;
    }
    EXPECT_GT(used, 200) << angle;
    EXPECT_LT(worst, 0.6) << "angle " << angle << ": the profile leaves the edge drawn by up to " << worst << " px";
    // a level edge lies at a whole pixel in the mask, a tilted one on average where it was drawn
    if (angle != 0.0) EXPECT_LT(sum / used, 0.2) << "angle " << angle;
    EXPECT_NEAR(profileAngleDeg(p, bed.cx, 0.5 * bed.r), angle, 0.1);
  }
}

// A bed of spheres with a spray of loose grains above its lower half, a different spray in every
// frame (grains in flight): the time-averaged surface stays on the dense bed's, where the topmost
// pixel of each column climbs onto every grain that touches the bed.
TEST(FreeSurface, ASprayOfLooseParticlesAboveTheBedDoesNotMoveTheAngle) {
  DrumCamera cam;
  cam.noiseSigma = 4;
  cam.blurSigmaPx = 1.0;
  DrumAnalysisOptions opt;
  opt.drum = cam.drum();
  for (const double angle : {30.0, 40.0, 48.0}) {
    const std::vector<DrumParticle> dense = drumtest::tiltedBed(0.55, angle);
    std::vector<cv::Mat> alone, sprayed;
    double topmostAlone = 0, topmostSprayed = 0;
    const int frames = 15;
    for (int f = 0; f < frames; ++f) {
      std::vector<DrumParticle> all = dense;
      const std::vector<DrumParticle> loose = spray(dense, angle, 8, 0.002, 17u + static_cast<unsigned>(f));
      all.insert(all.end(), loose.begin(), loose.end());
      alone.push_back(renderDrumFrame(dense, cam, f));
      sprayed.push_back(renderDrumFrame(all, cam, f));
      topmostAlone += measure(dense, cam).topmostAngle / frames;
      topmostSprayed += measure(all, cam).topmostAngle / frames;
    }
    const DrumAnalysis a = analyzeFrames(alone, 25.0, opt), b = analyzeFrames(sprayed, 25.0, opt);
    EXPECT_NEAR(a.angleDeg, angle, 1.0) << "dense bed at " << angle << " deg";
    EXPECT_NEAR(b.angleDeg, a.angleDeg, 0.5) << "with a spray, at " << angle << " deg";
    EXPECT_NEAR(b.flowingAngleDeg, a.flowingAngleDeg, 1.0) << "with a spray, at " << angle << " deg";
    // the spray is dense enough that the topmost pixels see it (the test would not bite otherwise)
    EXPECT_GT(std::abs(topmostSprayed - topmostAlone), 1.0)
        << "at " << angle << " deg: topmost " << topmostSprayed << " vs " << topmostAlone;
  }
}

// Each angle's uncertainty is the standard error of its time average from the per-frame scatter
// (block means when the series is long enough), also in the JSON.
TEST(FreeSurface, AnglesCarryTheirUncertaintyFromTheFrameToFrameScatter) {
  std::vector<cv::Mat> frames;
  std::vector<double> drawn;
  std::mt19937 rng(3);
  std::normal_distribution<double> jitter(0.0, 1.5);
  for (int i = 0; i < 20; ++i) {
    drumtest::Bed bed;
    bed.angleDeg = 36 + jitter(rng);
    drawn.push_back(bed.angleDeg);
    frames.push_back(drumtest::drawFrame(bed));
  }
  DrumAnalysisOptions opt;
  opt.drum = DrumGeometry{199.5, 199.5, 170};
  const DrumAnalysis a = analyzeFrames(frames, 25.0, opt);
  std::vector<double> perFrame, flowing;
  for (const auto& f : a.perFrame) {
    perFrame.push_back(f.surface.angleDeg);
    flowing.push_back(f.surface.flowingAngleDeg);
  }
  EXPECT_DOUBLE_EQ(a.angleUncertaintyDeg, powdertwin::stats::blockStandardError(perFrame));
  EXPECT_DOUBLE_EQ(a.flowingAngleUncertaintyDeg, powdertwin::stats::blockStandardError(flowing));
  // the scatter measured is the scatter drawn
  EXPECT_NEAR(a.angleUncertaintyDeg, powdertwin::stats::blockStandardError(drawn), 0.1);
  EXPECT_GT(a.angleUncertaintyDeg, 0.05);
  const nlohmann::json j = toJson(a);
  EXPECT_DOUBLE_EQ(j["dynamic_angle_uncertainty_deg"].get<double>(), a.angleUncertaintyDeg);
  EXPECT_DOUBLE_EQ(j["flowing_angle_uncertainty_deg"].get<double>(), a.flowingAngleUncertaintyDeg);
  EXPECT_TRUE(j.contains("angle_deg") && j.contains("angle_std_deg") && j.contains("flowing_angle_deg"));
}
