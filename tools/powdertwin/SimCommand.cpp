#include "tools/powdertwin/Commands.h"

namespace powdertwin::cli {

void addSimCommands(CLI::App& app) {
  auto* group = app.add_subcommand("sim", "Sim sub-commands");
  group->require_subcommand(1);
}

}  // namespace powdertwin::cli
