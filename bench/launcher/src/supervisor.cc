// The launcher's supervision of one run: the readiness wait (with its report of what is
// missing), the health check, stall detection and the progress line, and the orderly stop.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "hgv/realtime/stop_signal.h"
#include "hgv/report/report.h"
#include "run.h"

namespace hgv::launcher {

namespace fs = std::filesystem;

bool Run::StopRequested() {
  if (realtime::StopSignalled()) interrupted_ = true;
  if (!options_.stop_file.empty() && fs::exists(options_.stop_file)) interrupted_ = true;
  return interrupted_;
}

// A participant that died, failed or fell silent, or "" if all are well.
std::string Run::CheckHealth(bool running) {
  for (auto& p : parts_) {
    if (p.process && !p.process->Running()) {
      return "participant '" + p.name + "' (pid " + std::to_string(p.process->pid()) + ") " +
             p.process->ExitDescription() + (running ? " during the run" : " before the start") +
             "; its log: " + p.process->log_path();
    }
  }
  const auto now = Clock::now();
  for (const auto& p : parts_) {
    if (!p.dds) continue;
    auto it = recorder_.participants().find(p.name);
    if (it == recorder_.participants().end()) continue;
    const ParticipantStatus& s = it->second;
    if (s.state == dds::NodeState::kFailed) {
      return "participant '" + p.name + "' failed at step " + std::to_string(s.step) + ": " +
             s.detail;
    }
    if (Seconds(now - s.last_heard) > bench_.supervision.silence_timeout_s) {
      return "participant '" + p.name + "' fell silent: no heartbeat for " +
             std::to_string(Seconds(now - s.last_heard)) + " s (last at step " +
             std::to_string(s.step) + ", " + dds::ToString(s.state) + ")";
    }
  }
  const std::string dds_errors = recorder_.DdsErrors();
  if (!dds_errors.empty()) return "launcher: " + dds_errors;
  return "";
}

void Run::StopAll(bool failed) {
  recorder_.SendStop();
  // DDS nodes leave on the stop command; the rest (servo emulator, candump) on SIGTERM; the
  // split placement's guest on its stop file, so that it stops its servos, gateway and candump.
  // After a failure a node may be stuck on what failed (the bridge on a dead servo's feedback):
  // it gets 2 s to flush its record, not 10.
  const std::chrono::milliseconds dds_grace(failed ? 2000 : 10000);
  for (auto& p : parts_) {
    if (p.process && p.dds) p.process->WaitExit(dds_grace);
  }
  if (guest_) guest_->RequestStop();
  for (auto& p : parts_) {
    if (p.process && !p.dds && guest_) p.process->WaitExit(std::chrono::milliseconds(15000));
    if (p.process) p.process->Terminate(std::chrono::milliseconds(3000));
  }
  guest_.reset();
}

// The split placement's guest: booted, its servos and gateway listening. Bounded by the start
// timeout; the guest's console log says what its kernel and init did.
void Run::WaitGuestReady() {
  const auto deadline =
      Clock::now() + std::chrono::duration<double>(bench_.supervision.start_timeout_s);
  ChildProcess& guest = *parts_.back().process;
  while (!guest_->Ready()) {
    if (StopRequested()) throw std::runtime_error("interrupted before the start");
    if (!guest.Running()) {
      throw std::runtime_error("the user-mode-Linux guest (CAN side) " + guest.ExitDescription() +
                               " before it was ready:" + guest_->Missing() +
                               "; its console: " + guest_->console_log());
    }
    if (Clock::now() > deadline) {
      throw std::runtime_error("the user-mode-Linux guest (CAN side) was not ready within " +
                               std::to_string(bench_.supervision.start_timeout_s) + " s:" +
                               guest_->Missing() + "; its console: " + guest_->console_log());
    }
    std::this_thread::sleep_for(
        std::chrono::milliseconds(20));  // files on disk: nothing to wait on
  }
}

// Discovery and matching: every DDS participant says it is ready (all its readers and writers
// matched), and the launcher's own readers are matched. No fixed sleeps.
std::string Run::WaitReady(Clock::time_point t0, bool& stalled) {
  stalled = false;
  const auto deadline = t0 + std::chrono::duration<double>(bench_.supervision.start_timeout_s);
  while (true) {
    recorder_.Poll();
    if (AllReady()) return "";
    if (StopRequested()) return "interrupted before the start";
    std::string error = StartFailure();
    if (error.empty() && Clock::now() > deadline) {
      stalled = true;
      error = NotReadyReport();
    }
    if (!error.empty()) return error;
    recorder_.wakeup().WaitFor(std::chrono::milliseconds(50), [] { return false; });
  }
}

bool Run::AllReady() const {
  if (!recorder_.recorder_matched()) return false;
  for (const auto& p : parts_) {
    if (!p.dds) continue;
    auto it = recorder_.participants().find(p.name);
    if (it == recorder_.participants().end() || it->second.state != dds::NodeState::kReady) {
      return false;
    }
  }
  return true;
}

// Before the start a participant is not silent yet, only not ready. One that failed (QoS that
// cannot match, a CAN interface missing) says why in its last heartbeat.
std::string Run::StartFailure() {
  for (const auto& [name, s] : recorder_.participants()) {
    if (s.state == dds::NodeState::kFailed) {
      return "participant '" + name + "' failed before the start: " + s.detail;
    }
  }
  if (!recorder_.DdsErrors().empty()) return "launcher: QoS cannot match: " + recorder_.DdsErrors();
  for (const auto& p : parts_) {
    if (p.process && !p.process->Running()) return DiedBeforeStart(p);
  }
  return NameTaken();
}

// A participant the launcher started whose name another process holds: its samples would all be
// dropped as an impostor's (writer_guard.h), so the run could only stall. Said at once instead.
std::string Run::NameTaken() const {
  for (const auto& p : parts_) {
    if (!p.process || !p.dds) continue;
    const dds::ParticipantDirectory& directory = recorder_.participant().directory();
    dds::GuidPrefix holder;
    if (!directory.Holder(p.name, holder)) continue;
    const auto pid = static_cast<std::uint16_t>(p.process->pid() & 0xffff);
    // Only when the child itself announced the name too: a child started through a wrapper
    // (another pid) that holds its name is still the bench's.
    if (dds::PrefixProcessId(holder) == pid || !directory.AnnouncedBy(p.name, pid)) continue;
    return "the participant name '" + p.name + "' is held by another process on DDS domain " +
           std::to_string(bench_.dds.domain_id) + " (GUID prefix " + dds::ToString(holder) +
           ", not pid " + std::to_string(p.process->pid()) +
           " the launcher started): without DDS-Security the bench cannot trust that name";
  }
  return "";
}

std::string Run::DiedBeforeStart(const Participant& p) {
  std::string error = "participant '" + p.name + "' " + p.process->ExitDescription() +
                      " before the start; its log: " + p.process->log_path();
  const auto failed = [&] {
    auto it = recorder_.participants().find(p.name);
    return it != recorder_.participants().end() && it->second.state == dds::NodeState::kFailed;
  };
  // Its failure heartbeat may still be on its way: wait briefly for the reason.
  recorder_.wakeup().WaitFor(std::chrono::milliseconds(500), [&] {
    recorder_.Poll();
    return failed();
  });
  if (failed()) {
    error += " (it said: " + recorder_.participants().at(p.name).detail + ")";
  } else if (const std::string last = LastWords(p.process->log_path()); !last.empty()) {
    // Its heartbeat did not make it (a slow machine, a sanitizer): what it wrote last before its
    // exit summaries names the reason as well.
    error += " (its log: '" + last + "')";
  }
  return error;
}

std::string LastWords(const std::string& log_path) {
  std::ifstream in(log_path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty() && line.find("exit summary") == std::string::npos) last = line;
  }
  return last.size() > 300 ? last.substr(0, 300) + "..." : last;
}

