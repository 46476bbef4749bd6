#include "hgv/launcher/child_process.h"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <stdexcept>
#include <thread>

namespace hgv::launcher {

ChildProcess::ChildProcess(std::string name, std::vector<std::string> argv,
                           const std::string& stdout_path, const std::string& stderr_path,
                           const std::string& netns)
    : name_(std::move(name)), argv_(std::move(argv)), log_path_(stderr_path) {
  std::vector<char*> args;
  for (auto& a : argv_) args.push_back(a.data());
  args.push_back(nullptr);
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("cannot start " + name_ + ": fork: " + strerror(errno));
  if (pid_ == 0) {
    setpgid(0, 0);
    // A launcher that dies without stopping its children (SIGKILL) still ends them, so that
    // nothing keeps the run's network namespace alive (run_namespace.h).
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    // An empty path keeps the launcher's own stream.
    const auto open_out = [](const std::string& path) {
      return path.empty() ? -1 : open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    };
    const int out = open_out(stdout_path);
    const int err = stderr_path == stdout_path ? out : open_out(stderr_path);
    if (out >= 0) dup2(out, STDOUT_FILENO);
    if (err >= 0) dup2(err, STDERR_FILENO);
    const int null_in = open("/dev/null", O_RDONLY);
    if (null_in >= 0) dup2(null_in, STDIN_FILENO);
    if (!netns.empty()) {
      const int ns = open(netns.c_str(), O_RDONLY | O_CLOEXEC);
      if (ns < 0 || setns(ns, CLONE_NEWNET) != 0) {
        dprintf(STDERR_FILENO, "cannot enter the network namespace %s: %s\n", netns.c_str(),
                strerror(errno));
        _exit(126);
      }
      close(ns);
    }
    execv(args[0], args.data());
    dprintf(STDERR_FILENO, "cannot exec %s: %s\n", args[0], strerror(errno));
    _exit(127);
  }
  setpgid(pid_, pid_);  // also here: no race with the child's own setpgid
}

ChildProcess::~ChildProcess() {
  if (Running()) Terminate(std::chrono::milliseconds(3000));
}

bool ChildProcess::Running() {
  if (pid_ < 0 || exited_) return false;
  int status = 0;
  const pid_t r = waitpid(pid_, &status, WNOHANG);
  if (r == 0) return true;
  exited_ = true;
  if (r == pid_) {
    if (WIFEXITED(status)) exit_code_ = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) term_signal_ = WTERMSIG(status);
  }
  return false;
}

bool ChildProcess::WaitExit(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (Running()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));  // reaping, not synchronisation
  }
  return true;
}

bool ChildProcess::Terminate(std::chrono::milliseconds grace) {
  if (!Running()) return true;
  kill(pid_, SIGTERM);
  if (WaitExit(grace)) return true;
  kill(pid_, SIGKILL);
  WaitExit(std::chrono::milliseconds(2000));
  return false;
}

std::string ChildProcess::ExitDescription() const {
  if (!exited_) return "running";
  if (term_signal_ != 0) {
    return "killed by signal " + std::to_string(term_signal_) + " (" + strsignal(term_signal_) +
           ")";
  }
  return "exited with code " + std::to_string(exit_code_);
}

std::string ChildProcess::CommandLine() const {
  std::string s;
  for (const auto& a : argv_) s += (s.empty() ? "" : " ") + a;
  return s;
}

}  // namespace hgv::launcher
