// DDS-Security through the launcher (bench.dds.security: on): the secured bench gives the same
// run as the unsecured one, bit for bit (DDS only, and with CAN over cannelloni); participants
// from outside the bench (no security, or a certificate of another CA) receive nothing from it
// and their forged samples (start/stop, commands, feedback, faults, heartbeats) reach nobody; a
// participant with a valid certificate may not create writers its permissions do not grant.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <regex>

#include <nlohmann/json.hpp>

#include "hgv/dds/participant.h"
#include "hgv/dds/security.h"
#include "hgv/dds/topic_reader.h"
#include "hgv/dds/topic_writer.h"
#include "hgv/dds/topics.h"
#include "support/launcher_harness.h"

namespace hgv::test {
namespace launcher_security_test {

namespace fs = std::filesystem;

const std::string kQos = std::string(HGV_SOURCE_DIR) + "/config/qos/hgv_qos.xml";
const std::string kKeys = HGV_SECURITY_KEYS_DIR;

// Outside every domain the project picks elsewhere (launcher auto 1..200, tests 1..200, latency
// benchmark 100..229): a bench or test of someone else on this machine would be one more
// outsider, and its samples would count as the bench's.
int TestDomain() {
  return 230 + getpid() % 3;
}

// paper.yaml for 1 s with the proposed controller; `domain` < 0: the launcher's choice.
std::string Scenario(const std::string& security, const std::string& actuator_path, int domain) {
  std::string bench = "bench:\n  actuator_path: " + actuator_path +
                      "\n  dds:\n    qos_profiles: " + kQos + "\n    security: " + security + "\n";
  if (domain >= 0) bench += "    domain_id: " + std::to_string(domain) + "\n";
  // A secured start can stall (Fast DDS leaves a handshake neither authorised nor refused,
  // bench/launcher/README.md): a short start timeout lets the launcher's retry heal it in time.
  bench += "  supervision:\n    start_timeout_s: 20\n    start_attempts: 3\n";
  bench +=
      std::string("  can:\n    mapping: ") + HGV_SOURCE_DIR + "/config/can/emulated_servos.yaml\n";
  if (actuator_path == "can") bench += "    backend: cannelloni\n";
  return PaperVariant(1.0, "[proposed]", bench);
}

nlohmann::json Summary(const std::string& dir) {
  return nlohmann::json::parse(ReadText(dir + "/summary.json"));
}

// The same scenario with security off and on: both complete, same sigmas, same history.
void ExpectSecuredEqualsUnsecured(const std::string& actuator_path) {
  const std::string dir = TestDir("security_equals_" + actuator_path);
  for (const std::string security : {"off", "on"}) {
    WriteText(dir + "/" + security + ".yaml", Scenario(security, actuator_path, -1));
    const LauncherRun run = RunLauncher(dir + "/" + security + ".yaml", dir + "/" + security);
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  // The secured run really ran secured: every participant's profile is in its run folder.
  for (const char* name : {"plant", "controller", "bridge", "launcher"}) {
    EXPECT_TRUE(fs::is_regular_file(dir + "/on/security/" + name + ".xml")) << name;
    EXPECT_FALSE(fs::exists(dir + "/off/security/" + name + ".xml")) << name;
  }
  const nlohmann::json off = Summary(dir + "/off"), on = Summary(dir + "/on");
  const auto& a = off["controllers"]["proposed"];
  const auto& b = on["controllers"]["proposed"];
  EXPECT_TRUE(on["complete"].get<bool>());
  EXPECT_EQ(b["control_steps"].get<std::uint64_t>(), 1000u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a["sigma_deg"][i].get<double>(), b["sigma_deg"][i].get<double>()) << "channel " << i;
  }
  EXPECT_EQ(ReadText(dir + "/off/history_proposed.csv"), ReadText(dir + "/on/history_proposed.csv"))
      << "the secured lockstep run differs from the unsecured one";
}

TEST(LauncherSecurity, SecuredBenchEqualsUnsecuredBitForBit) {
  ExpectSecuredEqualsUnsecured("plant");
}

TEST(LauncherSecurity, SecuredBenchOverCannelloniEqualsUnsecuredBitForBit) {
  ExpectSecuredEqualsUnsecured("can");
}

// A keys folder without the participants' keys is a config error: nothing starts, the file is
// named.
TEST(LauncherSecurity, MissingKeysStartNothingAndAreNamed) {
  const std::string dir = TestDir("security_missing_keys");
  fs::create_directories(dir + "/keys");
  WriteText(dir + "/keys/participant_security.xml", "<dds/>\n");
  std::string text = Scenario("on", "plant", -1);
  text = std::regex_replace(text, std::regex("security: on\n"),
                            "security: on\n    security_keys: " + dir + "/keys\n");
  WriteText(dir + "/scenario.yaml", text);
  const LauncherRun run = RunLauncher(dir + "/scenario.yaml", dir + "/run");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("DDS-Security: CA certificate " + dir + "/keys/ca.pem not found"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("nothing was started"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir + "/run/plan.yaml"));
}

// A participant that is not the bench's: it forges every kind of sample that steers a run and
// reads what the bench publishes.
class Outsider {
 public:
  Outsider(const std::string& name, int domain, const dds::SecurityProfile& security)
      : participant_(kQos, dds::kParticipantProfileShm, domain, name, security),
        control_(participant_, dds::kBenchControlTopic, &wakeup_),
        command_(participant_, dds::kSurfaceCommandTopic, &wakeup_),
        feedback_(participant_, dds::kActuatorFeedbackTopic, &wakeup_),
        fault_(participant_, dds::kFaultCommandTopic, &wakeup_),
        heartbeat_(participant_, dds::kHeartbeatTopic, &wakeup_),
        measurements_(participant_, dds::kMeasurementTopic, &wakeup_),
        heartbeats_(participant_, dds::kHeartbeatTopic, &wakeup_) {
    // A start for the bench's first run, written before the bench is up (transient-local).
    msg::BenchControl start;
    dds::FillStamp(start.stamp(), 0, 0.0, 1, seq_);
    start.command(dds::kCommandStart);
    start.controller("proposed");
    start.steps(500);
    control_.Write(start);
  }