// Who is missing when the start deadline passed: never heard, or heard but not ready (and why).
std::string Run::NotReadyReport() const {
  std::string error =
      "not ready within " + std::to_string(bench_.supervision.start_timeout_s) + " s:";
  for (const auto& p : parts_) {
    if (!p.dds) continue;
    auto it = recorder_.participants().find(p.name);
    if (it == recorder_.participants().end()) {
      error += " '" + p.name + "' never heard;";
    } else if (it->second.state != dds::NodeState::kReady) {
      error +=
          " '" + p.name + "' " + dds::ToString(it->second.state) + " (" + it->second.detail + ");";
    }
  }
  if (!recorder_.recorder_matched()) error += " the recorder has no plant/controller match;";
  return error;
}

// From the start command to the last step: health, stalls (no step for step_timeout_s) and a
// progress line every 5 s.
std::string Run::Supervise(const std::string& tag, std::uint64_t steps) {
  const auto t_start = Clock::now();
  std::uint64_t last_progress = 0;
  auto last_progress_time = Clock::now();
  auto last_print = Clock::now();
  while (true) {
    recorder_.Poll();
    if (recorder_.complete()) return "";
    if (recorder_.diverged()) {
      std::cout << bench::DivergenceLine(recorder_.Result()) << "\n" << std::flush;
      return "";
    }
    if (StopRequested()) return "interrupted at step " + std::to_string(recorder_.steps_recorded());
    std::string error = CheckHealth(true);
    if (!error.empty()) return error;
    const auto now = Clock::now();
    if (recorder_.steps_recorded() != last_progress) {
      last_progress = recorder_.steps_recorded();
      last_progress_time = now;
    } else if (Seconds(now - last_progress_time) > bench_.supervision.step_timeout_s) {
      return StallReport(last_progress);
    }
    if (Seconds(now - last_print) > 5.0) {
      last_print = now;
      std::cout << tag << ": step " << last_progress << "/" << steps << " ("
                << static_cast<int>(100.0 * last_progress / steps) << " %), "
                << static_cast<int>(Seconds(now - t_start)) << " s\n"
                << std::flush;
    }
    recorder_.wakeup().WaitFor(std::chrono::milliseconds(50),
                               [&] { return recorder_.complete() || recorder_.diverged(); });
  }
}

std::string Run::StallReport(std::uint64_t step) const {
  std::string error = "lockstep stalled at step " + std::to_string(step) + " for " +
                      std::to_string(bench_.supervision.step_timeout_s) + " s; last steps:";
  for (const auto& [name, s] : recorder_.participants()) {
    error += " " + name + " " + std::to_string(s.step);
  }
  return error;
}

}  // namespace hgv::launcher
