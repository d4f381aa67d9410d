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

EngineRunResult runEngine(const EngineLaunch& l) {
  const char* name = engineName(l.engine);
  if (engineExecutable(l.engine).empty())
    throw EngineError(std::string(name) + " is not installed (Debian package " + name + ")");
  if (l.ranks < 1) throw EngineError("the number of ranks must be at least 1");
  if (l.ranks > 1 && mpirunExecutable().empty()) throw EngineError("mpirun is not installed (Debian package openmpi-bin)");
  if (!fs::exists(l.folder / l.deck)) throw EngineError("no deck " + (l.folder / l.deck).string());
  const std::vector<std::string> args = engineCommand(l);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const fs::path screen = l.folder / kScreenFile;

  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) throw EngineError(std::string("cannot start ") + name + ": " + std::strerror(errno));
  if (pid == 0) {
    // The child: its own process group (a cancel stops every rank), in the deck's folder, its
    // output into screen.txt; only async-signal-safe calls until exec.
    setpgid(0, 0);
    if (chdir(l.folder.c_str()) != 0) _exit(126);
    const int fd = open(kScreenFile, O_WRONLY | O_CREAT | O_TRUNC, 0644);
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

  EngineRunResult result;
  int status = 0;
  bool signalled = false;
  auto killAt = std::chrono::steady_clock::time_point::max();
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) throw EngineError(std::string("lost the ") + name + " process: " + std::strerror(errno));
    if (l.cancel && l.cancel->load() && !signalled) {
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
    return result;
  }
  std::string how;
  // An engine that printed an ERROR line failed, whatever its exit code says.
  const std::string screenTail = fileTail(screen, 40);
  const bool reportedError = screenTail.find("  ERROR") != std::string::npos;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !reportedError) return result;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) how = "reported an ERROR";
  else if (WIFEXITED(status) && WEXITSTATUS(status) == 127) how = "could not be executed";
  else if (WIFEXITED(status)) how = "exited with code " + std::to_string(WEXITSTATUS(status));
  else if (WIFSIGNALED(status)) how = "was killed by signal " + std::to_string(WTERMSIG(status));
  std::string tail = fileTail(l.folder / kLogFile, 12);
  if (tail.empty()) tail = fileTail(screen, 12);
  throw EngineError(std::string(name) + " " + how + " in " + l.folder.string() + " (" + l.deck +
                    "); the last lines of its log:\n" + tail);
}

}  // namespace powdertwin::exchange
