// Integrity without DDS-Security (bench.dds.security: off): rogue Fast DDS participants on the
// bench's domain, with the bench's own QoS profile, copy run_id and step and forge commands,
// feedback, faults, start/stop and a `failed` heartbeat in the plant's name. The run must be the
// clean run bit for bit, complete, with every forgery counted per topic in summary.json and
// nothing forged applied.
#include <gtest/gtest.h>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "hgv/dds/participant.h"
#include "hgv/dds/topic_writer.h"
#include "hgv/dds/topics.h"
#include "support/launcher_harness.h"

namespace hgv::test {
namespace launcher_integrity_test {

const std::string kQos = std::string(HGV_SOURCE_DIR) + "/config/qos/hgv_qos.xml";

// Outside the domains the launcher (1..200), the other tests (1..200) and the latency benchmark
// (100..229) pick; shared with the security test (230..232, the last ones Fast DDS's port
// arithmetic allows), which runs serially like this one: nobody else's samples count here.
int TestDomain() {
  return 230 + getpid() % 3;
}

// paper.yaml for 1 s, proposed controller, security off; `domain` < 0: the launcher's choice.
std::string Scenario(const std::string& actuator_path, int domain) {
  std::string bench =
      "bench:\n  actuator_path: " + actuator_path + "\n  dds:\n    qos_profiles: " + kQos + "\n";
  if (domain >= 0) bench += "    domain_id: " + std::to_string(domain) + "\n";
  bench +=
      std::string("  can:\n    mapping: ") + HGV_SOURCE_DIR + "/config/can/emulated_servos.yaml\n";
  if (actuator_path == "can")
    bench += "    backend: cannelloni\n  faults:\n    injection: bridge\n";
  return PaperVariant(1.0, "[proposed]", bench);
}

nlohmann::json Summary(const std::string& dir) {
  return nlohmann::json::parse(ReadText(dir + "/summary.json"));
}

// A participant that is not the bench's, named `name`, on the bench's profile without security.
class Rogue {
 public:
  Rogue(const std::string& name, int domain)
      : participant_(kQos, dds::kParticipantProfileShm, domain, name),
        control_(participant_, dds::kBenchControlTopic, &wakeup_),
        command_(participant_, dds::kSurfaceCommandTopic, &wakeup_),
        feedback_(participant_, dds::kActuatorFeedbackTopic, &wakeup_),
        fault_(participant_, dds::kFaultCommandTopic, &wakeup_),
        heartbeat_(participant_, dds::kHeartbeatTopic, &wakeup_) {
    // A start of 500 steps for the bench's first run, written before the bench is up
    // (transient-local): it must not cut the run short.
    msg::BenchControl start;
    dds::FillStamp(start.stamp(), 0, 0.0, 1, seq_);
    start.command(dds::kCommandStart);
    start.controller("proposed");
    start.steps(500);
    control_.Write(start);
  }

  // Step k: +20 deg commands and feedback, a +10 deg elevator bias, a stop or a start, and a
  // `failed` heartbeat in the plant's name, all stamped for run 1 and step k.
  void Forge(std::uint64_t k) {
    const double big = 20.0 * 3.141592653589793 / 180.0;
    msg::SurfaceCommand c;
    dds::FillStamp(c.stamp(), k, 0.0, 1, seq_);
    c.command_rad({big, big, big});
    command_.Write(c);
    msg::ActuatorFeedback f;
    dds::FillStamp(f.stamp(), k, 0.0, 1, seq_);
    f.position_rad({big, big, big});
    feedback_.Write(f);
    msg::FaultCommand fault;
    dds::FillStamp(fault.stamp(), 0, 0.0, 1, seq_);
    fault.command_id(1000 + static_cast<std::uint32_t>(k));
    fault.surface(1);
    fault.fault().mode(1);
    for (msg::FaultRamp* ramp : {&fault.fault().gain(), &fault.fault().bias_rad()}) {
      const double value = ramp == &fault.fault().gain() ? 1.0 : big / 2.0;
      ramp->before(value);
      ramp->start_value(value);
      ramp->end_value(value);
    }
    fault_.Write(fault);
    msg::BenchControl control;
    dds::FillStamp(control.stamp(), k, 0.0, 1, seq_);
    control.command(k % 2 == 0 ? dds::kCommandStop : dds::kCommandStart);
    control.steps(500);
    control_.Write(control);
    msg::Heartbeat hb;
    hb.participant("plant");
    dds::FillStamp(hb.stamp(), k, 0.0, 1, seq_);
    hb.state(static_cast<std::uint8_t>(dds::NodeState::kFailed));
    hb.detail("forged by a rogue");
    heartbeat_.Write(hb);
  }

