#include "hgv/can/e2e.h"

#include "hgv/can/crc8.h"

namespace hgv::can {

int E2eCounterModulus(const E2eConfig& config) {
  return config.profile == E2eProfile::kP11 ? 15 : 16;
}

namespace {
uint8_t DataIdNibble(const E2eConfig& config, const MessageConfig& message) {
  if (config.profile == E2eProfile::kP11 && config.data_id_mode == DataIdMode::kNibble) {
    return static_cast<uint8_t>((message.data_id >> 8) & 0x0F);
  }
  return 0;
}
}  // namespace

uint8_t E2eCrc(const E2eConfig& config, const MessageConfig& message, const uint8_t* data,
               uint8_t dlc) {
  if (config.profile == E2eProfile::kP11) {
    Crc8 crc(Crc8Kind::kSaeJ1850);
    crc.Update(static_cast<uint8_t>(message.data_id & 0xFF));
    crc.Update(config.data_id_mode == DataIdMode::kBoth ? static_cast<uint8_t>(message.data_id >> 8)
                                                        : uint8_t{0});
    if (dlc > 1) crc.Update(data + 1, dlc - 1u);
    return crc.Finish();
  }
  Crc8 crc(Crc8Kind::k8H2F);
  if (dlc > 1) crc.Update(data + 1, dlc - 1u);
  crc.Update(message.data_id_list[data[1] & 0x0F]);
  return crc.Finish();
}

E2eProtector::E2eProtector(const E2eConfig& config, const MessageConfig& message)
    : config_(config), message_(message) {}

void E2eProtector::Protect(uint8_t* data, uint8_t dlc) const {
  data[1] = static_cast<uint8_t>((DataIdNibble(config_, message_) << 4) | (counter_ & 0x0F));
  data[0] = E2eCrc(config_, message_, data, dlc);
}

E2eChecker::E2eChecker(const E2eConfig& config, const MessageConfig& message, uint8_t dlc)
    : config_(config), message_(message), dlc_(dlc) {}

E2eCheckResult E2eChecker::Check(const uint8_t* data, uint8_t dlc) {
  if (dlc != dlc_ || dlc < 2) return {E2eStatus::kWrongDlc, 0};
  if ((data[1] >> 4) != DataIdNibble(config_, message_)) return {E2eStatus::kWrongDataId, 0};
  if (data[0] != E2eCrc(config_, message_, data, dlc)) return {E2eStatus::kWrongCrc, 0};
  const int modulus = E2eCounterModulus(config_);
  const int counter = data[1] & 0x0F;
  if (counter >= modulus) return {E2eStatus::kInvalidCounter, 0};
  if (!synced_) {
    synced_ = true;
    last_counter_ = static_cast<uint8_t>(counter);
    return {E2eStatus::kInitial, 0};
  }
  const int delta = (counter - last_counter_ + modulus) % modulus;
  if (delta == 0) return {E2eStatus::kRepeatedCounter, 0};
  last_counter_ = static_cast<uint8_t>(counter);
  if (delta > config_.max_delta_counter) return {E2eStatus::kSkippedCounter, delta - 1};
  if (delta > 1) return {E2eStatus::kOkSomeLost, delta - 1};
  return {E2eStatus::kOk, 0};
}

E2eCheckResult E2eChecker::CheckAt(const uint8_t* data, uint8_t dlc, int64_t now_ns,
                                   int64_t silence_ns) {
  if (synced_ && now_ns - last_accepted_ns_ > silence_ns) {
    synced_ = false;
    ++resyncs_;
  }
  const E2eCheckResult r = Check(data, dlc);
  if (E2eAccepted(r.status)) last_accepted_ns_ = now_ns;
  return r;
}

}  // namespace hgv::can
