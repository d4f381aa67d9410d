// SPDX-License-Identifier: Apache-2.0
#pragma once
// One simulation as a SLURM batch job: a job script in the run folder that runs the command
// there and writes its exit code, submitted with `sbatch` (launched without a shell). The caller
// blocks until the job ends (the exit code appears; the queue is asked every 2 s for a job that
// died without one), so several callers (a calibration's candidates) have several jobs in the
// queue at once, collected as they finish. A cancel cancels the job (scancel).
#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

namespace powdertwin::exchange {

// sbatch on PATH (a SLURM client configured for a cluster: SLURM_CONF or /etc/slurm).
bool slurmAvailable();

struct SlurmJob {
  std::filesystem::path folder;       // the job runs here; job.sh, screen.txt and sbatch.txt go here
  std::string name = "powdertwin";
  std::vector<std::string> command;   // absolute program path first
  int tasks = 1;                      // --ntasks (the command's MPI ranks)
  int cpusPerTask = 1;
  std::string partition;              // empty: the cluster's default
  const std::atomic<bool>* cancel = nullptr;
};

struct SlurmJobResult {
  std::string id;
  int status = 0;            // the command's exit code, as a waitpid status
  double wallSeconds = 0.0;  // from submission to the end
  bool cancelled = false;
};

// Throws EngineError when sbatch cannot submit (its message attached).
SlurmJobResult runSlurmJob(const SlurmJob& job);

}  // namespace powdertwin::exchange
