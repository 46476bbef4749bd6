#pragma once
// Test helpers: scenario files derived from config/paper.yaml, and running hil_launcher as the
// user does, with its output and exit code, optionally acting on it while it runs.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/files.h"

namespace hgv::test {

// A fresh, empty directory under the build tree for one test.
inline std::string TestDir(const std::string& name) {
  const std::string dir = std::string(HGV_TEST_WORK_DIR) + "/" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// config/paper.yaml with another duration and controller list, and a bench: section appended.
inline std::string PaperVariant(double duration_s, const std::string& controllers,
                                const std::string& bench_section) {
  std::string text = ReadText(std::string(HGV_SOURCE_DIR) + "/config/paper.yaml");
  text = std::regex_replace(text, std::regex("\n  duration_s: [^\n]*"),
                            "\n  duration_s: " + std::to_string(duration_s));
  text = std::regex_replace(text, std::regex("\ncontrollers: [^\n]*"),
                            "\ncontrollers: " + controllers);
  return text + "\n" + bench_section;
}

// The bench: section every test uses: absolute paths to the repository's QoS and CAN mapping.
// `extra` must not repeat the dds: or can: keys.
inline std::string BenchSection(const std::string& extra) {
  return std::string("bench:\n") + "  dds:\n    qos_profiles: " + HGV_SOURCE_DIR +
         "/config/qos/hgv_qos.xml\n" + "  can:\n    mapping: " + HGV_SOURCE_DIR +
         "/config/can/emulated_servos.yaml\n" + extra;
}

struct LauncherRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
  double wall_s = 0.0;
};

// Runs hil_launcher <config> --out <out>, its output into <out>.log. `while_running(pid)` is called
// every 20 ms until it returns true (then it is not called again).
inline LauncherRun RunLauncher(const std::string& config, const std::string& out,
                               const std::function<bool(pid_t)>& while_running = nullptr) {
  const std::string log = out + ".log";
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    std::freopen(log.c_str(), "w", stdout);
    dup2(fileno(stdout), STDERR_FILENO);
    execl(HGV_LAUNCHER_EXE, HGV_LAUNCHER_EXE, config.c_str(), "--out", out.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  bool acted = false;
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (while_running && !acted) acted = while_running(pid);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  LauncherRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.output = ReadText(log);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

// True once the launcher running into `out` has started the run (every participant ready): its
// log (<out>.log, written by RunLauncher) says so.
inline bool RunStarted(const std::string& out) {
  return ReadText(out + ".log").find(": all participants ready") != std::string::npos;
}

// The pid of the launcher's child whose executable name starts with `comm` (/proc/*/stat), or -1.
inline pid_t FindChild(pid_t parent, const std::string& comm) {
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string stat = ReadText(entry.path().string() + "/stat");
    const auto open = stat.find('('), close = stat.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    const std::string c = stat.substr(open + 1, close - open - 1);
    std::istringstream rest(stat.substr(close + 2));
    char state = 0;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent && c.rfind(comm.substr(0, 15), 0) == 0) return std::stoi(name);
  }
  return -1;
}

// Number of data lines of a CSV file (without its header).
inline int CsvRows(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  int n = -1;
  while (std::getline(f, line)) {
    if (!line.empty()) ++n;
  }
  return n;
}

// Lockstep is deterministic: the launcher twice on `config` (into dir/a and dir/b) must succeed
// and give the same proposed-controller history to the last digit (summaries in dir/a and dir/b).
// Returns the path of the first run's history, "" if a run failed.
inline std::string ExpectTwoLockstepRunsIdentical(const std::string& config,
                                                  const std::string& dir) {
  const LauncherRun a = RunLauncher(config, dir + "/a");
  EXPECT_EQ(a.exit_code, 0) << a.output;
  if (a.exit_code != 0) return "";
  const LauncherRun b = RunLauncher(config, dir + "/b");
  EXPECT_EQ(b.exit_code, 0) << b.output;
  if (b.exit_code != 0) return "";
  const std::string history = "/history_proposed.csv";
  EXPECT_EQ(ReadText(dir + "/a" + history), ReadText(dir + "/b" + history))
      << "two lockstep runs of the same config and seed differ";
  return dir + "/a" + history;
}

}  // namespace hgv::test
