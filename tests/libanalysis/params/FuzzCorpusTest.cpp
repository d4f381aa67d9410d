// SPDX-License-Identifier: Apache-2.0
// The parameter-set fuzzer's corpus (tests/fuzz/corpus/parameter_set), replayed through the
// ordinary build: every input reads, or is refused as InputError.
#include <gtest/gtest.h>

#include "libanalysis/common/InputError.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "tests/fuzz/CorpusReplay.h"

using namespace powdertwin;

TEST(ParameterSetFuzzCorpus, EveryInputReadsOrIsRefusedAsInputError) {
  const auto o = powdertwin::testing::replayCorpus<InputError>("parameter_set", [](const std::filesystem::path& file) {
    std::vector<std::string> warnings;
    const params::ParameterSet set = params::readParameterSet(file, &warnings);
    EXPECT_EQ(params::toJson(params::parameterSetFromJson(params::toJson(set), "again")), params::toJson(set)) << file;
  });
  EXPECT_GE(o.inputs, 2u);
  EXPECT_GT(o.read, 0u);
}
