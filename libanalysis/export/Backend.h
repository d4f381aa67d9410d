// SPDX-License-Identifier: Apache-2.0
#pragma once
// Where a twin's simulation runs: the embedded engine (the default, the fast path the loop is
// tested on), or LIGGGHTS / LAMMPS through an exported deck (EngineDeck.h) with N MPI ranks;
// on this machine, or as a SLURM job (SlurmJob.h). Whatever runs it, the result comes back
// through the same virtual camera and drum analysis (DrumDumpAnalysis.h) or the same shear
// series (EngineShearRecord.h), so the callers (sim, calibrate, diagnose) cannot tell the
// difference except in the figures. Every run other than the embedded one gets a run folder of
// its own under runRoot that keeps the deck, the engine's log and its output.
#include <filesystem>
#include <string>

#include "libanalysis/twin/DrumTwin.h"
#include "libanalysis/twin/ShearTwin.h"

namespace powdertwin::exchange {

enum class BackendKind { Embedded, Liggghts, Lammps };
enum class Scheduler { Local, Slurm };

struct Backend {
  BackendKind kind = BackendKind::Embedded;
  int ranks = 1;  // MPI ranks of an engine; threads of the embedded twin in a SLURM job
  Scheduler scheduler = Scheduler::Local;
  std::string partition;  // SLURM partition; empty: the cluster's default
  std::filesystem::path runRoot = "powdertwin-runs";
  // The powdertwin program a SLURM job runs for the embedded backend (default: this program).
  std::filesystem::path program;
};

const char* backendName(BackendKind k);
BackendKind parseBackendKind(const std::string& name);  // throws std::invalid_argument
const char* schedulerName(Scheduler s);
Scheduler parseScheduler(const std::string& name);
// Throws std::invalid_argument for a combination that cannot run (ranks < 1, a shear cell on LAMMPS).
void validate(const Backend& b);
bool isEmbeddedLocal(const Backend& b);

// One drum condition on the backend. The hooks' onFrame, onState (every frame), cancel and
// progress (coarse: "running <engine>") are served; restore, settled, watch and finished only
// by the embedded engine on this machine (a cancel returns with cancelled set).
twin::DrumTwinResult runDrumOn(const Backend& b, const params::ParameterSet& set, const twin::DrumConditions& c,
                               const drum::DrumCamera& camera, const twin::DrumTwinHooks& hooks = {});

// The shear cell's protocol on the backend (embedded, LIGGGHTS or LAMMPS). The engine's run reports no
// pre-shear steadiness (preshears empty); the series is the deck's record.
twin::ShearTwinResult runShearOn(const Backend& b, const params::ParameterSet& set, const twin::ShearCellSetup& s,
                                 const twin::ShearTwinHooks& hooks = {});

}  // namespace powdertwin::exchange
