// SPDX-License-Identifier: Apache-2.0
// The calibration-config fuzzer's corpus (tests/fuzz/corpus/calibration_config), replayed through
// the ordinary build in a folder like the fuzzer's: a start set, a video and a shear export
// beside the config. Every input reads, or is refused as InputError.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "libanalysis/calibration/CalibrationConfig.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "tests/fuzz/CorpusReplay.h"
#include "tests/support/TestFolder.h"

using namespace powdertwin;
namespace fs = std::filesystem;

TEST(CalibrationConfigFuzzCorpus, EveryInputReadsOrIsRefusedAsInputError) {
  const fs::path dir = powdertwin::testing::testFolder();
  params::writeParameterSet(dir / "start.json", params::plainModel());
  std::ofstream(dir / "exp_44rpm.mp4") << "not read while the config is";
  std::ofstream(dir / "old_04kPa_r1.txt") << "not read while the config is";
  const auto o = powdertwin::testing::replayCorpus<InputError>("calibration_config", [&](const fs::path& file) {
    fs::copy_file(file, dir / "config.json", fs::copy_options::overwrite_existing);
    (void)calibration::readCalibrationConfig(dir / "config.json", false);
  });
  EXPECT_GE(o.inputs, 3u);
  EXPECT_GT(o.read, 0u);
  EXPECT_GT(o.refused, 0u);
}
