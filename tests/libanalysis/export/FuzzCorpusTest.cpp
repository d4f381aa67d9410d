// SPDX-License-Identifier: Apache-2.0
// The corpora of the readers of other engines' output (tests/fuzz/corpus/engine_dump and
// shear_record), replayed through the ordinary build: every input reads, or is refused as
// InputError. The fuzz build runs them under the sanitizers; this keeps them in every run.
#include <gtest/gtest.h>

#include <cmath>

#include "libanalysis/common/InputError.h"
#include "libanalysis/common/TextFile.h"
#include "libanalysis/export/EngineDump.h"
#include "libanalysis/export/EngineShearRecord.h"
#include "tests/fuzz/CorpusReplay.h"

using namespace powdertwin;
using powdertwin::testing::replayCorpus;

TEST(EngineFuzzCorpus, EveryDumpReadsOrIsRefused) {
  const auto o = replayCorpus<InputError>("engine_dump", [](const std::filesystem::path& file) {
    exchange::parseEngineDump(text::readFileBytes(file), file.string(), [&](const exchange::DumpSnapshot& s) {
      for (const auto& a : s.atoms) {
        EXPECT_GT(a.radius, 0.0) << file;
        EXPECT_GE(a.type, 1) << file;
      }
    });
  });
  EXPECT_GE(o.inputs, 20u);
  EXPECT_GT(o.read, 0u);
  EXPECT_GT(o.refused, 0u);
}

TEST(EngineFuzzCorpus, EveryShearRecordReadsOrIsRefused) {
  const auto o = replayCorpus<InputError>("shear_record", [](const std::filesystem::path& file) {
    const shear::ShearSeries s = exchange::parseEngineShearRecord(text::readFileBytes(file), file.string(), 2.4e-3, 4.3e-5);
    EXPECT_EQ(s.normalStress.size(), s.size()) << file;
    EXPECT_EQ(s.shearStress.size(), s.size()) << file;
  });
  EXPECT_GE(o.inputs, 20u);
  EXPECT_GT(o.read, 0u);
  EXPECT_GT(o.refused, 0u);
}
