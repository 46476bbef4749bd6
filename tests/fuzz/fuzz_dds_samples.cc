// libFuzzer target: arbitrary field values (NaN, inf, huge steps, wrong run ids, stale and
// repeated sequence numbers, out-of-range enums, long strings) in the samples the participants
// take, through the checks that decide what a sample does (hgv/dds/sample_checks.h), the bridge's
// fault command handling (ApplyFaultCommand and the command-path injector) and a reader's writer
// admission (hgv/dds/writer_guard.h). Each input is a sequence of samples chosen by the fuzzer; the
// state they update persists over the input. Findings: a crash, a sanitizer report, or a broken
// invariant (std::abort): a start that is taken twice or for another run, a heartbeat that passes
// in another participant's name, a recorder step outside the plan, an accepted fault that turns a
// finite command into a non-finite one, a writer admitted that the directory does not name.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

#include "hgv/actuator/command_fault_injector.h"
#include "hgv/dds/fault_messages.h"
#include "hgv/dds/sample_checks.h"
#include "hgv/dds/topics.h"
#include "hgv/dds/writer_guard.h"

namespace {

using namespace hgv;

// The fuzzer's bytes as field values; past the end every read is 0.
class Bytes {
 public:
  Bytes(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  bool empty() const { return at_ >= size_; }
  uint8_t U8() { return at_ < size_ ? data_[at_++] : 0; }
  uint64_t U64() {
    uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v = (v << 8) | U8();
    return v;
  }
  // Often a special value (NaN, inf, huge, denormal), else any bit pattern.
  double Double() {
    static const double kSpecial[] = {std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::infinity(),
                                      -std::numeric_limits<double>::infinity(),
                                      std::numeric_limits<double>::max(),
                                      -std::numeric_limits<double>::max(),
                                      std::numeric_limits<double>::denorm_min(),
                                      0.0,
                                      1.0,
                                      1e300,
                                      0.3};
    const uint8_t pick = U8();
    if (pick < 10 * 16) return kSpecial[pick % 10];
    const uint64_t bits = U64();
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }
  // Up to 300 characters (longer than every bounded string field), any bytes but NUL.
  std::string Text() {
    const size_t n = U8() + (U8() % 2) * 45;
    std::string s;
    for (size_t i = 0; i < n && !empty(); ++i) s.push_back(static_cast<char>(U8() | 1));
    return s;
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t at_ = 0;
};

void Require(bool ok) {
  if (!ok) std::abort();
}

void FillStamp(Bytes& in, msg::Stamp& s) {
  s.step(in.U64());
  s.seq(in.U64());
  s.source_time_ns(static_cast<int64_t>(in.U64()));
  s.sim_time_s(in.Double());
  s.run_id(static_cast<uint32_t>(in.U8() % 4));  // run ids 0..3: this run is 1
}

// A bounded string field takes at most its bound: longer text is cut, as the wire would.
template <std::size_t N>
void SetText(eprosima::fastrtps::fixed_string<N>& field, const std::string& text) {
  field = text.substr(0, N).c_str();
}

struct State {
  bool started = false, stopped = false;
  actuator::CommandFaultInjector injector;
  dds::ParticipantDirectory directory;
  dds::ReaderGuard guard{&directory, "fuzz", dds::kSurfaceCommandTopic,
                         dds::ExpectedWritersOf(dds::kSurfaceCommandTopic), /*log=*/false};
  uint64_t joined = 0;
};

constexpr uint32_t kRun = 1;
constexpr uint64_t kPlanned = 1000;

void Control(Bytes& in, State& st) {
  msg::BenchControl c;
  FillStamp(in, c.stamp());
  c.command(in.U8() % 4);
  SetText(c.controller(), in.Text());
  c.steps(in.U64() % 3 == 0 ? 0 : in.U64());
  const dds::ControlDecision d = dds::AcceptControl(c, kRun, st.started, st.stopped);
  if (d == dds::ControlDecision::kStart) {
    Require(!st.started && !st.stopped && c.stamp().run_id() == kRun && c.steps() > 0);
    st.started = true;
  }
  if (d == dds::ControlDecision::kStop) {
    Require(c.stamp().run_id() == kRun);
    st.stopped = true;
  }
}

void Heartbeat(Bytes& in) {
  static const char* kWriters[] = {"plant", "controller", "bridge", "rogue"};
  msg::Heartbeat hb;
  SetText(hb.participant(), in.U8() % 2 ? std::string(kWriters[in.U8() % 4]) : in.Text());
  FillStamp(in, hb.stamp());
  hb.state(in.U8());
  SetText(hb.detail(), in.Text());
  const char* writer = kWriters[in.U8() % 4];
  if (dds::AcceptHeartbeat(hb, writer, kRun) == dds::HeartbeatDecision::kAccept) {
    Require(std::strcmp(hb.participant().c_str(), writer) == 0 && hb.stamp().run_id() == kRun &&
            hb.state() <= 4);
  }
}

void Answer(Bytes& in, State& st) {
  msg::Stamp s;
  FillStamp(in, s);
  const uint64_t k = in.U8() % 2 ? s.step() : in.U64();
  if (dds::IsAnswerOf(s, k, kRun)) Require(s.step() == k && s.run_id() == kRun);
  if (dds::AcceptRecordStep(s.step(), st.joined, kPlanned)) {
    Require(s.step() >= st.joined && s.step() < kPlanned);
    if (s.step() == st.joined) ++st.joined;
  }
}

void FaultRamp(Bytes& in, msg::FaultRamp& r) {
  r.before(in.Double());
  r.start_value(in.Double());
  r.end_value(in.Double());
  r.t_start_s(in.Double());
  r.t_end_s(in.Double());
}

void Fault(Bytes& in, State& st) {
  msg::FaultCommand c;
  FillStamp(in, c.stamp());
  c.command_id(static_cast<uint32_t>(in.U64()));
  c.surface(in.U8() % 5);
  c.fault().mode(in.U8() % 6);
  FaultRamp(in, c.fault().gain());
  FaultRamp(in, c.fault().bias_rad());
  c.fault().t_start_s(in.Double());
  c.fault().stuck_at_given_position(in.U8() % 2);
  c.fault().stuck_position_rad(in.Double());
  c.fault().floating_time_constant_s(in.Double());
  const msg::FaultAck ack = dds::ApplyFaultCommand(c, st.injector, "bridge (command path)");
  Require(ack.command_id() == c.command_id() && ack.reason().size() <= 128);
  if (ack.accepted()) Require(c.surface() <= 2 && c.fault().mode() <= 3);
  // A step of the command path: an accepted fault keeps a finite command finite.
  const double t_s = static_cast<double>(in.U8()) * 0.01 + (in.U8() % 2 ? 5.0 : 0.0);
  const std::array<double, 3> u = {0.1 * (in.U8() % 7), -0.2, 0.35};
  const std::array<double, 3> positions = {0.0, 0.01, -0.01};
  const std::array<double, 3> out = st.injector.Apply(u, t_s, positions);
  for (double v : out) Require(std::isfinite(v));
}

void Discovery(Bytes& in, State& st) {
  static const char* kNames[] = {"controller", "plant", "rogue", "bridge"};
  dds::GuidPrefix p{};
  p[11] = in.U8() % 12;
  const uint8_t op = in.U8() % 3;
  if (op == 0) st.directory.Discovered(p, kNames[in.U8() % 4]);
  if (op == 1) st.directory.Removed(p);
  const char* name = st.guard.Admit(p);
  if (name != nullptr) Require(std::strcmp(name, "controller") == 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes in(data, size);
  State st;
  for (int n = 0; n < 64 && !in.empty(); ++n) {
    switch (in.U8() % 5) {
      case 0:
        Control(in, st);
        break;
      case 1:
        Heartbeat(in);
        break;
      case 2:
        Answer(in, st);
        break;
      case 3:
        Fault(in, st);
        break;
      default:
        Discovery(in, st);
        break;
    }
  }
  return 0;
}
