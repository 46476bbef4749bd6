#include "hgv/launcher/link_emulator_process.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "executables.h"
#include "hgv/launcher/child_process.h"

namespace hgv::launcher {

namespace {

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

LinkEmulatorProcess::LinkEmulatorProcess(const std::vector<link::LinkSpec>& links,
                                         const LinkSettings& settings)
    : report_path_(settings.out_dir + "/logs/link_emulator.json") {
  std::filesystem::remove(report_path_);
  std::vector<std::string> argv = {kLinkEmulatorExe, "--seed", std::to_string(settings.seed),
                                   "--report", report_path_};
  for (const std::string& a :
       {std::string("--fifo-priority"), std::to_string(settings.fifo_priority),
        std::string("--spin-us"), std::to_string(settings.spin_us)}) {
    argv.push_back(a);
  }
  for (const link::LinkSpec& l : links) {
    argv.push_back("--link");
    argv.push_back(link::FormatLinkSpec(l));
  }
  const std::string log = settings.out_dir + "/logs/link_emulator.log";
  // A run folder used again still has the last run's "ready" until the child truncates it.
  std::filesystem::remove(log);
  child_ = std::make_unique<ChildProcess>("link_emulator", argv, log, log);
  // It says "ready" once every TAP exists; polling its log is bounded by the timeout.
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(settings.start_timeout_s);
  while (ReadAll(log).find("ready\n") == std::string::npos) {
    if (!child_->Running() || std::chrono::steady_clock::now() > deadline) {
      child_->Terminate(std::chrono::milliseconds(1000));
      std::string said = ReadAll(log);
      while (!said.empty() && said.back() == '\n') said.pop_back();
      throw std::runtime_error(
          "bench.hosts: the link emulator (" + child_->CommandLine() + ") did not get ready: " +
          (said.empty() ? child_->ExitDescription() : said) + "; nothing was started");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

LinkEmulatorProcess::~LinkEmulatorProcess() {
  Stop();
}

int LinkEmulatorProcess::pid() const {
  return child_ ? child_->pid() : -1;
}

nlohmann::json LinkEmulatorProcess::Stop() {
  if (stopped_ || !child_) return report_;
  stopped_ = true;
  const bool running = child_->Running();
  child_->Terminate(std::chrono::milliseconds(3000));
  const std::string exit =
      running ? "stopped at the end of the session (" + child_->ExitDescription() + ")"
              : "ended during the session: " + child_->ExitDescription();
  try {
    report_ = nlohmann::json::parse(ReadAll(report_path_));
  } catch (const std::exception&) {
    report_ = nlohmann::json{{"error", "no counters in " + report_path_}};
  }
  report_["exit"] = exit;
  report_["log"] = child_->log_path();
  return report_;
}

int LinkEmulatorPriority(bool realtime, const std::vector<int>& participant_priorities) {
  if (!realtime) return 0;
  int top = 0;
  for (int p : participant_priorities) top = std::max(top, p);
  return std::clamp(top + 1, 1, 98);
}

}  // namespace hgv::launcher
