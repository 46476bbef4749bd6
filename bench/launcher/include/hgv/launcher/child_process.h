#pragma once
// A participant process the launcher started: its own process group (so a terminal Ctrl-C reaches
// the launcher first and the launcher stops everyone in order), output to a log file, exit status.

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace hgv::launcher {

class ChildProcess {
 public:
  // Starts argv[0] with argv. stdout goes to stdout_path, stderr to stderr_path (the same file if
  // equal; empty: inherited). With netns (a /proc/<pid>/ns/net path: a bench.hosts netns host)
  // the child enters that network namespace before exec. Throws std::runtime_error if fork
  // fails; an exec failure shows as exit code 127, a namespace it cannot enter as 126.
  ChildProcess(std::string name, std::vector<std::string> argv, const std::string& stdout_path,
               const std::string& stderr_path, const std::string& netns = "");
  ~ChildProcess();  // Terminate()s a child still running
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Reaps the child if it exited; true while it runs.
  bool Running();
  // SIGTERM, up to `grace` for it to exit, then SIGKILL. Returns true if it exited on SIGTERM.
  bool Terminate(std::chrono::milliseconds grace = std::chrono::milliseconds(5000));
  // Waits up to `timeout` for the child to exit by itself.
  bool WaitExit(std::chrono::milliseconds timeout);

  // "exited with code 1", "killed by signal 9 (Killed)", "running".
  std::string ExitDescription() const;
  bool exited_cleanly() const { return exited_ && exit_code_ == 0; }
  const std::string& name() const { return name_; }
  pid_t pid() const { return pid_; }
  const std::string& log_path() const { return log_path_; }
  std::string CommandLine() const;

 private:
  std::string name_;
  std::vector<std::string> argv_;
  std::string log_path_;
  pid_t pid_ = -1;
  bool exited_ = false;
  int exit_code_ = -1;
  int term_signal_ = 0;
};

}  // namespace hgv::launcher
