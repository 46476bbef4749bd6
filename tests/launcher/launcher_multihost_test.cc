// The bench across hosts, simulated: plant, controller and bridge + servo emulator each in a
// network namespace of its own that the launcher makes (bench.hosts kind netns), joined over veth
// (or, with a delayed link, the bench's link emulator) to the launcher's namespace, discovery
// through the Fast DDS Discovery Server only. Lockstep
// there equals the model-in-the-loop runner within 1 % and is identical run to run, also when the
// discovery server is killed mid-run (then the next run's new participants find nobody); without
// a server nobody is discovered; DDS-Security works across hosts with multicast discovery; every
// namespace is gone after the run, also after Ctrl-C. Needs root (CTest label multihost).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <set>

#include <nlohmann/json.hpp>

#include "support/launcher_harness.h"

namespace hgv::test {
namespace launcher_multihost_test {

constexpr double kDurationS = 3.0;

// `link`: each netns host's extra keys (", netem: {...}" for a delayed link).
std::string Hosts(const std::string& discovery_host, const std::string& link = "") {
  return BenchSection(
      "    backend: cannelloni\n"
      "  supervision: {start_timeout_s: 20}\n"
      "  hosts:\n" +
      discovery_host + "    sim: {kind: netns" + link + ", participants: [plant]}\n" +
      "    fc: {kind: netns" + link + ", participants: [controller]}\n" + "    rig: {kind: netns" +
      link + ", participants: [bridge, servo_emulator]}\n");
}

// The delayed LAN: 0.2 ms on what each host sends, by the bench's link emulator.
const char* kDelayedLink = ", netem: {delay_ms: 0.2}";

const char* kServerHere = "    lab: {kind: local, participants: [discovery_server]}\n";

std::string NetNamespace(pid_t pid) {
  std::error_code ec;
  return std::filesystem::read_symlink("/proc/" + std::to_string(pid) + "/ns/net", ec).string();
}

// Every network namespace some process is in now, with the processes in it ("pid comm").
std::map<std::string, std::string> LiveNamespaces() {
  std::map<std::string, std::string> live;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    live[NetNamespace(std::stoi(name))] +=
        name + " " + ReadText(entry.path().string() + "/comm") + ";";
  }
  return live;
}

// What the run's processes were in: the launcher's and each participant's namespace.
struct Seen {
  std::string launcher, plant, controller, bridge;
  pid_t link_emulator = -1;  // where the links are the bench's emulator
  bool complete() const { return !plant.empty() && !controller.empty() && !bridge.empty(); }
};

bool Observe(pid_t launcher, const std::string& out, Seen& seen) {
  if (!RunStarted(out)) return false;
  seen.launcher = NetNamespace(launcher);
  seen.plant = NetNamespace(FindChild(launcher, "hil_plant_node"));
  seen.controller = NetNamespace(FindChild(launcher, "hil_controller_node"));
  seen.bridge = NetNamespace(FindChild(launcher, "hil_dds_bridge"));
  seen.link_emulator = FindChild(launcher, "hgv_link_emulator");
  return seen.complete();
}

std::string Capture(const std::string& command) {
  std::string out;
  if (FILE* p = popen((command + " 2>&1").c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  return out;
}

bool Alive(pid_t pid) {
  return pid > 0 && std::filesystem::exists("/proc/" + std::to_string(pid));
}

bool AnyLive(const Seen& seen) {
  const auto live = LiveNamespaces();
  for (const std::string& ns : {seen.launcher, seen.plant, seen.controller, seen.bridge}) {
    if (live.count(ns)) return true;
  }
  return Alive(seen.link_emulator);
}

void ExpectGone(const Seen& seen) {
  const auto live = LiveNamespaces();
  for (const std::string& ns : {seen.launcher, seen.plant, seen.controller, seen.bridge}) {
    EXPECT_FALSE(ns.empty());
    EXPECT_EQ(live.count(ns), 0u) << ns << " is still held by "
                                  << (live.count(ns) ? live.at(ns) : "");
  }
  EXPECT_FALSE(Alive(seen.link_emulator)) << "the link emulator outlived the run";
}

class Multihost : public ::testing::Test {
 protected:
  void SetUp() override {
    if (geteuid() != 0) GTEST_SKIP() << "netns hosts need root";
  }
};

TEST_F(Multihost, LockstepAcrossThreeNetnsHostsEqualsTheModelInTheLoopRunner) {
  const std::string dir = TestDir("multihost_lockstep");
  const std::string config = dir + "/scenario.yaml";
  WriteText(config, PaperVariant(kDurationS, "[proposed]", Hosts(kServerHere)));
  Seen seen;
  const LauncherRun a =
      RunLauncher(config, dir + "/a", [&](pid_t pid) { return Observe(pid, dir + "/a", seen); });
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_TRUE(seen.complete()) << a.output;
  // Each participant in a namespace of its own, none the test's (the root namespace here).
  const std::set<std::string> distinct = {NetNamespace(getpid()), seen.launcher, seen.plant,
                                          seen.controller, seen.bridge};
  EXPECT_EQ(distinct.size(), 5u);
  ExpectGone(seen);

  const nlohmann::json j = nlohmann::json::parse(ReadText(dir + "/a/summary.json"));
  EXPECT_TRUE(j["complete"].get<bool>());
  const auto& p = j["placement"];
  EXPECT_EQ(p["participants"]["plant"]["host"], "sim");
  EXPECT_EQ(p["participants"]["plant"]["address"], "198.51.100.10");
  EXPECT_EQ(p["participants"]["servo_emulator"]["host"], "rig");
  EXPECT_EQ(p["discovery"]["mode"], "server");
  EXPECT_EQ(p["discovery"]["locator"], "198.51.100.1:11811");
  EXPECT_EQ(p["participant_profile"], "hgv_participant_hosts_client");
  EXPECT_EQ(p["transport"]["measurement"], "UDPv4 (data-sharing off, no SHM transport)");
  EXPECT_EQ(j["controllers"]["proposed"]["bench"]["discovery_server"], "running");
  // One machine, one clock: the true offset of every host is 0, so the measured one must lie
  // within its uncertainty (and that be of a veth round trip, well under a millisecond).
  const auto& clocks = p["clock_offsets"]["hosts"];
  ASSERT_EQ(clocks.size(), 3u) << p.dump(1);
  for (const auto& [host, c] : clocks.items()) {
    EXPECT_EQ(c["before"]["exchanges"], 200) << host;
    EXPECT_LE(std::abs(c["offset_us"].get<double>()), c["uncertainty_us"].get<double>()) << host;
    EXPECT_LT(c["uncertainty_us"].get<double>(), 1000.0) << host;
  }
  ASSERT_EQ(j["model_in_the_loop"]["proposed"]["compared_steps"], 3000);
  for (const auto& d : j["model_in_the_loop"]["proposed"]["lockstep_minus_mil_pct"]) {
    EXPECT_LT(std::abs(d.get<double>()), 1.0) << j["model_in_the_loop"].dump();
  }
  EXPECT_NE(a.output.find("host rig (netns, 198.51.100.12): bridge servo_emulator"),
            std::string::npos)
      << a.output;

  // Established participants keep their matched endpoints when the server dies: the same run
  // again, the server killed as soon as every participant is ready, gives the same history; the
  // next controller's run, whose participants are new, finds nobody.
  const std::string config_b = dir + "/two_controllers.yaml";
  WriteText(config_b,
            PaperVariant(kDurationS, "[proposed, baseline]",
                         std::regex_replace(Hosts(kServerHere), std::regex("start_timeout_s: 20"),
                                            "start_timeout_s: 6, start_attempts: 1")));
  const LauncherRun b = RunLauncher(config_b, dir + "/b", [&](pid_t pid) {
    if (!RunStarted(dir + "/b")) return false;
    const pid_t server = FindChild(pid, "fast-discovery-server");
    return server > 0 && kill(server, SIGKILL) == 0;
  });
  EXPECT_EQ(b.exit_code, 1) << b.output;
  EXPECT_EQ(ReadText(dir + "/a/history_proposed.csv"), ReadText(dir + "/b/history_proposed.csv"))
      << "two lockstep runs across hosts differ";
  EXPECT_NE(b.output.find("error: baseline run: not ready within 6.000000 s: 'bridge' never "
                          "heard; 'controller' never heard; 'plant' never heard"),
            std::string::npos)
      << b.output;
  const nlohmann::json jb = nlohmann::json::parse(ReadText(dir + "/b/summary.json"));
  EXPECT_EQ(jb["controllers"]["proposed"]["bench"]["steps_recorded"], 3000);
  EXPECT_EQ(jb["controllers"]["proposed"]["bench"]["discovery_server"],
            "killed by signal 9 (Killed)");
}

// In real time every hop is measured across the hosts, on clocks corrected by the measured
// offsets that latency.json states.
TEST_F(Multihost, RealTimeAcrossHostsRecordsEveryHopAndTheOffsets) {
  const std::string dir = TestDir("multihost_realtime");
  const std::string config = dir + "/scenario.yaml";
  std::string text = PaperVariant(2.0, "[proposed]", Hosts(kServerHere));
  text += "  mode: realtime\n  realtime: {lock_memory: false}\n";
  WriteText(config, text);
  const LauncherRun r = RunLauncher(config, dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(ReadText(dir + "/out/latency.json"));
  for (const char* hop :
       {"controller_receives_measurements", "bridge_receives_command", "plant_receives_feedback"}) {
    // In real time a step whose feedback came too late under load has no last hop: most do.
    EXPECT_GE(j["hops"][hop]["count"].get<int>(), 1800) << hop << " " << j["hops"].dump();
    EXPECT_LE(j["hops"][hop]["count"].get<int>(), 2000) << hop;
  }
  ASSERT_TRUE(j["clock_offsets"]["hosts"].contains("sim")) << j.dump(1);
  EXPECT_NE(j["clock_offsets"]["ptp"].get<std::string>().find("linuxptp"), std::string::npos);
  EXPECT_NE(r.output.find("corrected by its measured offset"), std::string::npos) << r.output;
}

// Issue 15's done-when: the three hosts over links that delay what each sends by 0.2 ms (the
// bench's link emulator: this kernel has no sch_netem), discovery through the server only,
// multicast off: lockstep equals the model-in-the-loop runner within 1 %, two runs are identical,
// and the record says what shaped each link, with its counters.
TEST_F(Multihost, LockstepOverDelayedLinksEqualsTheModelInTheLoopRunner) {
  const std::string dir = TestDir("multihost_delayed");
  const std::string config = dir + "/scenario.yaml";
  WriteText(config, PaperVariant(1.5, "[proposed]", Hosts(kServerHere, kDelayedLink)));
  std::string eth0;  // the plant's host's eth0 as `ip -d link` shows it during the run
  const LauncherRun a = RunLauncher(config, dir + "/a", [&](pid_t pid) {
    if (!RunStarted(dir + "/a")) return false;
    const std::string ns = "/proc/" + std::to_string(FindChild(pid, "hil_plant_node")) + "/ns/net";
    eth0 = Capture("nsenter --net=" + ns + " ip -d link show eth0");
    return true;
  });
  ASSERT_EQ(a.exit_code, 0) << a.output;
  EXPECT_NE(eth0.find("tun type tap"), std::string::npos) << eth0;
  EXPECT_EQ(eth0.find("MULTICAST"), std::string::npos) << eth0;
  const LauncherRun b = RunLauncher(config, dir + "/b");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_EQ(ReadText(dir + "/a/history_proposed.csv"), ReadText(dir + "/b/history_proposed.csv"))
      << "two lockstep runs over delayed links differ";
  const nlohmann::json j = nlohmann::json::parse(ReadText(dir + "/a/summary.json"));
  EXPECT_TRUE(j["complete"].get<bool>());
  ASSERT_EQ(j["model_in_the_loop"]["proposed"]["compared_steps"], 1500);
  for (const auto& d : j["model_in_the_loop"]["proposed"]["lockstep_minus_mil_pct"]) {
    EXPECT_LT(std::abs(d.get<double>()), 1.0) << j["model_in_the_loop"].dump();
  }
  const auto& p = j["placement"];
  EXPECT_EQ(p["discovery"]["mode"], "server");
  EXPECT_EQ(p["participants"]["plant"]["netem"]["shaper"], "emulator");
  for (const char* host : {"sim", "fc", "rig"}) {
    const auto& l = p["links"][host];
    EXPECT_EQ(l["applied_by"], "bench link emulator") << host << " " << p["links"].dump();
    EXPECT_DOUBLE_EQ(l["delay_ms"].get<double>(), 0.2) << host;
    // Every lockstep step has each host send at least one sample; nothing is lost or refused.
    const auto in = l["frames_in"].get<std::uint64_t>();
    EXPECT_GE(in, 1500u) << host;
    EXPECT_EQ(l["dropped_loss"], 0) << host;
    EXPECT_EQ(l["dropped_overflow"], 0) << host;
    EXPECT_EQ(l["frames_out"].get<std::uint64_t>() + l["still_queued_at_stop"].get<std::uint64_t>(),
              in)
        << host;
    EXPECT_GE(l["toward_host"]["frames"].get<std::uint64_t>(), 1500u) << host;
  }
  EXPECT_EQ(p["links"]["link_emulator"]["exit"],
            "stopped at the end of the session (exited with code 0)");
  EXPECT_NE(a.output.find("link of sim: delay 0.2 ms, loss 0 % by bench link emulator"),
            std::string::npos)
      << a.output;
}

// In real time each loop hop crosses one delayed link (the sender's egress), so its median is at
// least the delay: a lower bound no load can break (how close it comes to delay + the undelayed
// hop is measured by ./bench/hil bench links, not asserted).
TEST_F(Multihost, RealTimeOverDelayedLinksEveryHopTakesAtLeastTheDelay) {
  const std::string dir = TestDir("multihost_realtime_delayed");
  const std::string config = dir + "/scenario.yaml";
  std::string text = PaperVariant(1.0, "[proposed]", Hosts(kServerHere, kDelayedLink));
  text += "  mode: realtime\n  realtime: {lock_memory: false}\n";
  WriteText(config, text);
  const LauncherRun r = RunLauncher(config, dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(ReadText(dir + "/out/latency.json"));
  for (const char* hop :
       {"controller_receives_measurements", "bridge_receives_command", "plant_receives_feedback"}) {
    EXPECT_GE(j["hops"][hop]["count"].get<int>(), 900) << hop << " " << j["hops"].dump();
    EXPECT_GE(j["hops"][hop]["p50"].get<double>(), 200.0) << hop << " " << j["hops"][hop].dump();
  }
  for (const char* host : {"sim", "fc", "rig"}) {
    EXPECT_TRUE(j["clock_offsets"]["hosts"][host]["before"]["measured"].get<bool>()) << host;
  }
  const nlohmann::json s = nlohmann::json::parse(ReadText(dir + "/out/summary.json"));
  EXPECT_FALSE(s["placement"]["links"]["link_emulator"]["scheduling"].get<std::string>().empty());
}

// shaper: tc-netem keeps the kernel's qdisc: where the kernel has sch_netem (probed in a namespace
// of the test's own) the run completes with the link applied by tc netem; where it has none (this
// machine) the run stops before anything starts, naming the host's key and the command.
TEST_F(Multihost, TcNetemShaperUsesTheKernelsQdiscOrSaysWhyNot) {
  const std::string dir = TestDir("multihost_tc_netem");
  const std::string config = dir + "/scenario.yaml";
  WriteText(config,
            PaperVariant(0.5, "[proposed]",
                         Hosts(kServerHere, ", netem: {delay_ms: 0.2, shaper: tc-netem}")));
  const bool kernel_netem =
      std::system("unshare -n tc qdisc add dev lo root netem delay 1ms >/dev/null 2>&1") == 0;
  const LauncherRun r = RunLauncher(config, dir + "/out");
  if (kernel_netem) {
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const nlohmann::json j = nlohmann::json::parse(ReadText(dir + "/out/summary.json"));
    EXPECT_EQ(j["placement"]["links"]["sim"]["applied_by"], "tc netem");
    return;
  }
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("bench.hosts.sim.netem: 'tc qdisc add dev eth0 root netem delay "),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("netem.shaper: emulator needs none); nothing was started"),
            std::string::npos)
      << r.output;
}

// DDS-Security across hosts, with multicast discovery (no server placed: the secured server is
// refused, host_placement.cc says why): the secured bench runs as the unsecured one, to the bit.
TEST_F(Multihost, SecuredAcrossHostsWithMulticastDiscovery) {
  const std::string dir = TestDir("multihost_secured");
  std::string hosts =
      std::regex_replace(Hosts(kServerHere), std::regex("\\[discovery_server\\]"), "[]");
  hosts = std::regex_replace(hosts, std::regex("  dds:\n"), "  dds:\n    security: on\n");
  // About 1 secured start in 50 here stalled between one pair of participants (which pair varies,
  // Fast DDS 2.9.1's handshake left pending): the launcher then starts again
  // (supervision.start_attempts). If even that fails, each participant's peers (who it saw, and
  // whether the handshake succeeded) are printed.
  for (const bool secured : {false, true}) {
    const std::string config = dir + (secured ? "/secured.yaml" : "/plain.yaml");
    WriteText(config, PaperVariant(1.0, "[proposed]",
                                   secured ? hosts
                                           : std::regex_replace(hosts, std::regex("security: on"),
                                                                "security: off")));
    const std::string out = dir + (secured ? "/secured" : "/plain");
    const LauncherRun r = RunLauncher(config, out);
    std::string peers;
    for (const char* p : {"plant", "controller", "bridge"}) {
      const std::string report = out + "/logs/integrity_" + p + "_proposed.json";
      if (std::filesystem::exists(report)) {
        peers += std::string(p) + ": " +
                 nlohmann::json::parse(ReadText(report)).value("peers", nlohmann::json()).dump() +
                 "\n";
      }
    }
    ASSERT_EQ(r.exit_code, 0) << r.output << peers;
    EXPECT_NE(r.output.find("discovery by multicast"), std::string::npos) << r.output;
  }
  EXPECT_EQ(ReadText(dir + "/plain/history_proposed.csv"),
            ReadText(dir + "/secured/history_proposed.csv"));
}

// The participants are discovery-server clients and nothing else: with the server at an address
// where nobody started one (a "remote" server at the hub's address), nobody is discovered.
TEST_F(Multihost, WithoutTheServerNobodyIsDiscovered) {
  const std::string dir = TestDir("multihost_no_server");
  const std::string config = dir + "/scenario.yaml";
  std::string hosts =
      Hosts("    lab: {kind: remote, address: 198.51.100.1, participants: [discovery_server]}\n");
  // One start: a stall is the expected outcome here, not something to try again.
  hosts = std::regex_replace(hosts, std::regex("start_timeout_s: 20"),
                             "start_timeout_s: 4, start_attempts: 1");
  WriteText(config, PaperVariant(kDurationS, "[proposed]", hosts));
  const LauncherRun r = RunLauncher(config, dir + "/out");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("start it there with: /usr/bin/fast-discovery-server -i 0 -l "
                          "198.51.100.1 -p 11811"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("'bridge' never heard; 'controller' never heard; 'plant' never heard"),
            std::string::npos)
      << r.output;
}

// Ctrl-C, and a launcher killed outright: its children end with it (PR_SET_PDEATHSIG), the link
// emulator too, and with the last of them every namespace of the run and every TAP in them.
TEST_F(Multihost, NoNamespaceOutlivesTheRun) {
  const std::string dir = TestDir("multihost_interrupt");
  const std::string config = dir + "/scenario.yaml";
  // A bridge orphaned mid-step by SIGKILL leaves on SIGTERM only once its wait for the step's
  // feedback times out (supervision.step_timeout_s, 60 s by default): shortened here.
  WriteText(config, PaperVariant(60.0, "[proposed]",
                                 std::regex_replace(Hosts(kServerHere, kDelayedLink),
                                                    std::regex("start_timeout_s: 20"),
                                                    "start_timeout_s: 20, step_timeout_s: 3")));
  for (const int signal : {SIGINT, SIGKILL}) {
    const std::string out = dir + "/out" + std::to_string(signal);
    Seen seen;
    const LauncherRun r = RunLauncher(
        config, out, [&](pid_t pid) { return Observe(pid, out, seen) && kill(pid, signal) == 0; });
    EXPECT_EQ(r.exit_code, signal == SIGINT ? 130 : 128 + SIGKILL) << r.output;
    ASSERT_TRUE(seen.complete()) << r.output;
    EXPECT_GT(seen.link_emulator, 0) << "the delayed links run through the link emulator";
    // The orphans get SIGTERM and flush their logs: wait (bounded) for the last to exit.
    for (int i = 0; i < 750 && AnyLive(seen); ++i) {  // 30 s: a loaded machine is slow
      std::this_thread::sleep_for(std::chrono::milliseconds(40));
    }
    ExpectGone(seen);
  }
}

}  // namespace launcher_multihost_test
}  // namespace hgv::test
