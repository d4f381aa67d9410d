#include "tools/powdertwin/Commands.h"

namespace powdertwin::cli {

void addBenchCommands(CLI::App& app) {
  auto* group = app.add_subcommand("bench", "Bench sub-commands");
  group->require_subcommand(1);
}

}  // namespace powdertwin::cli
