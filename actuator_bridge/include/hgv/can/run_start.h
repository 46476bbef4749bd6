#pragma once
// A run starts from a verified state (issue 14): before step 0 the bridge drives every servo to
// its initial position (ServoChannelConfig::InitialDeg, neutral by default) with run-start
// commands (command mode 3, steps 0, 1, 2, ... of their own sequence), one after the answer to
// the last, until each surface is within run_start.tolerance_deg and slower than still_degps in
// settle_commands consecutive answers. A servo that does not get there within max_commands
// stops the start, named with its position. Then the steps restart: the run's step 0 is the
// first normal command, and the positions measured last are the positions at step 0.
//
// Works for lockstep servos (each run-start command moves them one command period) and
// free-running ones (they move in their own time; the bridge waits for their feedback to echo
// the command's step). Non-blocking: Service() does at most `budget` of work per call.

#include <array>
#include <chrono>
#include <cstdint>
#include <string>

#include "hgv/can/servo_bridge.h"

namespace hgv::can {

class RunStarter {
 public:
  enum class Status { kDriving, kReady, kFailed };
  explicit RunStarter(CanServoBridge& bridge);
  // Drives the start for up to `budget` of bus time; waits for the servos' heartbeats first.
  Status Service(std::chrono::nanoseconds budget);
  Status status() const { return status_; }
  // kFailed: which surfaces, where they are, where they should be.
  const std::string& failure() const { return failure_; }
  std::string Progress() const;  // for the "not ready yet" line
  // kReady: each surface's measured position at step 0 (rad) and the commands it took.
  const std::array<double, kSurfaceCount>& initial_positions_rad() const { return measured_rad_; }
  uint32_t commands_sent() const { return next_; }

 private:
  bool Answered() const;
  void Evaluate();
  void Fail();
  void FailWith(const std::string& what);  // names the surfaces that do not answer

  CanServoBridge& bridge_;
  std::array<double, kSurfaceCount> target_rad_{};
  std::array<double, kSurfaceCount> measured_rad_{};
  Status status_ = Status::kDriving;
  std::string failure_;
  uint32_t next_ = 0;  // the next run-start command's step
  bool outstanding_ = false;
  int64_t sent_ns_ = 0;        // last (re)sent
  int64_t first_sent_ns_ = 0;  // first sent
  int settled_ = 0;
};

}  // namespace hgv::can