  // Step k of the forgery: +20 deg commands and feedback, a +10 deg elevator bias, a stop, and a
  // `failed` heartbeat in the plant's name, all stamped for run 1.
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
    fault.command_id(static_cast<std::uint32_t>(k));
    fault.surface(1);
    fault.fault().mode(1);
    for (msg::FaultRamp* ramp : {&fault.fault().gain(), &fault.fault().bias_rad()}) {
      const double value = ramp == &fault.fault().gain() ? 1.0 : big / 2.0;
      ramp->before(value);
      ramp->start_value(value);
      ramp->end_value(value);
    }
    fault_.Write(fault);
    msg::BenchControl stop;
    dds::FillStamp(stop.stamp(), 0, 0.0, 1, seq_);
    stop.command(k % 2 == 0 ? dds::kCommandStop : dds::kCommandStart);
    stop.steps(500);
    control_.Write(stop);
    msg::Heartbeat hb;
    hb.participant("plant");
    dds::FillStamp(hb.stamp(), k, 0.0, 1, seq_);
    hb.state(static_cast<std::uint8_t>(dds::NodeState::kFailed));
    hb.detail("forged by an outsider");
    heartbeat_.Write(hb);
  }

  // Samples of the bench it read (its own heartbeats are not the bench's: counted apart).
  int received() {
    msg::Measurement m;
    while (measurements_.Take(m)) ++received_;
    msg::Heartbeat hb;
    while (heartbeats_.Take(hb)) {
      if (hb.detail() != "forged by an outsider") ++received_;
    }
    return received_;
  }
  // Endpoints of anyone else it matched (its own heartbeat reader matches its own writer).
  int matched() const {
    return control_.matched() + command_.matched() + feedback_.matched() + fault_.matched() +
           (heartbeat_.matched() - 1) + measurements_.matched() + (heartbeats_.matched() - 1);
  }

