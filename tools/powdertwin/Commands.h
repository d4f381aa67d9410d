// SPDX-License-Identifier: Apache-2.0
#pragma once
// Each sub-command group registers itself on the top-level app from its own file.
// Callbacks throw powdertwin::InputError (or std::invalid_argument) for bad input: main maps
// that to exit 2, any other exception to exit 1.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace powdertwin::shear {
struct EvaluatedLocus;
struct ExportStyle;
struct ShearSeries;
}

namespace powdertwin::cli {

// A run stopped by Ctrl-C (SIGINT): main reports it and exits with 130, as a shell does.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void addShearCommands(CLI::App& app);  // ShearCommand.cpp
void addDrumCommands(CLI::App& app);   // DrumCommand.cpp
void addSimCommands(CLI::App& app);    // SimCommand.cpp
void addSimShearCommand(CLI::App& simGroup);  // SimShearCommand.cpp, under `sim`
void addSimImportCommand(CLI::App& simGroup); // SimImportCommand.cpp, under `sim`
void addBenchCommands(CLI::App& app);  // BenchCommand.cpp
void addParamsCommands(CLI::App& app); // ParamsCommand.cpp
void addCalibrateCommands(CLI::App& app);  // CalibrateCommand.cpp
void addDiagnoseCommands(CLI::App& app);   // DiagnoseCommand.cpp
void addExportCommands(CLI::App& app);     // ExportCommand.cpp

// Shear exports named on a command line: folders stand for the exports they hold, in name
// order; documentation files a glob brings along are skipped with a note (ShearCommand.cpp).
std::vector<std::filesystem::path> expandShearInputs(const std::vector<std::string>& inputs);

// One evaluated locus as `shear analyze --json` prints it (ShearCommand.cpp).
nlohmann::json locusJson(const shear::EvaluatedLocus& locus);

// A simulated shear series (twin or engine, exported with twin::writeShearTwinExport): its
// evaluation as of a measured export (`problem` says why none came out), and the points and
// loci as text (SimShearCommand.cpp).
std::vector<shear::EvaluatedLocus> evaluateSimulatedSeries(const shear::ShearSeries& series, const std::string& name,
                                                           std::string& problem);
void printLoci(const std::vector<shear::EvaluatedLocus>& loci, const std::string& problem);

}  // namespace powdertwin::cli
