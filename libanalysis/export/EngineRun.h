// SPDX-License-Identifier: Apache-2.0
#pragma once
// Runs an external engine (LIGGGHTS, LAMMPS) on a deck in its folder: launched without a shell
// (fork + exec), with N ranks through Debian's Open MPI `mpirun` when N > 1, its screen output in
// folder/screen.txt and its log in folder/engine.log. The engine runs in a process group of its
// own, so a cancel (Ctrl-C in the program that started it) stops every rank; a failure is
// reported with the last lines of the engine's log.
#include <atomic>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "libanalysis/export/EngineDeck.h"

namespace powdertwin::exchange {

// The engine's program (liggghts; lmp or lmp_serial for LAMMPS) on PATH, or empty.
std::filesystem::path engineExecutable(Engine engine);
// mpirun on PATH, or empty.
std::filesystem::path mpirunExecutable();

struct EngineLaunch {
  Engine engine = Engine::Liggghts;
  std::filesystem::path folder;
  std::string deck;
  int ranks = 1;
  std::vector<std::pair<std::string, std::string>> vars;  // -var NAME VALUE
  const std::atomic<bool>* cancel = nullptr;
};

// The command line runEngine executes (for logs and docs).
std::vector<std::string> engineCommand(const EngineLaunch& launch);

struct EngineRunResult {
  double wallSeconds = 0.0;
  bool cancelled = false;
};

// The engine did not run to its end: exit code or signal and the tail of its log.
class EngineError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A program run without a shell in `folder`, its output in `screen`, in a process group of its
// own: killed (TERM, then KILL after 3 s) when *cancel turns true.
struct ProcessResult {
  int status = 0;          // as waitpid reports it
  bool cancelled = false;
  double wallSeconds = 0.0;
};
ProcessResult runProcess(const std::vector<std::string>& argv, const std::filesystem::path& folder,
                         const std::filesystem::path& screen, const std::atomic<bool>* cancel);
// "exited with code 3", "was killed by signal 9", "" for success.
std::string processFailure(int status);

// Blocks until the engine exits. Throws EngineError when it cannot start or fails.
EngineRunResult runEngine(const EngineLaunch& launch);
// Throws EngineError when a finished run (waitpid status) failed: a bad exit or an ERROR line in
// its screen output or log (for runs started elsewhere, e.g. by a scheduler).
void checkEngineRun(const EngineLaunch& launch, int status);

// The last `lines` lines of a text file ("" when there is none).
std::string fileTail(const std::filesystem::path& file, int lines);

}  // namespace powdertwin::exchange
