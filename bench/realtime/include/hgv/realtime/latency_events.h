#pragma once
// The timestamped events of one loop step, defined once. Event 0 is the plant's scheduled release;
// events 1..10 are the hops of the loop in the order a step travels. The hop named after event i
// is the time from event i-1 to event i of the same step; the loop is event 1 to event 10.
// All timestamps are CLOCK_MONOTONIC ns of one host (CAN receive events use the kernel's receive
// timestamp where the backend has one).

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace hgv::realtime {

enum class LatencyEvent : uint8_t {
  kPlantCycleRelease = 0,
  kPlantPublishesMeasurements = 1,
  kControllerReceivesMeasurements = 2,
  kControllerPublishesCommand = 3,
  kBridgeReceivesCommand = 4,
  kCanCommandSent = 5,
  kServoReceivesCommand = 6,
  kServoSendsFeedback = 7,
  kBridgeReceivesFeedback = 8,
  kBridgePublishesFeedback = 9,
  kPlantReceivesFeedback = 10,
};

inline constexpr int kLatencyEventCount = 11;
inline constexpr LatencyEvent kLoopStart = LatencyEvent::kPlantPublishesMeasurements;
inline constexpr LatencyEvent kLoopEnd = LatencyEvent::kPlantReceivesFeedback;

struct LatencyEventInfo {
  LatencyEvent event;
  std::string_view name;  // key in latency.json: hops.<name>
  std::string_view hop;   // what the hop ending at this event measures
};

inline constexpr std::array<LatencyEventInfo, kLatencyEventCount> kLatencyEvents{{
    {LatencyEvent::kPlantCycleRelease, "plant_cycle_release", "(reference: scheduled release)"},
    {LatencyEvent::kPlantPublishesMeasurements, "plant_publishes_measurements",
     "plant release -> measurements ready to write (plant step)"},
    {LatencyEvent::kControllerReceivesMeasurements, "controller_receives_measurements",
     "DDS measurements, plant -> controller (write call + delivery)"},
    {LatencyEvent::kControllerPublishesCommand, "controller_publishes_command", "controller step"},
    {LatencyEvent::kBridgeReceivesCommand, "bridge_receives_command",
     "DDS command, controller -> bridge (write call + delivery)"},
    {LatencyEvent::kCanCommandSent, "can_command_sent", "bridge encodes and writes CAN"},
    {LatencyEvent::kServoReceivesCommand, "servo_receives_command", "CAN command frame"},
    {LatencyEvent::kServoSendsFeedback, "servo_sends_feedback", "servo step"},
    {LatencyEvent::kBridgeReceivesFeedback, "bridge_receives_feedback", "CAN feedback frame"},
    {LatencyEvent::kBridgePublishesFeedback, "bridge_publishes_feedback",
     "bridge decodes and publishes"},
    {LatencyEvent::kPlantReceivesFeedback, "plant_receives_feedback",
     "DDS feedback, bridge -> plant (write call + delivery)"},
}};

inline constexpr int EventIndex(LatencyEvent e) {
  return static_cast<int>(e);
}
inline constexpr std::string_view EventName(LatencyEvent e) {
  return kLatencyEvents[static_cast<size_t>(e)].name;
}
std::optional<LatencyEvent> EventFromName(std::string_view name);
std::optional<LatencyEvent> EventFromIndex(int index);

}  // namespace hgv::realtime
