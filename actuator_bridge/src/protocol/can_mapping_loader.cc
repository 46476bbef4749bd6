#include "hgv/can/can_mapping_loader.h"

#include <cmath>
#include <map>
#include <stdexcept>

#include "hgv/can/cannelloni_spec.h"

namespace hgv::can {
namespace {

const char* kMessageNames[] = {"command", "feedback", "heartbeat", "fault"};

MessageConfig* MessageOf(ServoChannelConfig& s, int k) {
  switch (k) {
    case 0:
      return &s.command;
    case 1:
      return &s.feedback;
    case 2:
      return &s.heartbeat;
    default:
      return &s.fault;
  }
}

void LoadMessage(const YamlReader& r, MessageConfig* m) {
  r.CheckKeys({"id", "data_id", "data_id_list"});
  const int64_t id = r.Integer("id");
  if (id < 0 || id > 0x7FF) r.Fail("id", "must be an 11-bit identifier 0..0x7FF");
  const int64_t data_id = r.Integer("data_id");
  if (data_id < 0 || data_id > 0xFFFF) r.Fail("data_id", "must be 0..0xFFFF");
  m->can_id = static_cast<uint32_t>(id);
  m->data_id = static_cast<uint16_t>(data_id);
  m->data_id_list.fill(static_cast<uint8_t>(data_id & 0xFF));
  if (r.Has("data_id_list")) {
    const auto list = r.Integers("data_id_list", 16);
    for (size_t i = 0; i < 16; ++i) {
      if (list[i] < 0 || list[i] > 0xFF) {
        r.Fail("data_id_list[" + std::to_string(i) + "]", "must be 0..0xFF");
      }
      m->data_id_list[i] = static_cast<uint8_t>(list[i]);
    }
  }
}

// Keys a servo may set itself or inherit from `defaults`.
const std::set<std::string> kChannelKeys = {
    "byte_order",         "deflection_deg_per_bit",    "rate_degps_per_bit",
    "gain_per_bit",       "bias_deg_per_bit",          "command_range_deg",
    "feedback_range_deg", "feedback_rate_limit_degps", "neutral_deg"};

void LoadChannelSettings(const YamlReader& r, ServoChannelConfig* s) {
  ScalingConfig& sc = s->scaling;
  const std::string order =
      r.Choice("byte_order", {"little_endian", "big_endian"},
               sc.byte_order == ByteOrder::kLittleEndian ? "little_endian" : "big_endian");
  sc.byte_order = order == "little_endian" ? ByteOrder::kLittleEndian : ByteOrder::kBigEndian;
  sc.deflection_deg_per_bit = r.PositiveDouble("deflection_deg_per_bit", sc.deflection_deg_per_bit);
  sc.rate_degps_per_bit = r.PositiveDouble("rate_degps_per_bit", sc.rate_degps_per_bit);
  sc.gain_per_bit = r.PositiveDouble("gain_per_bit", sc.gain_per_bit);
  sc.bias_deg_per_bit = r.PositiveDouble("bias_deg_per_bit", sc.bias_deg_per_bit);
  if (r.Has("command_range_deg")) {
    const auto v = r.Doubles("command_range_deg", 2);
    if (!(v[0] < v[1])) r.Fail("command_range_deg", "needs [min, max] with min < max");
    s->command_min_deg = v[0];
    s->command_max_deg = v[1];
  }
  if (r.Has("feedback_range_deg")) {
    const auto v = r.Doubles("feedback_range_deg", 2);
    if (!(v[0] < v[1])) r.Fail("feedback_range_deg", "needs [min, max] with min < max");
    s->feedback_min_deg = v[0];
    s->feedback_max_deg = v[1];
  }
  s->feedback_rate_limit_degps =
      r.PositiveDouble("feedback_rate_limit_degps", s->feedback_rate_limit_degps);
  s->neutral_deg = r.Double("neutral_deg", s->neutral_deg);
}

void Fail(const std::string& source, const std::string& key, const std::string& what) {
  throw ConfigError(source + ": " + key + ": " + what);
}

}  // namespace

CanMappingConfig LoadCanMapping(const YamlReader& root) {
  CanMappingConfig c = DefaultCanMapping();
  root.CheckKeys({"bus", "e2e", "timing", "failsafe", "defaults", "servos", "emulator"});

  if (root.Has("bus")) {
    const YamlReader r = root.Child("bus");
    r.CheckKeys({"backend", "interface", "bitrate_emulation_bps"});
    c.bus.backend = r.Choice("backend", {"socketcan", "cannelloni", "memory"}, c.bus.backend);
    c.bus.interface = r.String("interface", c.bus.interface);
    if (c.bus.backend == "cannelloni") {
      try {
        ParseCannelloniSpec(c.bus.interface);
      } catch (const std::invalid_argument& e) {
        r.Fail("interface", e.what());
      }
    }
    c.bus.bitrate_emulation_bps = r.Integer("bitrate_emulation_bps", 0);
    if (c.bus.bitrate_emulation_bps < 0 || c.bus.bitrate_emulation_bps > 1'000'000) {
      r.Fail("bitrate_emulation_bps", "must be 0 (off) or a classical CAN bit rate <= 1000000");
    }
  }
  if (root.Has("e2e")) {
    const YamlReader r = root.Child("e2e");
    r.CheckKeys({"profile", "data_id_mode", "max_delta_counter"});
    c.e2e.profile =
        r.Choice("profile", {"p11", "p22"}, "p11") == "p11" ? E2eProfile::kP11 : E2eProfile::kP22;
    c.e2e.data_id_mode = r.Choice("data_id_mode", {"both", "nibble"}, "nibble") == "both"
                             ? DataIdMode::kBoth
                             : DataIdMode::kNibble;
    const int64_t d = r.Integer("max_delta_counter", 1);
    if (d < 1 || d > 14) r.Fail("max_delta_counter", "must be 1..14");
    c.e2e.max_delta_counter = static_cast<int>(d);
  }
  if (root.Has("timing")) {
    const YamlReader r = root.Child("timing");
    r.CheckKeys({"command_period_s", "heartbeat_period_s", "heartbeat_timeout_s",
                 "feedback_timeout_s", "command_timeout_s"});
    TimingConfig& t = c.timing;
    t.command_period_s = r.PositiveDouble("command_period_s", t.command_period_s);
    t.heartbeat_period_s = r.PositiveDouble("heartbeat_period_s", t.heartbeat_period_s);
    t.heartbeat_timeout_s = r.PositiveDouble("heartbeat_timeout_s", t.heartbeat_timeout_s);
    t.feedback_timeout_s = r.PositiveDouble("feedback_timeout_s", t.feedback_timeout_s);
    t.command_timeout_s = r.PositiveDouble("command_timeout_s", t.command_timeout_s);
    if (t.heartbeat_timeout_s <= t.heartbeat_period_s) {
      r.Fail("heartbeat_timeout_s", "must exceed heartbeat_period_s");
    }
  }
  if (root.Has("failsafe")) {
    const YamlReader r = root.Child("failsafe");
    r.CheckKeys({"mode", "latch"});
    c.failsafe.mode = r.Choice("mode", {"hold_last", "neutral"}, "hold_last") == "neutral"
                          ? FailSafeMode::kNeutral
                          : FailSafeMode::kHoldLast;
    c.failsafe.latch = r.Bool("latch", false);
  }
  ServoChannelConfig defaults = c.servos[0];
  if (root.Has("defaults")) {
    const YamlReader r = root.Child("defaults");
    r.CheckKeys(kChannelKeys);
    LoadChannelSettings(r, &defaults);
  }
  const YamlReader servos = root.Child("servos");
  servos.CheckKeys({"aileron", "elevator", "rudder"});
  for (int i = 0; i < kSurfaceCount; ++i) {
    const YamlReader r = servos.Child(SurfaceName(i));
    std::set<std::string> allowed = kChannelKeys;
    for (const char* m : kMessageNames) allowed.insert(m);
    r.CheckKeys(allowed);
    ServoChannelConfig s = defaults;
    for (int k = 0; k < 4; ++k) LoadMessage(r.Child(kMessageNames[k]), MessageOf(s, k));
    LoadChannelSettings(r, &s);
    c.servos[i] = s;
  }
  ValidateCanMapping(c, root.source());
  return c;
}

CanMappingConfig LoadCanMappingFile(const std::string& file) {
  return LoadCanMapping(YamlReader::LoadFile(file));
}

void ValidateCanMapping(const CanMappingConfig& c, const std::string& source) {
  std::map<uint32_t, std::string> seen;
  for (int i = 0; i < kSurfaceCount; ++i) {
    ServoChannelConfig s = c.servos[i];
    const std::string base = std::string("servos.") + SurfaceName(i);
    for (int k = 0; k < 4; ++k) {
      const MessageConfig& m = *MessageOf(s, k);
      const std::string key = base + "." + kMessageNames[k];
      auto [it, inserted] = seen.emplace(m.can_id, key);
      if (!inserted) {
        Fail(source, key + ".id",
             "identifier " + std::to_string(m.can_id) + " already used by " + it->second);
      }
      if (c.e2e.profile == E2eProfile::kP11 && c.e2e.data_id_mode == DataIdMode::kNibble &&
          m.data_id > 0x0FFF) {
        Fail(source, key + ".data_id", "must be <= 0xFFF in P11 nibble mode (12 bits sent)");
      }
    }
    const ScalingConfig& sc = s.scaling;
    auto fits16 = [&](double lo, double hi, double per_bit, const std::string& key) {
      if (std::fabs(lo) / per_bit > 32767.0 || std::fabs(hi) / per_bit > 32767.0) {
        Fail(source, base + "." + key, "range does not fit the int16 field at this scaling");
      }
    };
    fits16(s.command_min_deg, s.command_max_deg, sc.deflection_deg_per_bit, "command_range_deg");
    fits16(s.feedback_min_deg, s.feedback_max_deg, sc.deflection_deg_per_bit, "feedback_range_deg");
    fits16(-s.feedback_rate_limit_degps, s.feedback_rate_limit_degps, sc.rate_degps_per_bit,
           "feedback_rate_limit_degps");
    if (s.neutral_deg < s.command_min_deg || s.neutral_deg > s.command_max_deg) {
      Fail(source, base + ".neutral_deg", "must lie within command_range_deg");
    }
  }
}

}  // namespace hgv::can
