// SPDX-License-Identifier: Apache-2.0
// The STL and checkpoint fuzzers' corpora (tests/fuzz), replayed through the ordinary build.
#include <gtest/gtest.h>

#include "libdem/core/Errors.h"
#include "tests/fuzz/CheckpointScene.h"
#include "tests/fuzz/CorpusReplay.h"

using namespace powdertwin::dem;
using powdertwin::testing::replayCorpus;

TEST(DemFuzzCorpus, EveryStlReadsOrIsRefused) {
  const auto o = replayCorpus<FileFormatError>("stl", [](const std::filesystem::path& file) {
    TriangleMesh mesh = readStl(file, 1e-3);
    prepareMesh(mesh, 1e-3);
  });
  EXPECT_GE(o.inputs, 2u);
  EXPECT_GT(o.read, 0u);
}

TEST(DemFuzzCorpus, EveryCheckpointLoadsOrIsRefused) {
  const auto o = replayCorpus<FileFormatError, DivergenceError>("checkpoint", [](const std::filesystem::path& file) {
    Simulation sim = fuzzing::checkpointScene();
    sim.loadCheckpoint(file);
    sim.run(3);
  });
  EXPECT_GE(o.inputs, 1u);
  EXPECT_GT(o.read, 0u);  // the seed, at least, continues
}
