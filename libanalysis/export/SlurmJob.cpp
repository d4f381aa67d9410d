// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/export/SlurmJob.h"

#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "libanalysis/export/EngineRun.h"

namespace powdertwin::exchange {
namespace fs = std::filesystem;

namespace {

fs::path slurmProgram(const char* name) {
  for (const char* dir : {"/usr/bin", "/usr/local/bin", "/opt/slurm/bin"}) {
    const fs::path p = fs::path(dir) / name;
    if (fs::exists(p)) return p;
  }
  return {};
}

// A word for /bin/sh, single-quoted.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

bool slurmAvailable() { return !slurmProgram("sbatch").empty(); }

SlurmJobResult runSlurmJob(const SlurmJob& job) {
  const fs::path sbatch = slurmProgram("sbatch"), squeue = slurmProgram("squeue"), scancel = slurmProgram("scancel");
  if (sbatch.empty() || squeue.empty() || scancel.empty())
    throw EngineError("sbatch, squeue or scancel is not installed (Debian package slurm-client or slurm-wlm)");
  const fs::path folder = fs::absolute(job.folder);
  const fs::path exitFile = folder / "exit_code";
  fs::remove(exitFile);
  {
    // The job writes its command's exit code when it ends, which is how the end is seen at
    // once (the queue is asked too, for a job that died without writing it).
    std::ofstream script(folder / "job.sh");
    script << "#!/bin/sh\n"
           << "#SBATCH --job-name=" << job.name << "\n"
           << "#SBATCH --ntasks=" << job.tasks << "\n"
           << "#SBATCH --cpus-per-task=" << job.cpusPerTask << "\n"
           << "#SBATCH --output=" << (folder / "screen.txt").string() << "\n";
    if (!job.partition.empty()) script << "#SBATCH --partition=" << job.partition << "\n";
    script << "cd " << quoted(folder.string()) << " || exit 126\n";
    for (const auto& a : job.command) script << quoted(a) << " ";
    script << "\necho $? > exit_code.part && mv exit_code.part exit_code\n";
    if (!script) throw EngineError("cannot write " + (folder / "job.sh").string());
  }
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path answer = folder / "sbatch.txt";
  const ProcessResult submitted =
      runProcess({sbatch.string(), "--parsable", "--chdir=" + folder.string(), "job.sh"}, folder, answer, nullptr);
  SlurmJobResult r;
  {
    std::ifstream in(answer);
    std::getline(in, r.id);
    const auto semicolon = r.id.find(';');  // "id;cluster" on federated clusters
    if (semicolon != std::string::npos) r.id.resize(semicolon);
  }
  if (!processFailure(submitted.status).empty() || r.id.empty() || r.id.find_first_not_of("0123456789") != std::string::npos)
    throw EngineError("sbatch did not submit the job in " + folder.string() + ":\n" + fileTail(answer, 8));

  auto nextQuery = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  for (;;) {
    if (fs::exists(exitFile)) {
      std::ifstream in(exitFile);
      int code = 1;
      in >> code;
      r.status = W_EXITCODE(code & 0xff, 0);
      break;
    }
    if (job.cancel && job.cancel->load()) {
      runProcess({scancel.string(), r.id}, folder, folder / "scancel.txt", nullptr);
      r.cancelled = true;
      break;
    }
    if (std::chrono::steady_clock::now() > nextQuery) {
      const ProcessResult q = runProcess({squeue.string(), "-h", "-j", r.id, "-o", "%T"}, folder, folder / "squeue.txt", nullptr);
      const std::string state = fileTail(folder / "squeue.txt", 1);
      if (processFailure(q.status).empty() && state.find_first_not_of(" \n") == std::string::npos) {
        // Gone from the queue: give the file system a moment, then it ended without an exit code.
        std::this_thread::sleep_for(std::chrono::seconds(1));
        if (fs::exists(exitFile)) continue;
        throw EngineError("SLURM job " + r.id + " ended without finishing its command in " + folder.string() +
                          " (cancelled, out of time or its node failed):\n" + fileTail(folder / "screen.txt", 12));
      }
      nextQuery = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace powdertwin::exchange