 private:
  dds::Wakeup wakeup_;
  std::uint64_t seq_ = 0;
  dds::DdsParticipant participant_;
  dds::TopicWriter<msg::BenchControlPubSubType> control_;
  dds::TopicWriter<msg::SurfaceCommandPubSubType> command_;
  dds::TopicWriter<msg::ActuatorFeedbackPubSubType> feedback_;
  dds::TopicWriter<msg::FaultCommandPubSubType> fault_;
  dds::TopicWriter<msg::HeartbeatPubSubType> heartbeat_;
};

std::uint64_t Dropped(const nlohmann::json& summary, const std::string& topic) {
  return summary["integrity"]["dropped_per_topic"].value(topic, std::uint64_t{0});
}

// The clean run, then the same run with two rogues forging all the time: "rogue" (a name the
// bench does not know) and "bridge" (a bench name no participant of a plant-path run holds, so
// it is taken for the bridge: its heartbeat in the plant's name is what must be refused).
// Returns the rogue run's summary.
nlohmann::json RunWithRogues(const std::string& dir, const std::string& actuator_path,
                             std::uint64_t& forged_steps) {
  WriteText(dir + "/clean.yaml", Scenario(actuator_path, -1));
  const LauncherRun clean = RunLauncher(dir + "/clean.yaml", dir + "/clean");
  EXPECT_EQ(clean.exit_code, 0) << clean.output;
  const int domain = TestDomain();
  Rogue rogue("rogue", domain);
  std::unique_ptr<Rogue> bridge_name;
  if (actuator_path == "plant") bridge_name = std::make_unique<Rogue>("bridge", domain);
  WriteText(dir + "/scenario.yaml", Scenario(actuator_path, domain));
  std::uint64_t k = 0;
  const LauncherRun run = RunLauncher(dir + "/scenario.yaml", dir + "/run", [&](pid_t) {
    rogue.Forge(k);
    if (bridge_name) bridge_name->Forge(k);
    ++k;
    return false;
  });
  forged_steps = k;
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output.find("forged by a rogue"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("integrity: "), std::string::npos) << run.output;
  const nlohmann::json s = Summary(dir + "/run"), c = Summary(dir + "/clean");
  EXPECT_TRUE(s["complete"].get<bool>());
  EXPECT_EQ(s["controllers"]["proposed"]["control_steps"].get<std::uint64_t>(), 1000u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(s["controllers"]["proposed"]["sigma_deg"][i].get<double>(),
              c["controllers"]["proposed"]["sigma_deg"][i].get<double>())
        << "channel " << i;
  }
  EXPECT_EQ(ReadText(dir + "/run/history_proposed.csv"),
            ReadText(dir + "/clean/history_proposed.csv"))
      << "the rogues changed the run";
  EXPECT_EQ(c["integrity"]["dropped_total"].get<std::uint64_t>(), 0u) << c["integrity"].dump();
  // Every participant obeyed the launcher's start and stop only.
  const nlohmann::json& integrity = s["controllers"]["proposed"]["bench"]["integrity"];
  for (const char* name : {"plant", "controller"}) {
    EXPECT_EQ(integrity[name]["start"]["from"], "launcher") << integrity.dump();
    EXPECT_EQ(integrity[name]["start"]["steps"].get<std::uint64_t>(), 1000u) << integrity.dump();
    EXPECT_EQ(integrity[name]["stop"]["from"], "launcher") << integrity.dump();
  }
  return s;
}

TEST(LauncherIntegrity, RoguesOnThePlantPathChangeNothingAndAreCounted) {
  std::uint64_t forged = 0;
  const nlohmann::json s = RunWithRogues(TestDir("integrity_plant"), "plant", forged);
  ASSERT_GT(forged, 20u) << "the rogues forged too little to show anything";
  // The plant reads surface_command on this path; plant and controller read bench_control; the
  // launcher reads the heartbeats (the rogue's by writer, the "bridge"'s by its claim).
  EXPECT_GT(Dropped(s, dds::kSurfaceCommandTopic), 0u) << s["integrity"].dump();
  EXPECT_GT(Dropped(s, dds::kBenchControlTopic), 0u) << s["integrity"].dump();
  EXPECT_GT(Dropped(s, dds::kHeartbeatTopic), 0u) << s["integrity"].dump();
  const nlohmann::json& hb =
      s["controllers"]["proposed"]["bench"]["integrity"]["launcher"]["dropped"]["heartbeat"];
  bool claim_refused = false;
  for (const auto& [origin, o] : hb["origins"].items()) {
    if (origin.rfind("bridge ", 0) == 0) {
      claim_refused = o["reason"] == "heartbeat in another participant's name";
    }
  }
  EXPECT_TRUE(claim_refused) << hb.dump();
  // The scenario's three faults, in the plant's actuator model from 4 s: not within this 1 s run.
  const nlohmann::json& applied = s["integrity"]["faults_applied"]["proposed"];
  ASSERT_EQ(applied.size(), 3u) << applied.dump();
  for (const auto& f : applied) {
    EXPECT_EQ(f["applied_by"], "plant (actuator model)") << f.dump();
    EXPECT_EQ(f["requested_by"].get<std::string>().rfind("scenario (", 0), 0u) << f.dump();
    EXPECT_EQ(f["sim_time_s"].get<double>(), 4.0) << f.dump();
    EXPECT_EQ(f["step"].get<std::uint64_t>(), 4000u) << f.dump();
    EXPECT_FALSE(f["acted"].get<bool>()) << f.dump();
  }
}

TEST(LauncherIntegrity, RoguesOverCannelloniForgeNoFaultAndNoFeedback) {
  std::uint64_t forged = 0;
  const std::string dir = TestDir("integrity_can");
  const nlohmann::json s = RunWithRogues(dir, "can", forged);
  ASSERT_GT(forged, 20u) << "the rogue forged too little to show anything";
  EXPECT_GT(Dropped(s, dds::kSurfaceCommandTopic), 0u) << s["integrity"].dump();
  EXPECT_GT(Dropped(s, dds::kActuatorFeedbackTopic), 0u) << s["integrity"].dump();
  EXPECT_GT(Dropped(s, dds::kFaultCommandTopic), 0u) << s["integrity"].dump();
  // The bridge applied the scenario's three faults, each asked for by the launcher, and no other.
  const nlohmann::json& faults =
      s["controllers"]["proposed"]["bench"]["integrity"]["bridge"]["faults"];
  ASSERT_EQ(faults.size(), 3u) << faults.dump();
  for (const auto& f : faults) {
    EXPECT_EQ(f["requested_by"], "launcher") << f.dump();
    EXPECT_EQ(f["applied_by"], "bridge (command path)") << f.dump();
    EXPECT_TRUE(f["accepted"].get<bool>()) << f.dump();
    EXPECT_LT(f["command_id"].get<std::uint32_t>(), 1000u) << f.dump();
  }
  EXPECT_EQ(s["integrity"]["faults_applied"]["proposed"], faults);
}

}  // namespace launcher_integrity_test
}  // namespace hgv::test
