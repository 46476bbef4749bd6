#include "dds_ping.h"

#include <chrono>
#include <stdexcept>

#include "hgv/dds/participant.h"
#include "hgv/dds/topic_reader.h"
#include "hgv/dds/topic_writer.h"
#include "hgv/dds/topics.h"
#include "hgv/dds/wakeup.h"
#include "hgv/realtime/clock.h"
#include "hgv/realtime/periodic_scheduler.h"

namespace hgv::latency {

namespace {

using PingType = msg::MeasurementPubSubType;
using PongType = msg::SurfaceCommandPubSubType;

std::chrono::nanoseconds Ns(double s) {
  return std::chrono::nanoseconds(static_cast<int64_t>(s * 1e9));
}

template <typename Pred>
void AwaitMatch(dds::Wakeup& wakeup, double timeout_s, Pred matched, const char* what) {
  if (!wakeup.WaitFor(Ns(timeout_s), matched)) {
    throw std::runtime_error(std::string("dds ping: ") + what + " not matched within " +
                             std::to_string(timeout_s) + " s");
  }
}

}  // namespace

DdsPingResult RunDdsPing(const DdsPingOptions& o) {
  if (o.count == 0) throw std::invalid_argument("dds ping: count must be > 0");
  if (o.rate_hz < 0.0) throw std::invalid_argument("dds ping: rate_hz must be >= 0");
  if (o.timeout_s <= 0.0) throw std::invalid_argument("dds ping: timeout_s must be > 0");
  dds::Wakeup wakeup;
  dds::DdsParticipant participant(o.qos_file, o.participant_profile, o.domain_id, "dds_ping");
  dds::TopicWriter<PingType> ping(participant, dds::kMeasurementTopic, &wakeup);
  dds::TopicReader<PongType> pong(participant, dds::kSurfaceCommandTopic, &wakeup);
  AwaitMatch(wakeup, o.match_timeout_s, [&] { return ping.matched() > 0 && pong.matched() > 0; },
             "the pong (measurement reader and surface_command writer)");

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
    if (!ping.Write(m)) {
      ++result.write_failures;
      continue;
    }
    if (timed) ++result.sent;
    int64_t t1 = 0;
    const bool answered = wakeup.WaitFor(Ns(o.timeout_s), [&] {
      while (pong.Take(answer)) {
        if (answer.stamp().step() == i) {
          t1 = realtime::MonotonicNowNs();
          return true;
        }
        ++result.stray;
      }
      return false;
    });
    if (!timed) continue;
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

uint64_t RunDdsPong(const DdsPingOptions& o, const std::atomic<bool>& stop) {
  dds::Wakeup wakeup;
  dds::DdsParticipant participant(o.qos_file, o.participant_profile, o.domain_id, "dds_pong");
  dds::TopicReader<PingType> ping(participant, dds::kMeasurementTopic, &wakeup);
  dds::TopicWriter<PongType> pong(participant, dds::kSurfaceCommandTopic, &wakeup);
  msg::Measurement m;
  msg::SurfaceCommand answer;
  uint64_t answers = 0;
  while (!stop.load(std::memory_order_relaxed)) {
    int64_t t_rx = 0;
    const bool got = wakeup.WaitFor(std::chrono::milliseconds(50), [&] {
      if (!ping.Take(m)) return false;
      t_rx = realtime::MonotonicNowNs();
      return true;
    });
    if (!got) continue;
    answer.stamp().step(m.stamp().step());
    answer.stamp().seq(answers);
    answer.stamp().source_time_ns(t_rx);
    if (pong.Write(answer)) ++answers;
  }
  return answers;
}

}  // namespace hgv::latency
