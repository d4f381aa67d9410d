// SPDX-License-Identifier: Apache-2.0
#pragma once
// Where a command's simulations run (--backend, --ranks, --scheduler, --partition, --run-dir),
// one table for sim drum, sim shear, calibrate and diagnose (libanalysis/export/Backend.h).
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "libanalysis/export/Backend.h"

namespace powdertwin::cli {

struct BackendFlags {
  std::string kind = "embedded", scheduler = "local", partition, runDir = "powdertwin-runs";
  int ranks = 1;
};

std::shared_ptr<BackendFlags> addBackendFlags(CLI::App& cmd);
// Throws std::invalid_argument for a combination that cannot run here.
exchange::Backend resolveBackend(const BackendFlags& f);

}  // namespace powdertwin::cli
