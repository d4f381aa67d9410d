#pragma once
// Each sub-command group registers itself on the top-level app from its own file.
// Callbacks throw powdertwin::InputError (or std::invalid_argument) for bad input: main maps
// that to exit 2, any other exception to exit 1.
#include <CLI/CLI.hpp>

namespace powdertwin::cli {

void addShearCommands(CLI::App& app);  // ShearCommand.cpp
void addDrumCommands(CLI::App& app);   // DrumCommand.cpp
void addSimCommands(CLI::App& app);    // SimCommand.cpp
void addBenchCommands(CLI::App& app);  // BenchCommand.cpp

}  // namespace powdertwin::cli
