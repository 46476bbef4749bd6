#include "hgv/link/delay_line.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace hgv::link {

DelayLine::DelayLine(std::int64_t delay_ns, double loss_pct, std::uint64_t seed,
                     std::size_t capacity, std::size_t max_frame_bytes)
    : delay_ns_(delay_ns),
      loss_fraction_(loss_pct / 100.0),
      random_(seed),
      max_frame_bytes_(max_frame_bytes) {
  if (delay_ns < 0) throw std::invalid_argument("delay line: negative delay");
  if (!(loss_pct >= 0.0 && loss_pct <= 100.0)) {
    throw std::invalid_argument("delay line: loss_pct " + std::to_string(loss_pct) +
                                " outside [0, 100]");
  }
  if (capacity == 0 || max_frame_bytes == 0) {
    throw std::invalid_argument("delay line: capacity and frame size must be positive");
  }
  storage_.resize(capacity * max_frame_bytes);
  slots_.resize(capacity);
}

// One draw per frame whenever loss is configured, so the pattern depends only on the order of
// arrival. 53 random bits give a uniform double in [0, 1) the same on every platform (the
// standard's distributions are not specified bit for bit).
bool DelayLine::Lose() {
  if (loss_fraction_ <= 0.0) return false;
  const double u = static_cast<double>(random_() >> 11) * 0x1.0p-53;
  return u < loss_fraction_;
}

bool DelayLine::Push(std::int64_t arrival_ns, const std::uint8_t* data, std::size_t bytes) {
  ++counters_.frames_in;
  if (Lose()) {
    ++counters_.dropped_loss;
    return false;
  }
  if (bytes > max_frame_bytes_) {
    ++counters_.dropped_oversize;
    return false;
  }
  if (count_ == slots_.size()) {
    ++counters_.dropped_overflow;
    return false;
  }
  const std::size_t at = (head_ + count_) % slots_.size();
  std::memcpy(storage_.data() + at * max_frame_bytes_, data, bytes);
  slots_[at] = Slot{bytes, arrival_ns + delay_ns_};
  ++count_;
  counters_.max_queue_depth = std::max(counters_.max_queue_depth, count_);
  return true;
}

DelayLine::Frame DelayLine::front() const {
  const Slot& s = slots_[head_];
  return Frame{storage_.data() + head_ * max_frame_bytes_, s.bytes, s.release_ns};
}

void DelayLine::Pop(std::int64_t sent_ns) {
  if (count_ == 0) return;
  lateness_.Record(sent_ns - slots_[head_].release_ns);
  head_ = (head_ + 1) % slots_.size();
  --count_;
  ++counters_.frames_out;
}

}  // namespace hgv::link
