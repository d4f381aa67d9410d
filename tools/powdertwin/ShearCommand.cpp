#include "tools/powdertwin/Commands.h"

namespace powdertwin::cli {

void addShearCommands(CLI::App& app) {
  auto* group = app.add_subcommand("shear", "Shear sub-commands");
  group->require_subcommand(1);
}

}  // namespace powdertwin::cli
