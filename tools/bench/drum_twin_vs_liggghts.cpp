// SPDX-License-Identifier: Apache-2.0
// The drum twin against LIGGGHTS 3.8 at full length: the five cases of
// tests/reference/DrumReferenceCase.h (44, 98, 132 rpm; CDT rolling resistance; air drag),
// 1.5 s spin-up and 2 s recorded by default. LIGGGHTS settles one bed; per case LIGGGHTS turns
// it, the twin turns the same bed ("shared bed", which isolates the rotation physics) and the
// twin also settles and turns its own ("own bed", the twin as a user runs it). Every run is
// rendered by the twin's camera and measured by the drum analysis. Cases run side by side, one
// per worker, every engine on one thread. Prints a table and, with --json FILE, writes the
// figures. --reuse keeps the LIGGGHTS bed and runs of an earlier invocation in the same --work
// folder (a run is kept when its case.txt describes exactly this case). --dt sets the time step of both codes (default the plain model's 2e-5 s; the twin's
// own default is 3.125e-5 s). Run through tools/bench/drum_twin_vs_liggghts.sh.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/reference/DrumReferenceCase.h"

namespace fs = std::filesystem;
using namespace powdertwin;

namespace {

struct Row {
  reference::DrumCase c;
  drum::DrumAnalysis liggghts, shared, own;
  double liggghtsSeconds = 0, sharedSeconds = 0, ownSeconds = 0;
  std::string error;
};

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double distancePercent(const drum::DrumAnalysis& a, const drum::DrumAnalysis& b) {
  return 100.0 * std::hypot(a.centroidR.x - b.centroidR.x, a.centroidR.y - b.centroidR.y);
}

nlohmann::json figures(const drum::DrumAnalysis& a, double seconds) {
  return {{"centroid_r", {a.centroidR.x, a.centroidR.y}}, {"angle_deg", a.angleDeg}, {"angle_std_deg", a.angleStdDeg},
          {"frames", a.frames}, {"wall_seconds", seconds}};
}

int usage() {
  std::cerr << "usage: drum_twin_vs_liggghts [--work DIR] [--spin-up S] [--record S] [--dt S] [--workers N]\n"
               "                             [--cases NAME,NAME...] [--no-own-bed] [--no-same-bed] [--reuse] [--json FILE]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  fs::path work = fs::temp_directory_path() / "powdertwin-drum-vs-liggghts";
  double spinUp = 1.5, record = 2.0, dt = reference::DrumCase{}.timeStep;
  int workers = 2;
  bool ownBed = true, sameBed = true, reuse = false;
  std::string only, jsonFile;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    try {
      if (a == "--work") work = value();
      else if (a == "--spin-up") spinUp = std::stod(value());
      else if (a == "--record") record = std::stod(value());
      else if (a == "--dt") dt = std::stod(value());
      else if (a == "--workers") workers = std::stoi(value());
      else if (a == "--cases") only = "," + value() + ",";
      else if (a == "--no-own-bed") ownBed = false;
      else if (a == "--no-same-bed") sameBed = false;
      else if (a == "--reuse") reuse = true;
      else if (a == "--json") jsonFile = value();
      else return usage();
    } catch (const std::exception& e) {
      std::cerr << "drum_twin_vs_liggghts: " << a << ": " << e.what() << "\n";
      return usage();
    }
  }
  if (reference::liggghtsExecutable().empty()) {
    std::cerr << "drum_twin_vs_liggghts: liggghts is not installed\n";
    return 1;
  }
  std::vector<Row> rows;
  for (reference::DrumCase c : reference::standardDrumCases()) {
    if (!only.empty() && only.find("," + c.name + ",") == std::string::npos) continue;
    c.spinUp = spinUp;
    c.record = record;
    c.timeStep = dt;
    rows.push_back({c, {}, {}, {}, 0, 0, 0, {}});
  }
  if (rows.empty()) return usage();

