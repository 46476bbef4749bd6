#include "dds_ping.h"

#include <chrono>
#include <stdexcept>
#include <thread>

#include "dds_ping_links.h"
#include "hgv/dds/topics.h"
#include "hgv/realtime/clock.h"
#include "hgv/realtime/periodic_scheduler.h"

namespace hgv::latency {

namespace {

using PingType = msg::MeasurementPubSubType;
using PongType = msg::SurfaceCommandPubSubType;

std::chrono::nanoseconds Ns(double s) {
  return std::chrono::nanoseconds(static_cast<int64_t>(s * 1e9));
}

// Polled: a WaitSetLink has no listener to say so (and match-up is not timed).
template <typename Link>
void AwaitMatch(const Link& link, double timeout_s, const char* what) {
  const auto deadline = std::chrono::steady_clock::now() + Ns(timeout_s);
  while (!link.Matched()) {
    if (std::chrono::steady_clock::now() > deadline) {
      throw std::runtime_error(std::string("dds ping: ") + what + " not matched within " +
                               std::to_string(timeout_s) + " s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

template <typename Link>
DdsPingResult PingLoop(Link& link, const DdsPingOptions& o) {
  AwaitMatch(link, o.match_timeout_s, "the pong (measurement reader and surface_command writer)");
  DdsPingResult result;
  realtime::MonotonicClock clock;
  const bool paced = o.rate_hz > 0.0;
  realtime::PeriodicScheduler scheduler(
      clock, {paced ? static_cast<int64_t>(1e9 / o.rate_hz) : 1'000'000, 0});
  msg::Measurement m;
  msg::SurfaceCommand answer;
  scheduler.Start();
  const uint64_t total = o.warmup + o.count;
  for (uint64_t i = 0; i < total; ++i) {
    if (paced) scheduler.WaitNextCycle();
    const bool timed = i >= o.warmup;
    m.stamp().step(i);
    m.stamp().seq(i);
    const int64_t t0 = realtime::MonotonicNowNs();
    m.stamp().source_time_ns(t0);
    if (!link.Write(m)) {
      ++result.write_failures;
      continue;
    }
    const int64_t t_written = realtime::MonotonicNowNs();
    if (timed) ++result.sent;
    int64_t t1 = 0;
    const bool answered = link.WaitFor(Ns(o.timeout_s), [&] {
      while (link.Take(answer)) {
        if (answer.stamp().step() == i) {
          t1 = realtime::MonotonicNowNs();
          return true;
        }
        ++result.stray;
      }
      return false;
    });
    if (!timed) continue;
    result.write.Record(t_written - t0);
    if (!answered) {
      ++result.lost;
      continue;
    }
    const int64_t t_pong = answer.stamp().source_time_ns();
    result.rtt.Record(t1 - t0);
    result.forward.Record(t_pong - t0);
    result.backward.Record(t1 - t_pong);
  }
  return result;
}

template <typename Link>
uint64_t PongLoop(Link& link, const std::atomic<bool>& stop) {
  msg::Measurement m;
  msg::SurfaceCommand answer;
  uint64_t answers = 0;
  while (!stop.load(std::memory_order_relaxed)) {
    int64_t t_rx = 0;
    const bool got = link.WaitFor(std::chrono::milliseconds(50), [&] {
      if (!link.Take(m)) return false;
      t_rx = realtime::MonotonicNowNs();
      return true;
    });
    if (!got) continue;
    answer.stamp().step(m.stamp().step());
    answer.stamp().seq(answers);
    answer.stamp().source_time_ns(t_rx);
    if (link.Write(answer)) ++answers;
  }
  return answers;
}

dds::SecurityProfile SideSecurity(const DdsPingOptions& o, const std::string& side) {
  if (o.security_dir.empty()) return {};
  return {o.security_dir + "/" + side + ".xml", dds::SecurityProfileName(side)};
}

}  // namespace

const char* DdsWaitName(DdsWait wait) {
  return wait == DdsWait::kWaitSet ? "waitset" : "listener";
}

DdsWait ParseDdsWait(const std::string& word) {
  if (word == "listener") return DdsWait::kListener;
  if (word == "waitset") return DdsWait::kWaitSet;
  throw std::invalid_argument("dds ping: wait '" + word + "': must be listener or waitset");
}

DdsPingResult RunDdsPing(const DdsPingOptions& o) {
  if (o.count == 0) throw std::invalid_argument("dds ping: count must be > 0");
  if (o.rate_hz < 0.0) throw std::invalid_argument("dds ping: rate_hz must be >= 0");
  if (o.timeout_s <= 0.0) throw std::invalid_argument("dds ping: timeout_s must be > 0");
  dds::DdsParticipant participant(o.qos_file, o.participant_profile, o.domain_id, "dds_ping",
                                  SideSecurity(o, "latency_ping"));
  if (o.wait == DdsWait::kWaitSet) {
    WaitSetLink<PingType, PongType> link(participant, dds::kMeasurementTopic, o.ping_profile,
                                         dds::kSurfaceCommandTopic, o.pong_profile);
    return PingLoop(link, o);
  }
  ListenerLink<PingType, PongType> link(participant, dds::kMeasurementTopic, o.ping_profile,
                                        dds::kSurfaceCommandTopic, o.pong_profile);
  return PingLoop(link, o);
}

uint64_t RunDdsPong(const DdsPingOptions& o, const std::atomic<bool>& stop) {
  dds::DdsParticipant participant(o.qos_file, o.participant_profile, o.domain_id, "dds_pong",
                                  SideSecurity(o, "latency_pong"));
  if (o.wait == DdsWait::kWaitSet) {
    WaitSetLink<PongType, PingType> link(participant, dds::kSurfaceCommandTopic, o.pong_profile,
                                         dds::kMeasurementTopic, o.ping_profile);
    return PongLoop(link, stop);
  }
  ListenerLink<PongType, PingType> link(participant, dds::kSurfaceCommandTopic, o.pong_profile,
                                        dds::kMeasurementTopic, o.ping_profile);
  return PongLoop(link, stop);
}

}  // namespace hgv::latency