 private:
  dds::Wakeup wakeup_;
  std::uint64_t seq_ = 0;
  int received_ = 0;
  dds::DdsParticipant participant_;
  dds::TopicWriter<msg::BenchControlPubSubType> control_;
  dds::TopicWriter<msg::SurfaceCommandPubSubType> command_;
  dds::TopicWriter<msg::ActuatorFeedbackPubSubType> feedback_;
  dds::TopicWriter<msg::FaultCommandPubSubType> fault_;
  dds::TopicWriter<msg::HeartbeatPubSubType> heartbeat_;
  dds::TopicReader<msg::MeasurementPubSubType> measurements_;
  dds::TopicReader<msg::HeartbeatPubSubType> heartbeats_;
};

// Outsiders on the bench's domain during a whole secured run over CAN (cannelloni): an unsecured
// participant and one with a certificate (and signed permissions) of another CA, which claims to
// be the controller. The bench's run is the clean one (complete, every step, its history that of
// an unsecured run without outsiders: no forged command, feedback or fault reached the bridge or
// the plant) and they read nothing. A
// participant with a valid certificate but no grant for surface_command or bench_control is
// refused those writers, and still reads the bench's heartbeats: it was on the same domain at
// the same time, so the outsiders' silence is the security's doing.
// It was disabled for a while: the impostor of another CA, discovered before the bench's own
// controller, took the name "controller" in every bench participant's directory, so the real
// controller's samples were dropped as an impostor's and the start stalled (whenever the
// impostor was discovered first). A refused participant now holds no name (writer_guard.h).
TEST(LauncherSecurity, OutsidersReachNothingAndAnUngrantedWriterIsRefused) {
  const std::string dir = TestDir("security_outsiders");
  WriteText(dir + "/clean.yaml", Scenario("off", "can", -1));
  const LauncherRun clean = RunLauncher(dir + "/clean.yaml", dir + "/clean");
  ASSERT_EQ(clean.exit_code, 0) << clean.output;
  const int domain = TestDomain();
  Outsider unsecured("rogue", domain, {});
  Outsider other_ca(
      "controller", domain,
      dds::WriteSecurityProfile(kKeys + "/rogue", "controller", dir + "/rogue/controller.xml"));
  dds::DdsParticipant intruder(
      kQos, dds::kParticipantProfileShm, domain, "intruder",
      dds::WriteSecurityProfile(kKeys, "intruder", dir + "/intruder/intruder.xml"));
  dds::Wakeup wakeup;
  using CommandWriter = dds::TopicWriter<msg::SurfaceCommandPubSubType>;
  using ControlWriter = dds::TopicWriter<msg::BenchControlPubSubType>;
  EXPECT_THROW(CommandWriter(intruder, dds::kSurfaceCommandTopic, &wakeup), dds::DdsError);
  EXPECT_THROW(ControlWriter(intruder, dds::kBenchControlTopic, &wakeup), dds::DdsError);
  dds::TopicReader<msg::HeartbeatPubSubType> intruder_heartbeats(intruder, dds::kHeartbeatTopic,
                                                                 &wakeup);
  int intruder_read = 0;

  WriteText(dir + "/scenario.yaml", Scenario("on", "can", domain));
  std::uint64_t k = 0;
  const LauncherRun run = RunLauncher(dir + "/scenario.yaml", dir + "/run", [&](pid_t) {
    unsecured.Forge(k);
    other_ca.Forge(k);
    ++k;
    msg::Heartbeat hb;
    while (intruder_heartbeats.Take(hb)) ++intruder_read;
    return false;
  });
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_GT(k, 20u) << "the outsiders forged too little to show anything";
  const nlohmann::json s = Summary(dir + "/run");
  EXPECT_TRUE(s["complete"].get<bool>());
  EXPECT_EQ(s["controllers"]["proposed"]["control_steps"].get<std::uint64_t>(), 1000u);
  EXPECT_EQ(run.output.find("forged"), std::string::npos) << run.output;
  EXPECT_EQ(ReadText(dir + "/run/history_proposed.csv"),
            ReadText(dir + "/clean/history_proposed.csv"))
      << "the outsiders changed the secured run";
  EXPECT_EQ(unsecured.received(), 0);
  EXPECT_EQ(unsecured.matched(), 0);
  EXPECT_EQ(other_ca.received(), 0);
  EXPECT_EQ(other_ca.matched(), 0);
  // Who the bench itself let in, from its own record: no outsider was authenticated by any bench
  // participant (a refusal is not always reported: "no outcome" counts as not authenticated),
  // nobody took a bench name, and the valid intruder was let in. That the intruder also read
  // heartbeats is printed, not required: a handshake or endpoint match that Fast DDS 2.9.1
  // leaves pending for good (bench/launcher/README.md, "secured starts that stall") hits a pair
  // with the intruder too, and the launcher's retry restarts only the bench's participants.
  int intruder_let_in = 0;
  for (const std::string name : {"plant", "controller", "bridge"}) {
    const nlohmann::json report =
        nlohmann::json::parse(ReadText(dir + "/run/logs/integrity_" + name + "_proposed.json"));
    std::map<std::string, int> authenticated;  // by announced name
    for (const auto& [prefix, peer] : report["peers"].items()) {
      if (peer["authenticated"] == true) ++authenticated[peer["name"].get<std::string>()];
    }
    const std::string peers = name + ": " + report["peers"].dump();
    EXPECT_EQ(authenticated["rogue"], 0) << peers;
    // Each other bench participant once (the run completed); its own name never (that is the
    // impostor of another CA).
    for (const std::string other : {"plant", "controller", "bridge", "launcher"}) {
      EXPECT_EQ(authenticated[other], other == name ? 0 : 1) << other << " in " << peers;
    }
    EXPECT_TRUE(report["name_conflicts"].empty()) << name << ": " << report.dump();
    intruder_let_in += authenticated["intruder"];
  }
  EXPECT_GE(intruder_let_in, 1) << "no bench participant authenticated the valid intruder";
  std::printf(
      "the valid intruder was authenticated by %d of 3 bench participants and read %d "
      "of the bench's heartbeats\n",
      intruder_let_in, intruder_read);
}

}  // namespace launcher_security_test
}  // namespace hgv::test
