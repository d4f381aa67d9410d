// SPDX-License-Identifier: Apache-2.0
// drum_loop_bias: what the loop's own path adds on footage it did not draw. A video drawn from an
// engine's dump goes through the loop as a measurement does (calibration::DrumCondition: the drum
// analysis, the features with their noise, the twin's camera matched to the video); the same
// dump's particles then go through that matched camera and the twin's analysis, as the twin's own
// run would. The particles are the same on both sides, so every difference is the cameras' and
// the analysis', never physics. Prints per video the drum circle, the features on both sides,
// their differences in noise units and the condition's share of the objective.
//
// usage: drum_loop_bias [--json] VIDEO:DUMP:RPM...
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "libanalysis/calibration/Condition.h"
#include "libanalysis/calibration/DrumFeatures.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/drum/DrumComparison.h"
#include "libanalysis/export/DrumDumpAnalysis.h"

using namespace powdertwin;

namespace {

struct Row {
  std::string name;
  double measured, twin, noise;
  double z() const { return noise > 0 ? (twin - measured) / noise : 0.0; }
};

nlohmann::json probe(const std::string& video, const std::string& dump, double rpm, bool quiet) {
  twin::DrumConditions c;
  const calibration::DrumCondition condition(video, rpm, c);
  const drum::DrumAnalysis& lab = condition.measurement();
  const calibration::DrumFeatures& fm = condition.features();
  const drum::DrumCamera camera = twin::matchedCamera(lab, c.radius);
  c = condition.conditions();
  const exchange::ImportedDrumRun run = exchange::analyzeDrumDumps({dump}, c, camera, 2e-5);
  const calibration::DrumFeatures ft = calibration::drumFeatures(run.analysis);
  const drum::DrumComparison cmp = drum::compareDrums(lab, run.analysis);
  const auto pair = [](const calibration::Measured& m, const calibration::Measured& t) {
    return std::sqrt(m.noise * m.noise + t.noise * t.noise);
  };
  const std::vector<Row> rows = {
      {"centroid_x_r", fm.centroidX.value, ft.centroidX.value, pair(fm.centroidX, ft.centroidX)},
      {"centroid_y_r", fm.centroidY.value, ft.centroidY.value, pair(fm.centroidY, ft.centroidY)},
      {"fill", fm.fill.value, ft.fill.value, pair(fm.fill, ft.fill)},
      {"angle_deg", fm.angleDeg.value, ft.angleDeg.value, pair(fm.angleDeg, ft.angleDeg)},
      {"flowing_angle_deg", fm.flowingAngleDeg.value, ft.flowingAngleDeg.value, pair(fm.flowingAngleDeg, ft.flowingAngleDeg)},
  };
  // The objective's part of this condition: centroid x, y, angle, mismatch (DrumCondition's).
  const double mis = cmp.mismatchFraction / calibration::kMismatchScale;
  const double objective = rows[0].z() * rows[0].z() + rows[1].z() * rows[1].z() + rows[3].z() * rows[3].z() + mis * mis;
  nlohmann::json j{{"video", video},
                   {"dump", dump},
                   {"rpm", rpm},
                   {"frames", {lab.frames, run.frames}},
                   {"drum", {{"cx", lab.drum.cx}, {"cy", lab.drum.cy}, {"r", lab.drum.r}}},
                   {"mismatch_fraction", cmp.mismatchFraction},
                   {"objective", objective}};
  for (const Row& r : rows) j["features"][r.name] = {{"measured", r.measured}, {"twin", r.twin}, {"noise", r.noise}, {"z", r.z()}};
  if (!quiet) {
    std::printf("%s (%g rpm): drum (%.2f, %.2f) r %.2f px, %ld frames\n", video.c_str(), rpm, lab.drum.cx, lab.drum.cy,
                lab.drum.r, lab.frames);
    std::printf("  %-18s %10s %10s %10s %8s\n", "feature", "video", "twin", "noise", "z");
    for (const Row& r : rows) std::printf("  %-18s %10.5f %10.5f %10.5f %8.2f\n", r.name.c_str(), r.measured, r.twin, r.noise, r.z());
    std::printf("  %-18s %10s %10.5f %10.5f %8.2f\n", "mismatch", "", cmp.mismatchFraction, calibration::kMismatchScale, mis);
    std::printf("  objective of this condition (x, y, angle, mismatch): %.2f\n", objective);
  }
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  bool json = false;
  std::vector<std::string> specs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json") json = true;
    else if (a == "--help" || a == "-h") {
      std::puts("usage: drum_loop_bias [--json] VIDEO:DUMP:RPM...\n"
                "The loop's features of each video beside those of the dump it was drawn from, seen through the\n"
                "twin's camera matched to the video (the same particles on both sides).");
      return 0;
    } else specs.push_back(a);
  }
  if (specs.empty()) {
    std::cerr << "drum_loop_bias: give VIDEO:DUMP:RPM (see --help)\n";
    return 2;
  }
  try {
    nlohmann::json out = nlohmann::json::array();
    double total = 0;
    for (const auto& s : specs) {
      const auto a = s.find(':'), b = s.rfind(':');
      if (a == std::string::npos || a == b) throw InputError(s, "expected VIDEO:DUMP:RPM");
      out.push_back(probe(s.substr(0, a), s.substr(a + 1, b - a - 1), std::stod(s.substr(b + 1)), json));
      total += out.back()["objective"].get<double>();
    }
    if (json) std::cout << out.dump(2) << "\n";
    else std::printf("objective over %zu condition(s): %.2f (band for %zu observations: %.1f)\n", specs.size(), total,
                     4 * specs.size(), 4.0 * specs.size() + 2 * std::sqrt(8.0 * specs.size()));
  } catch (const InputError& e) {
    std::cerr << "drum_loop_bias: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "drum_loop_bias: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
