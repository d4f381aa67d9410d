// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: any bytes as the config of `calibrate` and `diagnose` (one format), read as
// both commands read it. The config's folder holds a start set, a video and a shear export under
// the names the seeds use, so that paths relative to the config resolve as they would for a user.
// A bad config may only end in powdertwin::InputError.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "libanalysis/calibration/CalibrationConfig.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/params/ParameterSetJson.h"

namespace {

namespace fs = std::filesystem;

const fs::path& folder() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("powdertwin-fuzz-config-" + std::to_string(::getpid()));
    fs::create_directories(d);
    powdertwin::params::writeParameterSet(d / "start.json", powdertwin::params::plainModel());
    std::ofstream(d / "exp_44rpm.mp4") << "not read while the config is";
    std::ofstream(d / "old_04kPa_r1.txt") << "not read while the config is";
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path file = folder() / "config.json";
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                 static_cast<std::streamsize>(size));
  for (bool requireFree : {false, true}) {
    try {
      (void)powdertwin::calibration::readCalibrationConfig(file, requireFree);
    } catch (const powdertwin::InputError&) {
      // The documented outcome for a config that cannot be used.
    }
  }
  return 0;
}
