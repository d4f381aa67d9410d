// SPDX-License-Identifier: Apache-2.0
#include "tools/powdertwin/BackendFlags.h"

namespace powdertwin::cli {

std::shared_ptr<BackendFlags> addBackendFlags(CLI::App& cmd) {
  auto f = std::make_shared<BackendFlags>();
  cmd.add_option("--backend", f->kind, "engine that runs the simulations: the embedded twin, or LIGGGHTS / LAMMPS "
                                       "through an exported deck")
      ->check(CLI::IsMember({"embedded", "liggghts", "lammps"}))
      ->capture_default_str();
  cmd.add_option("--ranks", f->ranks, "MPI ranks of an external engine (mpirun -np N); threads of an embedded SLURM job")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd.add_option("--scheduler", f->scheduler, "run here, or submit every simulation as a SLURM job (sbatch)")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->capture_default_str();
  cmd.add_option("--partition", f->partition, "SLURM partition (default: the cluster's)");
  cmd.add_option("--run-dir", f->runDir, "folder of the run folders (deck, log, dumps) of external runs")
      ->capture_default_str();
  return f;
}

exchange::Backend resolveBackend(const BackendFlags& f) {
  exchange::Backend b;
  b.kind = exchange::parseBackendKind(f.kind);
  b.scheduler = exchange::parseScheduler(f.scheduler);
  b.ranks = f.ranks;
  b.partition = f.partition;
  b.runRoot = f.runDir;
  if (!f.partition.empty() && b.scheduler != exchange::Scheduler::Slurm)
    throw std::invalid_argument("--partition is for --scheduler slurm");
  exchange::validate(b);
  return b;
}

}  // namespace powdertwin::cli
