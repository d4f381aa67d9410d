// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: any bytes through the shear-export reader and, when they read, through
// segmentation and evaluation, as `powdertwin shear analyze` does. A bad file may only end in
// powdertwin::InputError; anything else (a crash, a sanitizer report, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "libanalysis/common/InputError.h"
#include "libanalysis/shear/ShearEvaluation.h"
#include "libanalysis/shear/ShearExportReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    const auto exported = powdertwin::shear::parseShearExport(bytes, "fuzz.txt");
    const auto loci = powdertwin::shear::evaluateShearExport(exported);
    (void)powdertwin::shear::summarizeRepeats(loci);
    (void)powdertwin::shear::flowFunctions(loci);
  } catch (const powdertwin::InputError&) {
    // The documented outcome for a file that cannot be used.
  }
  return 0;
}
