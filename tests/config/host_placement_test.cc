// bench.hosts: participants placed on named hosts (local, netns, remote), checked as written:
// every error names the key path and the line; without the section nothing changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "hgv/config/bench_config.h"
#include "hgv/config/run_plan.h"
#include "support/files.h"

namespace hgv::bench {
namespace host_placement_test {

const std::string kSource = std::string(HGV_SOURCE_DIR) + "/config/test.yaml";

std::string Paper() {
  return test::ReadText(std::string(HGV_SOURCE_DIR) + "/config/paper.yaml");
}

BenchConfig Parse(const std::string& bench_section) {
  return ParseBenchConfig(ParseScenarioConfig(Paper() + "\n" + bench_section, kSource));
}

// ":N:" for line n (1-based) of the bench section appended to paper.yaml.
std::string Line(int n) {
  const std::string paper = Paper();
  return ":" + std::to_string(std::count(paper.begin(), paper.end(), '\n') + 1 + n) + ":";
}

std::string ErrorOf(const std::string& bench_section) {
  try {
    Parse(bench_section);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// Three simulated machines, the discovery server beside the launcher.
const char* kThreeHosts =
    "bench:\n"
    "  can: {backend: cannelloni}\n"
    "  hosts:\n"
    "    lab: {kind: local, participants: [discovery_server]}\n"
    "    sim: {kind: netns, netem: {delay_ms: 0.2}, participants: [plant]}\n"
    "    fc: {kind: netns, netem: {delay_ms: 0.5, loss_pct: 1, shaper: tc-netem}, "
    "participants: [controller]}\n"
    "    rig: {kind: netns, participants: [bridge, servo_emulator]}\n";

TEST(HostPlacement, WithoutTheSectionEverythingIsOnTheLaunchersHost) {
  const BenchConfig b = Parse("");
  EXPECT_TRUE(b.hosts.hosts.empty());
  EXPECT_FALSE(b.hosts.cross_host());
  EXPECT_EQ(b.hosts.HostOf("plant"), nullptr);
  EXPECT_FALSE(b.hosts.discovery_server());
  EXPECT_EQ(b.dds.discovery_server_port, 11811);
}

TEST(HostPlacement, NetnsHostsGetTheirAddressesInTheOrderWritten) {
  const BenchConfig b = Parse(kThreeHosts);
  ASSERT_EQ(b.hosts.hosts.size(), 4u);
  EXPECT_TRUE(b.hosts.cross_host());
  EXPECT_TRUE(b.hosts.discovery_server());
  EXPECT_EQ(b.hosts.HostOf("plant")->name, "sim");
  EXPECT_EQ(b.hosts.HostOf("plant")->address, "198.51.100.10");
  EXPECT_EQ(b.hosts.HostOf("controller")->address, "198.51.100.11");
  EXPECT_EQ(b.hosts.HostOf("servo_emulator")->address, "198.51.100.12");
  EXPECT_DOUBLE_EQ(b.hosts.HostOf("plant")->netem.delay_ms, 0.2);
  // The bench's own emulator unless tc-netem is asked for; a host without netem is not shaped.
  EXPECT_EQ(b.hosts.HostOf("plant")->netem.shaper, HostConfig::Shaper::kEmulator);
  EXPECT_TRUE(b.hosts.HostOf("plant")->netem.emulated());
  EXPECT_EQ(b.hosts.HostOf("controller")->netem.shaper, HostConfig::Shaper::kTcNetem);
  EXPECT_DOUBLE_EQ(b.hosts.HostOf("controller")->netem.loss_pct, 1.0);
  EXPECT_FALSE(b.hosts.HostOf("controller")->netem.emulated());
  EXPECT_FALSE(b.hosts.HostOf("bridge")->netem.any());
  EXPECT_FALSE(b.hosts.HostOf("bridge")->netem.emulated());
  // netem written with nothing to add still goes through the emulator (its own cost, measured).
  std::string zero = kThreeHosts;
  zero.replace(zero.find("{delay_ms: 0.2}"), std::string("{delay_ms: 0.2}").size(), "{}");
  const BenchConfig parsed = Parse(zero);
  const HostConfig& sim = *parsed.hosts.HostOf("plant");
  EXPECT_FALSE(sim.netem.any());
  EXPECT_TRUE(sim.netem.emulated());
  EXPECT_EQ(AddressOf(b.hosts, "discovery_server"), "198.51.100.1");
  EXPECT_EQ(b.hosts.HostOf("discovery_server")->kind, HostKind::kLocal);
}

TEST(HostPlacement, ARemoteHostNeedsAUnicastAddress) {
  const std::string base =
      "bench:\n  hosts:\n    here: {kind: local, participants: [plant, bridge, servo_emulator]}\n"
      "    target:\n      kind: remote\n";
  EXPECT_EQ(ErrorOf(base + "      address: 192.0.2.7\n      participants: [controller]\n"), "");
  const BenchConfig b =
      Parse(base + "      address: 192.0.2.7\n      participants: [controller]\n");
  EXPECT_EQ(AddressOf(b.hosts, "controller"), "192.0.2.7");
  std::string e = ErrorOf(base + "      participants: [controller]\n");
  EXPECT_NE(e.find("bench.hosts.target.address"), std::string::npos) << e;
  for (const char* bad : {"192.0.2", "127.0.0.1", "239.255.0.1", "0.0.0.0", "host.example"}) {
    e = ErrorOf(base + "      address: " + bad + "\n      participants: [controller]\n");
    EXPECT_NE(
        e.find(Line(6) + " bench.hosts.target.address: must be the remote machine's unicast IPv4"),
        std::string::npos)
        << bad << ": " << e;
  }
}

TEST(HostPlacement, EveryParticipantIsPlacedExactlyOnce) {
  std::string e = ErrorOf(
      "bench:\n  hosts:\n    a: {kind: local, participants: [plant, controller, bridge]}\n"
      "    b: {kind: local, participants: [servo_emulator]}\n");
  EXPECT_NE(e.find("bench.hosts.b: a second local host"), std::string::npos) << e;
  e = ErrorOf(
      "bench:\n  hosts:\n    a:\n      kind: local\n      participants: [plant, controller, "
      "bridge, servo_emulator]\n    b:\n      kind: remote\n      address: 192.0.2.1\n"
      "      participants:\n        - plant\n");
  EXPECT_NE(
      e.find(Line(10) + " bench.hosts.b.participants[0]: 'plant' is already placed on host a"),
      std::string::npos)
      << e;
  e = ErrorOf("bench:\n  hosts:\n    a: {kind: local, participants: [plant, controller]}\n");
  EXPECT_NE(e.find("bench.hosts: 'bridge' is on no host"), std::string::npos) << e;
  e = ErrorOf("bench:\n  hosts:\n    a: {kind: local, participants: [plant, controler]}\n");
  EXPECT_NE(e.find("unknown participant 'controler'"), std::string::npos) << e;
  e = ErrorOf("bench:\n  hosts:\n    a: {kind: lan, participants: [plant]}\n");
  EXPECT_NE(e.find("bench.hosts.a.kind: must be one of: local, netns, remote"), std::string::npos)
      << e;
  e = ErrorOf("bench:\n  hosts:\n    a: {kind: netns, participants: [plant], cpus: 2}\n");
  EXPECT_NE(e.find("bench.hosts.a.cpus: unknown key"), std::string::npos) << e;
}

TEST(HostPlacement, WhatTheOtherHostsNeedOfTheBench) {
  std::string e = ErrorOf(
      "bench:\n  can: {backend: cannelloni}\n  hosts:\n"
      "    a: {kind: local, participants: [plant, controller, bridge]}\n"
      "    b: {kind: netns, participants: [servo_emulator]}\n");
  EXPECT_NE(e.find("the servo emulator must be on the bridge's host (a)"), std::string::npos) << e;
  e = ErrorOf(
      "bench:\n  hosts:\n    a: {kind: local, participants: [plant, controller]}\n"
      "    b: {kind: netns, participants: [bridge, servo_emulator]}\n");
  EXPECT_NE(e.find("needs bench.can.backend: cannelloni"), std::string::npos) << e;
  e = ErrorOf(
      "bench:\n  hosts:\n    a: {kind: local, netem: {delay_ms: 1}, participants: [plant, "
      "controller, bridge, servo_emulator]}\n");
  EXPECT_NE(e.find("bench.hosts.a.netem: only a netns host's link"), std::string::npos) << e;
  e = ErrorOf(
      "bench:\n  can: {backend: cannelloni}\n  hosts:\n"
      "    a: {kind: local, participants: [plant, controller]}\n"
      "    b: {kind: netns, participants: [bridge, servo_emulator],\n"
      "        netem: {delay_ms: 1, shaper: hardware}}\n");
  // File and line of the key, then the key and what is allowed.
  EXPECT_NE(e.find(".yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find(": bench.hosts.b.netem.shaper: must be one of: emulator, tc-netem (got "
                   "'hardware')"),
            std::string::npos)
      << e;
  e = ErrorOf(
      "bench:\n  hosts:\n    a: {kind: netns, address: 10.0.0.1, participants: [plant, "
      "controller, bridge, servo_emulator]}\n");
  EXPECT_NE(e.find("bench.hosts.a.address: a netns host's address is decided by the launcher "
                   "(198.51.100.10"),
            std::string::npos)
      << e;
  e = ErrorOf(
      "bench:\n  actuator_path: plant\n  hosts:\n    a: {kind: netns, participants: [plant, "
      "controller, bridge]}\n");
  EXPECT_NE(e.find("'bridge' is placed, but actuator_path plant has none"), std::string::npos) << e;
  // Any existing folder passes the keys check, which comes first: the build without DDS (the CI
  // sanitizer stage) makes no keys.
  e = ErrorOf(std::string(kThreeHosts) + "  dds: {security: on, security_keys: " +
              std::filesystem::temp_directory_path().string() + "}\n");
  EXPECT_NE(e.find("bench.hosts: bench.dds.security: on with a discovery_server is not supported"),
            std::string::npos)
      << e;
}

TEST(HostPlacement, ThePlanStatesThePlacementAndReadsItBack) {
  const std::string dir = std::string(HGV_TEST_WORK_DIR) + "/host_placement";
  std::filesystem::create_directories(dir);
  // Written to the work folder, so with absolute paths for what is relative to config/.
  const std::string text = Paper() + "\n" + kThreeHosts +
                           "  dds:\n    qos_profiles: " + HGV_SOURCE_DIR +
                           "/config/qos/hgv_qos.xml\n  can:\n    backend: cannelloni\n"
                           "    mapping: " +
                           HGV_SOURCE_DIR + "/config/can/emulated_servos.yaml\n";
  std::string fixed = text;
  // kThreeHosts' inline can: replaced by the block form above.
  fixed.replace(fixed.find("  can: {backend: cannelloni}\n"),
                std::string("  can: {backend: cannelloni}\n").size(), "");
  const std::string path = dir + "/scenario.yaml";
  test::WriteText(path, fixed);
  const config::ResolvedRunPlan resolved = config::ResolveRunPlan(path, 42);
  const std::string plan_path = dir + "/plan.yaml";
  config::WriteRunPlan(resolved, plan_path);
  const config::RunPlan plan = config::LoadRunPlan(plan_path);
  ASSERT_EQ(plan.bench.hosts.hosts.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const HostConfig& a = resolved.plan.bench.hosts.hosts[i];
    const HostConfig& b = plan.bench.hosts.hosts[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.address, b.address);
    EXPECT_EQ(a.netem.delay_ms, b.netem.delay_ms);
    EXPECT_EQ(a.netem.loss_pct, b.netem.loss_pct);
    EXPECT_EQ(a.netem.shaper, b.netem.shaper);
    EXPECT_EQ(a.netem.configured, b.netem.configured) << a.name;
    EXPECT_EQ(a.participants, b.participants);
  }
}

}  // namespace host_placement_test
}  // namespace hgv::bench
