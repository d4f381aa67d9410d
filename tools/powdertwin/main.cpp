// SPDX-License-Identifier: Apache-2.0
// powdertwin: the command-line program for batch work. Exit codes: 0 success, 2 bad input
// (unreadable file, wrong option, invalid parameter), 1 internal failure.
#include <cstdio>
#include <exception>
#include <iostream>

#include "libanalysis/common/InputError.h"
#include "libanalysis/export/EngineRun.h"
#include "powdertwin/Version.h"
#include "tools/powdertwin/Commands.h"

int main(int argc, char** argv) {
  CLI::App app{"PowderTwin: shear tests, drum videos and DEM twins for cathode powders", "powdertwin"};
  app.set_version_flag("--version", std::string("powdertwin ") + powdertwin::kVersion);
  app.require_subcommand(1);
  powdertwin::cli::addShearCommands(app);
  powdertwin::cli::addDrumCommands(app);
  powdertwin::cli::addSimCommands(app);
  powdertwin::cli::addBenchCommands(app);
  powdertwin::cli::addParamsCommands(app);
  powdertwin::cli::addCalibrateCommands(app);
  powdertwin::cli::addDiagnoseCommands(app);
  powdertwin::cli::addExportCommands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const powdertwin::InputError& e) {
    std::cerr << "powdertwin: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "powdertwin: error: " << e.what() << "\n";
    return 2;
  } catch (const powdertwin::cli::Interrupted& e) {
    std::cerr << "powdertwin: " << e.what() << "\n";
    return 130;
  } catch (const powdertwin::exchange::EngineError& e) {
    std::cerr << "powdertwin: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "powdertwin: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