  const auto t0 = std::chrono::steady_clock::now();
  constexpr long kSettleSteps = 17500;  // 0.35 s, as the tests
  reference::LiggghtsBed bed;
  if (reuse && fs::exists(work / "bed" / "dump.settled")) {
    bed = {reference::readDump(work / "bed" / "dump.insert").at(0), reference::readDump(work / "bed" / "dump.settled").at(0)};
    if (bed.settled.step - bed.inserted.step != kSettleSteps) throw std::runtime_error("the kept bed is not the bed of this bench");
  } else {
    std::cerr << "LIGGGHTS settles the bed in " << (work / "bed").string() << " ...\n";
    bed = reference::settleWithLiggghts(work / "bed", kSettleSteps);
    std::cerr << "  " << since(t0) << " s\n";
  }
  // The longest first: cases LIGGGHTS still has to run (the drag's atom-style variables make it
  // the slowest), then those whose run is kept.
  std::vector<std::size_t> order(rows.size());
  std::vector<bool> kept(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    order[k] = k;
    kept[k] = reuse && reference::hasLiggghtsRun(work / rows[k].c.name, rows[k].c);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto rank = [&](std::size_t k) { return kept[k] ? 2 : rows[k].c.alphaCG > 0.0 ? 0 : 1; };
    return rank(a) < rank(b);
  });

  std::atomic<std::size_t> next{0};
  std::mutex print;
  const auto worker = [&] {
    for (std::size_t n; (n = next++) < rows.size();) {
      const std::size_t k = order[n];
      Row& r = rows[k];
      try {
        auto t = std::chrono::steady_clock::now();
        r.liggghts = kept[k] ? reference::analyzeLiggghtsRun(work / r.c.name, r.c)
                             : reference::turnWithLiggghts(work / r.c.name, r.c, bed.settled);
        r.liggghtsSeconds = since(t);
        if (sameBed) {
          t = std::chrono::steady_clock::now();
          r.shared = reference::turnWithTwin(r.c, &bed.settled).analysis;
          r.sharedSeconds = since(t);
        }
        if (ownBed) {
          t = std::chrono::steady_clock::now();
          r.own = reference::turnWithTwin(r.c, nullptr).analysis;
          r.ownSeconds = since(t);
        }
      } catch (const std::exception& e) {
        r.error = e.what();
      }
      const std::lock_guard lock(print);
      std::cerr << "  " << r.c.name << " done after " << since(t0) << " s" << (r.error.empty() ? "" : ": " + r.error)
                << "\n";
    }
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < std::max(1, workers); ++w) pool.emplace_back(worker);
  for (auto& t : pool) t.join();

  std::printf("drum twin vs LIGGGHTS 3.8: plain model, 1,968 spheres, dt %g s, %g s spin-up, %g s recorded at %g fps\n",
              rows.front().c.timeStep, spinUp, record, rows.front().c.fps);
  std::printf("centroid (x, y) in %% of R from the drum centre (image axes, y down), angle in deg\n\n");
  std::printf("%-18s %-16s %-16s %9s %8s %8s %7s", "case", "LIGGGHTS", "twin, same bed", "d centr.", "angle L",
              "angle T", "d ang.");
  if (ownBed) std::printf("   %-16s %9s %8s %7s", "twin, own bed", "d centr.", "angle", "d ang.");
  std::printf("\n");
  nlohmann::json out = nlohmann::json::array();
  int failures = 0;
  for (const Row& r : rows) {
    if (!r.error.empty()) {
      std::printf("%-18s failed: %s\n", r.c.name.c_str(), r.error.c_str());
      ++failures;
      continue;
    }
    const auto xy = [](const drum::DrumAnalysis& a) {
      char s[40];
      std::snprintf(s, sizeof s, "(%.2f, %.2f)", 100.0 * a.centroidR.x, 100.0 * a.centroidR.y);
      return std::string(s);
    };
    if (sameBed)
      std::printf("%-18s %-16s %-16s %8.2f%% %8.2f %8.2f %+7.2f", r.c.name.c_str(), xy(r.liggghts).c_str(),
                  xy(r.shared).c_str(), distancePercent(r.shared, r.liggghts), r.liggghts.angleDeg, r.shared.angleDeg,
                  r.shared.angleDeg - r.liggghts.angleDeg);
    else
      std::printf("%-18s %-16s %-16s %9s %8.2f %8s %7s", r.c.name.c_str(), xy(r.liggghts).c_str(), "-", "-",
                  r.liggghts.angleDeg, "-", "-");
    if (ownBed)
      std::printf("   %-16s %8.2f%% %8.2f %+7.2f", xy(r.own).c_str(), distancePercent(r.own, r.liggghts), r.own.angleDeg,
                  r.own.angleDeg - r.liggghts.angleDeg);
    std::printf("\n");
    nlohmann::json j = {{"case", r.c.name},
                        {"rpm", r.c.rpm},
                        {"spin_up_s", r.c.spinUp},
                        {"record_s", r.c.record},
                        {"liggghts", figures(r.liggghts, r.liggghtsSeconds)}};
    if (sameBed) j["twin_same_bed"] = figures(r.shared, r.sharedSeconds);
    if (ownBed) j["twin_own_bed"] = figures(r.own, r.ownSeconds);
    out.push_back(j);
  }
  std::printf("\nwall seconds per run (LIGGGHTS 1 rank / twin 1 thread, same bed / own bed):");
  for (const Row& r : rows)
    std::printf(" %s %.0f/%.0f/%.0f;", r.c.name.c_str(), r.liggghtsSeconds, r.sharedSeconds, r.ownSeconds);
  std::printf(" total %.0f s\n", since(t0));
  if (!jsonFile.empty()) std::ofstream(jsonFile) << out.dump(2) << "\n";
  return failures ? 1 : 0;
}
