// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: any bytes as a DEM checkpoint, loaded into the simulation it would continue
// (a barred trough mesh, a plane wall, a cylinder, a few particles with rolling springs), then a
// few steps run from it. A bad checkpoint may only end in dem::FileFormatError, a bad state it
// holds in DivergenceError or ParameterError from the step's own guards; never a crash.
// With POWDERTWIN_FUZZ_SEED=FILE set, the first call writes a checkpoint of the scene after
// contacts have formed to FILE, as the corpus' seed.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "libdem/core/Errors.h"
#include "libdem/sim/Simulation.h"
#include "tests/fuzz/CheckpointScene.h"

namespace {

namespace fs = std::filesystem;
using namespace powdertwin::dem;
using fuzzing::checkpointScene;

fs::path scratch() {
  static const fs::path file = fs::temp_directory_path() / ("powdertwin-fuzz-" + std::to_string(::getpid()) + ".ck");
  return file;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool seeded = [] {
    if (const char* seed = std::getenv("POWDERTWIN_FUZZ_SEED")) {
      Simulation sim = checkpointScene();
      sim.run(400);
      sim.saveCheckpoint(seed, "fuzz seed");
    }
    return true;
  }();
  (void)seeded;
  std::ofstream(scratch(), std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  Simulation sim = checkpointScene();
  try {
    (void)Simulation::readCheckpointMetadata(scratch());
    sim.loadCheckpoint(scratch());
    sim.run(3);
  } catch (const FileFormatError&) {
  } catch (const DivergenceError&) {
  } catch (const ParameterError&) {
  }
  return 0;
}
