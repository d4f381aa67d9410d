#include "tools/powdertwin/Commands.h"

namespace powdertwin::cli {

void addDrumCommands(CLI::App& app) {
  auto* group = app.add_subcommand("drum", "Drum sub-commands");
  group->require_subcommand(1);
}

}  // namespace powdertwin::cli
