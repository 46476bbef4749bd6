#pragma once
// End-to-end protection of one CAN message, AUTOSAR E2E Profile 11 / Profile 22 style:
// byte 0 = CRC-8, byte 1 bits 0..3 = alive counter, byte 1 bits 4..7 = data ID nibble (P11
// nibble mode; 0 otherwise), bytes 2..dlc-1 = payload.
//   P11: CRC-8 SAE J1850 over [data ID low byte, data ID high byte (0 in nibble mode), bytes 1..],
//        counter 0..14 (15 is invalid).
//   P22: CRC-8H2F over [bytes 1.., data_id_list[counter]], counter 0..15.

#include <array>
#include <cstdint>

#include "hgv/can/can_mapping.h"

namespace hgv::can {

enum class E2eStatus {
  kOk,               // next counter
  kOkSomeLost,       // counter advanced by 2..max_delta_counter: frames were lost, this one is good
  kInitial,          // first frame after start or resync: accepted, counter adopted
  kWrongDlc,         // length differs from the message's
  kWrongCrc,         // CRC mismatch (corruption; in kBoth/P22 modes also a wrong data ID)
  kWrongDataId,      // data ID nibble differs (P11 nibble mode)
  kInvalidCounter,   // P11 counter value 15
  kRepeatedCounter,  // same counter as the last accepted frame
  kSkippedCounter,   // counter jumped by more than max_delta_counter (receiver resyncs to it)
};
inline bool E2eAccepted(E2eStatus s) {
  return s == E2eStatus::kOk || s == E2eStatus::kOkSomeLost || s == E2eStatus::kInitial;
}

// Computes the CRC byte of a frame whose byte 1 is already filled in.
uint8_t E2eCrc(const E2eConfig& config, const MessageConfig& message, const uint8_t* data,
               uint8_t dlc);
int E2eCounterModulus(const E2eConfig& config);  // 15 (P11) or 16 (P22)

class E2eProtector {
 public:
  E2eProtector(const E2eConfig& config, const MessageConfig& message);
  // Writes counter, data ID nibble and CRC into bytes 0..1 with the current counter.
  void Protect(uint8_t* data, uint8_t dlc) const;
  // Call after the frame was handed to the bus: the next frame gets the next counter.
  void Advance() { counter_ = static_cast<uint8_t>((counter_ + 1) % E2eCounterModulus(config_)); }
  uint8_t counter() const { return counter_; }

 private:
  E2eConfig config_;
  MessageConfig message_;
  uint8_t counter_ = 0;
};

struct E2eCheckResult {
  E2eStatus status;
  int lost_frames;  // kOkSomeLost / kSkippedCounter: counter delta - 1
};

class E2eChecker {
 public:
  E2eChecker(const E2eConfig& config, const MessageConfig& message, uint8_t dlc);
  E2eCheckResult Check(const uint8_t* data, uint8_t dlc);
  // The same at bus time `now_ns`, with the re-synchronisation rule of README.md: when no frame
  // was accepted for longer than `silence_ns`, the sender was silent (or restarted) and this
  // frame's counter is taken as it is (kInitial; DLC, data ID and CRC are still checked).
  E2eCheckResult CheckAt(const uint8_t* data, uint8_t dlc, int64_t now_ns, int64_t silence_ns);
  // Forget the last counter, e.g. after the sender was silent: the next good frame is kInitial.
  void Resync() { synced_ = false; }
  uint64_t resyncs() const { return resyncs_; }  // re-synchronisations after a silence

 private:
  E2eConfig config_;
  MessageConfig message_;
  uint8_t dlc_;
  bool synced_ = false;
  uint8_t last_counter_ = 0;
  int64_t last_accepted_ns_ = 0;
  uint64_t resyncs_ = 0;
};

}  // namespace hgv::can
