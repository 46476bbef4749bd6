#include "hgv/config/can_mapping_loader.h"

#include <cmath>
#include <map>
#include <stdexcept>

#include "hgv/can/cannelloni_spec.h"
#include "hgv/config/enum_table.h"

namespace hgv::config {
namespace {

using can::ServoChannelConfig;

const char* kMessageNames[] = {"command", "feedback", "heartbeat", "fault"};

const EnumTable<std::string> kBusBackends{
    {"socketcan", "socketcan"}, {"cannelloni", "cannelloni"}, {"memory", "memory"}};
const EnumTable<can::ByteOrder> kByteOrders{{can::ByteOrder::kLittleEndian, "little_endian"},
                                            {can::ByteOrder::kBigEndian, "big_endian"}};
const EnumTable<can::E2eProfile> kE2eProfiles{{can::E2eProfile::kP11, "p11"},
                                              {can::E2eProfile::kP22, "p22"}};
const EnumTable<can::DataIdMode> kDataIdModes{{can::DataIdMode::kBoth, "both"},
                                              {can::DataIdMode::kNibble, "nibble"}};

can::MessageConfig* MessageOf(ServoChannelConfig& s, int k) {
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

void ReadMessage(YamlReader r, can::MessageConfig* m) {
  m->can_id = static_cast<uint32_t>(r.IntegerIn("id", 0, 0, 0x7FF));  // 11-bit identifier
  const std::int64_t data_id = r.Integer("data_id");
  if (data_id < 0 || data_id > 0xFFFF) r.Fail("data_id", "must be 0..0xFFFF");
  m->data_id = static_cast<uint16_t>(data_id);
  m->data_id_list.fill(static_cast<uint8_t>(data_id & 0xFF));
  if (r.Has("data_id_list")) {
    const std::vector<YamlReader> list = r.List("data_id_list", 16);
    for (std::size_t i = 0; i < 16; ++i) {
      const std::int64_t v = list[i].AsInteger();
      if (v < 0 || v > 0xFF) list[i].FailHere("must be 0..0xFF");
      m->data_id_list[i] = static_cast<uint8_t>(v);
    }
  }
  r.Finish();
}

void ReadRange(YamlReader& r, const std::string& key, double& min, double& max) {
  if (!r.Has(key)) return;
  const std::vector<double> v = r.Numbers(key, 2);
  if (!(v[0] < v[1])) r.Fail(key, "needs [min, max] with min < max");
  min = v[0];
  max = v[1];
}

// The keys a servo may set itself or inherit from `defaults`.
void ReadChannelSettings(YamlReader& r, ServoChannelConfig* s) {
  can::ScalingConfig& sc = s->scaling;
  sc.byte_order = r.Enum("byte_order", kByteOrders, sc.byte_order);
  sc.deflection_deg_per_bit = r.PositiveNumber("deflection_deg_per_bit", sc.deflection_deg_per_bit);
  sc.rate_degps_per_bit = r.PositiveNumber("rate_degps_per_bit", sc.rate_degps_per_bit);
  sc.gain_per_bit = r.PositiveNumber("gain_per_bit", sc.gain_per_bit);
  sc.bias_deg_per_bit = r.PositiveNumber("bias_deg_per_bit", sc.bias_deg_per_bit);
  ReadRange(r, "command_range_deg", s->command_min_deg, s->command_max_deg);
  ReadRange(r, "feedback_range_deg", s->feedback_min_deg, s->feedback_max_deg);
  s->feedback_rate_limit_degps =
      r.PositiveNumber("feedback_rate_limit_degps", s->feedback_rate_limit_degps);
  s->neutral_deg = r.Number("neutral_deg", s->neutral_deg);
  if (r.Has("initial_deg")) s->initial_deg = r.Number("initial_deg");
}

void ReadBus(YamlReader r, can::BusConfig& bus) {
  bus.backend = r.Enum("backend", kBusBackends, bus.backend);
  bus.interface = r.String("interface", bus.interface);
  if (bus.backend == "cannelloni") {
    try {
      can::ParseCannelloniSpec(bus.interface);
    } catch (const std::invalid_argument& e) {
      r.Fail("interface", e.what());
    }
  }
  bus.bitrate_emulation_bps = r.Integer("bitrate_emulation_bps", 0);
  if (bus.bitrate_emulation_bps < 0 || bus.bitrate_emulation_bps > 1'000'000) {
    r.Fail("bitrate_emulation_bps", "must be 0 (off) or a classical CAN bit rate <= 1000000");
  }
  r.Finish();
}

void ReadE2e(YamlReader r, can::E2eConfig& e2e) {
  e2e.profile = r.Enum("profile", kE2eProfiles, can::E2eProfile::kP11);
  e2e.data_id_mode = r.Enum("data_id_mode", kDataIdModes, can::DataIdMode::kNibble);
  e2e.max_delta_counter = static_cast<int>(r.IntegerIn("max_delta_counter", 1, 1, 14));
  r.Finish();
}

void ReadTiming(YamlReader r, can::TimingConfig& t) {
  t.command_period_s = r.PositiveNumber("command_period_s", t.command_period_s);
  t.heartbeat_period_s = r.PositiveNumber("heartbeat_period_s", t.heartbeat_period_s);
  t.heartbeat_timeout_s = r.PositiveNumber("heartbeat_timeout_s", t.heartbeat_timeout_s);
  t.feedback_timeout_s = r.PositiveNumber("feedback_timeout_s", t.feedback_timeout_s);
  t.command_timeout_s = r.PositiveNumber("command_timeout_s", t.command_timeout_s);
  t.bus_off_confirm_s = r.PositiveNumber("bus_off_confirm_s", t.bus_off_confirm_s);
  if (t.heartbeat_timeout_s <= t.heartbeat_period_s) {
    r.Fail("heartbeat_timeout_s", "must exceed heartbeat_period_s");
  }
  r.Finish();
}

void ReadRunStart(YamlReader r, can::RunStartConfig& s) {
  s.enabled = r.Bool("enabled", s.enabled);
  s.tolerance_deg = r.PositiveNumber("tolerance_deg", s.tolerance_deg);
  s.still_degps = r.PositiveNumber("still_degps", s.still_degps);
  s.settle_commands = static_cast<int>(r.IntegerIn("settle_commands", s.settle_commands, 1, 1000));
  s.max_commands = static_cast<int>(r.IntegerIn("max_commands", s.max_commands, 1, 1000000));
  s.answer_timeout_s = r.PositiveNumber("answer_timeout_s", s.answer_timeout_s);
  if (s.max_commands < s.settle_commands) r.Fail("max_commands", "must be >= settle_commands");
  r.Finish();
}

void ReadModelCheck(YamlReader r, can::ModelCheckConfig& m) {
  m.enabled = r.Bool("enabled", m.enabled);
  m.tolerance_deg = r.PositiveNumber("tolerance_deg", m.tolerance_deg);
  m.fatal = r.Bool("fatal", m.fatal);
  r.Finish();
}

void ReadFailSafe(YamlReader r, can::FailSafeConfig& f) {
  f.mode = r.Enum("mode", kFailSafeModes, can::FailSafeMode::kHoldLast);
  f.latch = r.Bool("latch", false);
  r.Finish();
}

void ReadServos(YamlReader servos, const ServoChannelConfig& defaults,
                std::array<ServoChannelConfig, can::kSurfaceCount>& out) {
  for (int i = 0; i < can::kSurfaceCount; ++i) {
    YamlReader r = servos.Map(can::SurfaceName(i));
    ServoChannelConfig s = defaults;
    for (int k = 0; k < 4; ++k) ReadMessage(r.Map(kMessageNames[k]), MessageOf(s, k));
    ReadChannelSettings(r, &s);
    r.Finish();
    out[i] = s;
  }
  servos.Finish();
}

}  // namespace

const EnumTable<can::FailSafeMode> kFailSafeModes{{can::FailSafeMode::kHoldLast, "hold_last"},
                                                  {can::FailSafeMode::kNeutral, "neutral"}};

can::CanMappingConfig ReadCanMapping(YamlReader& root) {
  can::CanMappingConfig c = can::DefaultCanMapping();
  if (root.Has("bus")) ReadBus(root.Map("bus"), c.bus);
  if (root.Has("e2e")) ReadE2e(root.Map("e2e"), c.e2e);
  if (root.Has("timing")) ReadTiming(root.Map("timing"), c.timing);
  if (root.Has("failsafe")) ReadFailSafe(root.Map("failsafe"), c.failsafe);
  if (root.Has("run_start")) ReadRunStart(root.Map("run_start"), c.run_start);
  if (root.Has("model_check")) ReadModelCheck(root.Map("model_check"), c.model_check);
  ServoChannelConfig defaults = c.servos[0];
  if (root.Has("defaults")) {
    YamlReader r = root.Map("defaults");
    ReadChannelSettings(r, &defaults);
    r.Finish();
  }
  ReadServos(root.Map("servos"), defaults, c.servos);
  ValidateCanMapping(c, root.file());
  return c;
}

can::CanMappingConfig LoadCanMappingFile(const std::string& file) {
  YamlReader root = YamlReader::LoadFile(file);
  const can::CanMappingConfig c = ReadCanMapping(root);
  root.Has("emulator");  // the emulator's own section (LoadEmulatorConfig)
  root.Finish();
  return c;
}

void ValidateCanMapping(const can::CanMappingConfig& c, const std::string& source) {
  const auto fail = [&source](const std::string& key, const std::string& what) {
    throw ConfigError(source + ": " + key + ": " + what);
  };
  std::map<uint32_t, std::string> seen;
  for (int i = 0; i < can::kSurfaceCount; ++i) {
    ServoChannelConfig s = c.servos[i];
    const std::string base = std::string("servos.") + can::SurfaceName(i);
    for (int k = 0; k < 4; ++k) {
      const can::MessageConfig& m = *MessageOf(s, k);
      const std::string key = base + "." + kMessageNames[k];
      auto [it, inserted] = seen.emplace(m.can_id, key);
      if (!inserted) {
        fail(key + ".id",
             "identifier " + std::to_string(m.can_id) + " already used by " + it->second);
      }
      if (c.e2e.profile == can::E2eProfile::kP11 &&
          c.e2e.data_id_mode == can::DataIdMode::kNibble && m.data_id > 0x0FFF) {
        fail(key + ".data_id", "must be <= 0xFFF in P11 nibble mode (12 bits sent)");
      }
    }
    const can::ScalingConfig& sc = s.scaling;
    const auto fits16 = [&](double lo, double hi, double per_bit, const std::string& key) {
      if (std::fabs(lo) / per_bit > 32767.0 || std::fabs(hi) / per_bit > 32767.0) {
        fail(base + "." + key, "range does not fit the int16 field at this scaling");
      }
    };
    fits16(s.command_min_deg, s.command_max_deg, sc.deflection_deg_per_bit, "command_range_deg");
    fits16(s.feedback_min_deg, s.feedback_max_deg, sc.deflection_deg_per_bit, "feedback_range_deg");
    fits16(-s.feedback_rate_limit_degps, s.feedback_rate_limit_degps, sc.rate_degps_per_bit,
           "feedback_rate_limit_degps");
    if (s.neutral_deg < s.command_min_deg || s.neutral_deg > s.command_max_deg) {
      fail(base + ".neutral_deg", "must lie within command_range_deg");
    }
    if (s.InitialDeg() < s.command_min_deg || s.InitialDeg() > s.command_max_deg) {
      fail(base + ".initial_deg", "must lie within command_range_deg");
    }
  }
}

}  // namespace hgv::config
