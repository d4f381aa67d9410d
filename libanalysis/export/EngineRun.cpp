// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/export/EngineRun.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <thread>

namespace powdertwin::exchange {
namespace fs = std::filesystem;

namespace {

fs::path onPath(const char* name) {
  const char* path = std::getenv("PATH");
  std::string all = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= all.size()) {
    const std::size_t end = std::min(all.find(':', start), all.size());
    const fs::path candidate = fs::path(all.substr(start, end - start)) / name;
    if (end > start && access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return {};
}

constexpr const char* kScreenFile = "screen.txt";
constexpr const char* kLogFile = "engine.log";

}  // namespace

fs::path engineExecutable(Engine engine) {
  if (engine == Engine::Liggghts) return onPath("liggghts");
  for (const char* name : {"lmp", "lmp_serial", "lmp_mpi"})
    if (fs::path p = onPath(name); !p.empty()) return p;
  return {};
}

fs::path mpirunExecutable() { return onPath("mpirun"); }

std::vector<std::string> engineCommand(const EngineLaunch& l) {
  std::vector<std::string> argv;
  if (l.ranks > 1) {
    argv = {mpirunExecutable().string(), "-np", std::to_string(l.ranks), "--oversubscribe"};
    if (geteuid() == 0) argv.push_back("--allow-run-as-root");
  }
  argv.push_back(engineExecutable(l.engine).string());
  argv.insert(argv.end(), {"-in", l.deck, "-log", kLogFile});
  for (const auto& [name, value] : l.vars) argv.insert(argv.end(), {"-var", name, value});
  return argv;
}

std::string fileTail(const fs::path& file, int lines) {
  std::ifstream in(file);
  std::deque<std::string> last;
  for (std::string line; std::getline(in, line);) {
    last.push_back(line);
    if (static_cast<int>(last.size()) > lines) last.pop_front();
  }
  std::string out;
  for (const auto& l : last) out += "  " + l + "\n";
  return out;
}

ProcessResult runProcess(const std::vector<std::string>& args, const fs::path& folder, const fs::path& screen,
                         const std::atomic<bool>* cancel) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const std::string screenPath = fs::absolute(screen).string();
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) throw EngineError("cannot start " + args.front() + ": " + std::strerror(errno));
  if (pid == 0) {
    // The child: its own process group (a cancel stops every rank), in the folder, its output
    // into the screen file; only async-signal-safe calls until exec.
    setpgid(0, 0);
    if (chdir(folder.c_str()) != 0) _exit(126);
    const int fd = open(screenPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) _exit(126);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    close(fd);
    const int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, STDIN_FILENO);
    // Open MPI refuses root unless told; a lab's container often runs as root.
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    execv(argv[0], argv.data());
    _exit(127);
  }
  setpgid(pid, pid);  // also from here, so a kill below never misses the group

  ProcessResult result;
  bool signalled = false;
  auto killAt = std::chrono::steady_clock::time_point::max();
  for (;;) {
    const pid_t r = waitpid(pid, &result.status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) throw EngineError("lost the " + args.front() + " process: " + std::strerror(errno));
    if (cancel && cancel->load() && !signalled) {
      kill(-pid, SIGTERM);
      signalled = true;
      killAt = std::chrono::steady_clock::now() + std::chrono::seconds(3);
    }
    if (signalled && std::chrono::steady_clock::now() > killAt) {
      kill(-pid, SIGKILL);
      killAt = std::chrono::steady_clock::time_point::max();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (signalled) {
    kill(-pid, SIGKILL);  // ranks that outlived mpirun
    result.cancelled = true;
  }
  return result;
}

std::string processFailure(int status) {
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) return "could not be executed";
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "was killed by signal " + std::to_string(WTERMSIG(status));
  return "ended abnormally";
}

EngineRunResult runEngine(const EngineLaunch& l) {
  const char* name = engineName(l.engine);
  if (engineExecutable(l.engine).empty())
    throw EngineError(std::string(name) + " is not installed (Debian package " + name + ")");
  if (l.ranks < 1) throw EngineError("the number of ranks must be at least 1");
  if (l.ranks > 1 && mpirunExecutable().empty()) throw EngineError("mpirun is not installed (Debian package openmpi-bin)");
  if (!fs::exists(l.folder / l.deck)) throw EngineError("no deck " + (l.folder / l.deck).string());
  const fs::path screen = l.folder / kScreenFile;
  const ProcessResult p = runProcess(engineCommand(l), l.folder, screen, l.cancel);
  EngineRunResult result{p.wallSeconds, p.cancelled};
  if (p.cancelled) return result;
  checkEngineRun(l, p.status);
  return result;
}

void checkEngineRun(const EngineLaunch& l, int status) {
  // An engine that printed an ERROR line failed, whatever its exit code says.
  const fs::path screen = l.folder / kScreenFile;
  const bool reportedError = fileTail(screen, 40).find("  ERROR") != std::string::npos ||
                             fileTail(l.folder / kLogFile, 40).find("  ERROR") != std::string::npos;
  std::string how = processFailure(status);
  if (how.empty() && !reportedError) return;
  if (how.empty()) how = "reported an ERROR";
  std::string tail = fileTail(l.folder / kLogFile, 12);
  if (tail.empty()) tail = fileTail(screen, 12);
  throw EngineError(std::string(engineName(l.engine)) + " " + how + " in " + l.folder.string() + " (" + l.deck +
                    "); the last lines of its log:\n" + tail);
}

}  // namespace powdertwin::exchange
