// SPDX-License-Identifier: Apache-2.0
#pragma once
// One rotating-drum case run by both codes: LIGGGHTS 3.8 turns a settled bed with
// liggghts/drum_rotate.in and dumps it once a frame; the drum twin turns the same bed (or one it
// settled itself); both are rendered by the same virtual camera and measured by the same drum
// analysis (twin::renderTwinFrame, twin::analyzeTwinFrames). Shared by the reference tests
// (reduced run lengths) and tools/bench/drum_twin_vs_liggghts (the full 1.5 s + 2 s).
//
// The drum is the plain model of the twin (R 27 mm, L 12 mm, 1,968 spheres of 2 mm, E 5 MPa,
// nu 0.3, e 0.5, mu 0.6 / 0.3 / 0.1) with, per case, rolling resistance on every pair and air
// drag of eqs. 21-22 with the air at rest.
#include <filesystem>
#include <string>

#include "libanalysis/drum/DrumAnalysis.h"
#include "libanalysis/params/ParameterSet.h"
#include "libanalysis/twin/DrumTwin.h"
#include "tests/reference/LiggghtsRun.h"

namespace powdertwin::reference {

struct DrumCase {
  std::string name = "44rpm";
  double rpm = 44.0;
  dem::RollingModel rolling = dem::RollingModel::None;
  double rollingFriction = 0.0;  // mu_r on every pair (with rolling != None)
  double alphaCG = 0.0;          // air drag, 0 = none
  double spinUp = 1.5;           // s
  double record = 2.0;           // s
  double fps = 25.0;
  double timeStep = 2e-5;        // s, the same on both sides
};

// The five cases of the comparison at full length: 44, 98, 132 rpm; CDT rolling resistance
// mu_r 0.3 at 44 rpm; air drag alpha_CG 90 at 98 rpm.
std::vector<DrumCase> standardDrumCases();

params::ParameterSet drumCaseParameters(const DrumCase& c);
twin::DrumConditions drumCaseConditions(const DrumCase& c, int threads = 1);

// LIGGGHTS fills and settles the bed (liggghts/drum_settle.in, nsettle steps) in folder, which
// then holds dump.insert and dump.settled; returns the settled frame.
struct LiggghtsBed {
  DumpFrame inserted, settled;
};
LiggghtsBed settleWithLiggghts(const std::filesystem::path& folder, long settleSteps);

// LIGGGHTS turns the bed in folder (a fresh folder per case): the analysis of its frames.
// folder/case.txt then describes the run (case, lengths, time step) for reuse.
drum::DrumAnalysis turnWithLiggghts(const std::filesystem::path& folder, const DrumCase& c, const DumpFrame& bed);
// Whether folder holds a finished LIGGGHTS run of exactly this case (same description).
bool hasLiggghtsRun(const std::filesystem::path& folder, const DrumCase& c);
// The analysis of the frames of the LIGGGHTS run in folder.
drum::DrumAnalysis analyzeLiggghtsRun(const std::filesystem::path& folder, const DrumCase& c);

// The twin turns the bed (nullptr: it settles its own, as a user's run does).
twin::DrumTwinResult turnWithTwin(const DrumCase& c, const DumpFrame* bed, int threads = 1);

// Puts a frame's particle states into a drum scene (particles in id order).
void placeBed(dem::DrumScene& scene, const DumpFrame& bed);

}  // namespace powdertwin::reference
