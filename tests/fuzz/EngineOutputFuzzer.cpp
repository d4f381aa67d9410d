// SPDX-License-Identifier: Apache-2.0
// libFuzzer targets: any bytes through the readers of other engines' output, as `sim import`
// reads them: a LIGGGHTS/LAMMPS text dump (fuzz_engine_dump) and the shear deck's record
// (fuzz_shear_record). A bad file may only end in powdertwin::InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "libanalysis/common/InputError.h"
#include "libanalysis/export/EngineDump.h"
#include "libanalysis/export/EngineShearRecord.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
#if defined(POWDERTWIN_FUZZ_SHEAR_RECORD)
    (void)powdertwin::exchange::parseEngineShearRecord(text, "fuzz.txt", 2.4e-3, 4.3e-5);
#else
    std::size_t atoms = 0;
    powdertwin::exchange::parseEngineDump(text, "fuzz.dump", [&](const powdertwin::exchange::DumpSnapshot& s) {
      for (const auto& a : s.atoms) atoms += a.id > 0;
    });
#endif
  } catch (const powdertwin::InputError&) {
    // The documented outcome for a file that cannot be used.
  }
  return 0;
}
