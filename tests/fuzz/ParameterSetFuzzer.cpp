// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: any bytes as a parameter-set file, as --params and every command reading a
// set takes them. A bad file may only end in powdertwin::InputError, with the validation's
// warnings collected. A set that reads must write and read back to the same JSON: what
// writeParameterSet produces is always a valid file.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "libanalysis/common/InputError.h"
#include "libanalysis/common/JsonFields.h"
#include "libanalysis/params/ParameterSetJson.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace powdertwin;
  const std::string text(reinterpret_cast<const char*>(data), size);
  params::ParameterSet set;
  try {
    std::vector<std::string> warnings;
    set = params::parameterSetFromJson(parseJsonText(text, "fuzz.json"), "fuzz.json", &warnings);
  } catch (const InputError&) {
    return 0;  // the documented outcome for a file that cannot be used
  }
  const nlohmann::json written = params::toJson(set);
  const params::ParameterSet again = params::parameterSetFromJson(written, "written.json");
  if (params::toJson(again) != written) std::abort();
  (void)written.dump();
  return 0;
}
