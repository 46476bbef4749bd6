#pragma once
// The launcher as fault injector's commander (bench.faults.injection: bridge): sends the scenario's
// fault of each surface to the bridge on fault_command (reliable, transient-local) and collects
// the bridge's acknowledgements on fault_ack. The run starts only once every surface's fault is
// acknowledged as applied, so faults act from step 0 exactly as configured; a refusal stops the
// start naming the surface and the reason. What was acknowledged goes into summary.json.

#include <array>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "hgv/actuator/fault_profile.h"
#include "hgv/dds/participant.h"
#include "hgv/dds/topic_reader.h"
#include "hgv/dds/topic_writer.h"
#include "hgv/dds/topics.h"
#include "hgv/dds/wakeup.h"

namespace hgv::launcher {

class FaultCommander {
 public:
  FaultCommander(dds::DdsParticipant& participant, dds::Wakeup* wakeup);

  // One command per surface, stamped with run_id (a bridge takes only its own run's). Forgets
  // the acks of earlier runs.
  void Send(std::uint32_t run_id, const std::array<actuator::SurfaceFault, 3>& faults);
  void Poll();

  bool complete() const { return acks_.size() == sent_.size(); }  // every command answered
  std::string Rejections() const;                                 // "" or "aileron: reason; ..."
  std::string Missing() const;                                    // the surfaces not answered yet
  std::string error() const;  // QoS problems of the two entities
  // {"injector", "surfaces": {aileron: {command_id, accepted, mode, reason, applied}}}.
  nlohmann::json Summary() const;

 private:
  dds::TopicWriter<msg::FaultCommandPubSubType> command_;
  dds::TopicReader<msg::FaultAckPubSubType> ack_;
  std::uint32_t run_id_ = 0;
  std::uint32_t next_id_ = 1;
  std::uint64_t seq_ = 0;
  std::map<std::uint32_t, int> sent_;  // command id -> surface
  std::map<int, msg::FaultAck> acks_;  // surface -> its ack
};

}  // namespace hgv::launcher
