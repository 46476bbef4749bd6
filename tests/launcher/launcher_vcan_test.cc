// The whole bench over DDS and a real vcan inside user-mode Linux, in both guest placements:
// split (only the CAN side in the guest, reached through hgv_can_gateway over UDP inside the
// run's own network namespace: the default where the host has no SocketCAN) and all_in_guest (the
// whole bench in the guest: the one case that runs the bridge's own SocketCAN backend end to end).
// Needs root (the namespace and the tap) and linux.uml. Short scenarios: the guest is slow.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "hgv/config/scenario_config.h"
#include "hgv/mil/closed_loop.h"
#include "support/launcher_harness.h"

namespace hgv::test {
namespace launcher_vcan_test {

namespace fs = std::filesystem;

nlohmann::json Summary(const std::string& dir) {
  return nlohmann::json::parse(ReadText(dir + "/summary.json"));
}

int CountFrames(const std::string& candump_log, const std::string& id) {
  const std::string text = ReadText(candump_log);
  int n = 0;
  for (std::string::size_type p = 0; (p = text.find(" " + id + "#", p)) != std::string::npos; ++p) {
    ++n;
  }
  return n;
}

int Occurrences(const std::string& text, const std::string& part) {
  int n = 0;
  for (std::string::size_type p = 0; (p = text.find(part, p)) != std::string::npos; ++p) ++n;
  return n;
}

// Whether any process is in the network namespace `ns` ("net:[...]") or holds it open: while
// none does, the kernel has removed it (with its tap). Bounded wait for the last exits.
bool NamespaceUsedNow(const std::string& ns) {
  std::error_code ec;
  for (const auto& proc : fs::directory_iterator("/proc", ec)) {
    const std::string pid = proc.path().filename();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (fs::read_symlink(proc.path() / "ns/net", ec).string() == ns) return true;
    for (const auto& fd : fs::directory_iterator(proc.path() / "fd", ec)) {
      if (fs::read_symlink(fd.path(), ec).string() == ns) return true;
    }
  }
  return false;
}

bool NamespaceStillUsed(const std::string& ns) {
  for (int i = 0; i < 100 && NamespaceUsedNow(ns); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return NamespaceUsedNow(ns);
}

std::string NamespaceOf(pid_t pid) {
  std::error_code ec;
  return fs::read_symlink("/proc/" + std::to_string(pid) + "/ns/net", ec).string();
}

std::string Split(const std::string& extra = "") {
  return BenchSection("    environment: split\n" + extra);
}

bool CanMakeTheNamespace() {
  return geteuid() == 0 && fs::exists("/dev/net/tun");
}

// The split run's namespace from its summary: named there, and gone now.
void ExpectNamespaceGone(const std::string& out) {
  const nlohmann::json s = Summary(out);
  ASSERT_TRUE(s.contains("network_namespace")) << s.dump(2);
  const std::string ns = s["network_namespace"];
  EXPECT_EQ(ns.rfind("net:[", 0), 0u) << ns;
  EXPECT_NE(ns, fs::read_symlink("/proc/self/ns/net").string()) << "the run was not contained";
  EXPECT_FALSE(NamespaceStillUsed(ns)) << ns << " outlived the run";
}

TEST(LauncherSplit, LockstepThroughTheGatewayEqualsTheHostLinkAndModelInTheLoop) {
  if (!CanMakeTheNamespace()) GTEST_SKIP() << "needs root and /dev/net/tun";
  const std::string dir = TestDir("split_lockstep");
  const std::string text = PaperVariant(0.3, "[proposed]", Split());
  WriteText(dir + "/split.yaml", text);
  const LauncherRun r = RunLauncher(dir + "/split.yaml", dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::cout << "300 lockstep steps through the gateway: " << r.wall_s << " s wall" << std::endl;
  // Where it ran, said once; the guest kernel's chatter is in the run's log, not here.
  EXPECT_EQ(Occurrences(r.output, "CAN: vcan0 inside user-mode Linux, bridged over UDP"), 1)
      << r.output;
  EXPECT_EQ(r.output.find("SELinux"), std::string::npos) << r.output;
  EXPECT_NE(ReadText(dir + "/out/logs/can_guest_proposed.log").find("reboot"), std::string::npos);

  const nlohmann::json s = Summary(dir + "/out");
  EXPECT_EQ(s["environment"], "split");
  EXPECT_EQ(s["can_interface"], "vcan0");
  EXPECT_EQ(s["can_backend"], "cannelloni");
  EXPECT_NE(s["can_path"].get<std::string>().find("inside user-mode Linux, bridged over UDP"),
            std::string::npos);
  EXPECT_TRUE(s["complete"].get<bool>());
  ExpectNamespaceGone(dir + "/out");

  // Lockstep does not depend on the transport: the same run over the host's own UDP link.
  const std::string host =
      PaperVariant(0.3, "[proposed]", BenchSection("    backend: cannelloni\n"));
  WriteText(dir + "/host.yaml", host);
  const LauncherRun h = RunLauncher(dir + "/host.yaml", dir + "/host");
  ASSERT_EQ(h.exit_code, 0) << h.output;
  EXPECT_EQ(ReadText(dir + "/out/history_proposed.csv"),
            ReadText(dir + "/host/history_proposed.csv"))
      << "the split placement's history differs from the host link's";

  const bench::ScenarioConfig scenario = bench::ParseScenarioConfig(text, dir + "/split.yaml");
  bench::RunOptions o = bench::DefaultRunOptions(scenario, bench::ControllerKind::kProposed);
  o.record_history = false;
  const bench::RunResult mil = bench::RunClosedLoop(scenario, o);
  const auto& c = s["controllers"]["proposed"];
  EXPECT_EQ(c["control_steps"].get<std::uint64_t>(), 300u);
  for (int i = 0; i < 3; ++i) {
    const double lockstep = c["sigma_deg"][i].get<double>();
    EXPECT_NEAR(lockstep, mil.sigma_deg[i], 0.01 * mil.sigma_deg[i]) << "channel " << i;
    EXPECT_NE(lockstep, mil.sigma_deg[i]) << "no quantization at all: the CAN path was not used";
  }
  // Every command and feedback crossed the guest's vcan0 (candump there) and the gateway.
  const std::string candump = dir + "/out/candump_proposed.log";
  for (const char* id : {"110", "111", "112", "210", "211", "212"}) {
    EXPECT_GE(CountFrames(candump, id), 300) << id;
  }
  const nlohmann::json gw =
      nlohmann::json::parse(ReadText(dir + "/out/logs/gateway_proposed.json"));
  EXPECT_GE(gw["udp_to_can"]["frames"].get<int>(), 900);
  EXPECT_GE(gw["can_to_udp"]["frames"].get<int>(), 900);
  EXPECT_EQ(gw["datagrams"]["malformed"].get<int>(), 0);
  EXPECT_EQ(gw["udp_to_can"]["dropped"].get<int>() + gw["can_to_udp"]["dropped"].get<int>(), 0);
}

// Acts once the run has started (every participant ready) and 1 s more has passed.
std::function<bool(pid_t)> AfterStart(const std::string& out, std::function<void(pid_t)> act) {
  auto started_at = std::make_shared<std::chrono::steady_clock::time_point>();
  auto started = std::make_shared<bool>(false);
  return [=](pid_t launcher) {
    if (!*started) {
      *started = RunStarted(out);
      *started_at = std::chrono::steady_clock::now();
      return false;
    }
    if (std::chrono::steady_clock::now() - *started_at < std::chrono::seconds(1)) return false;
    act(launcher);
    return true;
  };
}

TEST(LauncherSplit, CtrlCLeavesNoNamespaceBehind) {
  if (!CanMakeTheNamespace()) GTEST_SKIP() << "needs root and /dev/net/tun";
  const std::string dir = TestDir("split_ctrl_c");
  WriteText(dir + "/scenario.yaml", PaperVariant(20.0, "[proposed]", Split()));
  std::string during;  // the launcher's namespace while it ran: the check sees a live one
  bool seen_in_use = false;
  const LauncherRun r =
      RunLauncher(dir + "/scenario.yaml", dir + "/out", AfterStart(dir + "/out", [&](pid_t l) {
                    during = NamespaceOf(l);
                    seen_in_use = NamespaceUsedNow(during);
                    kill(l, SIGINT);
                  }));
  EXPECT_EQ(r.exit_code, 130) << r.output;
  EXPECT_TRUE(seen_in_use) << during;
  EXPECT_EQ(Summary(dir + "/out")["network_namespace"], during);
  ExpectNamespaceGone(dir + "/out");
}

TEST(LauncherSplit, AKilledParticipantEndsTheRunAndLeavesNoNamespaceBehind) {
  if (!CanMakeTheNamespace()) GTEST_SKIP() << "needs root and /dev/net/tun";
  const std::string dir = TestDir("split_killed");
  WriteText(dir + "/scenario.yaml", PaperVariant(20.0, "[proposed]", Split()));
  pid_t plant = -1;
  const LauncherRun r =
      RunLauncher(dir + "/scenario.yaml", dir + "/out", AfterStart(dir + "/out", [&](pid_t l) {
                    plant = FindChild(l, "hil_plant_node");
                    if (plant > 0) kill(plant, SIGKILL);
                  }));
  ASSERT_GT(plant, 0) << r.output;
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("participant 'plant'"), std::string::npos) << r.output;
  ExpectNamespaceGone(dir + "/out");
}

// "Swap in a real actuator", rehearsed: bench.can.actuator_command runs a python-can servo
// written from actuator_bridge/README.md alone in the emulator's place, inside the guest.
TEST(LauncherSplit, AThirdPartyActuatorInTheGuestServesTheRun) {
  if (!CanMakeTheNamespace()) GTEST_SKIP() << "needs root and /dev/net/tun";
  const std::string dir = TestDir("split_python_servo");
  const std::string servo = std::string(HGV_SOURCE_DIR) + "/tests/can/vcan/python_servo.py";
  WriteText(dir + "/scenario.yaml",
            PaperVariant(0.2, "[proposed]",
                         Split("    actuator_command: /usr/bin/python3 " + servo +
                               " --channel $HGV_CAN_INTERFACE --stats "
                               "$HGV_RUN_DIR/python_servo.json\n")));
  const LauncherRun r = RunLauncher(dir + "/scenario.yaml", dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = Summary(dir + "/out");
  EXPECT_EQ(s["controllers"]["proposed"]["control_steps"].get<std::uint64_t>(), 200u);
  EXPECT_FALSE(fs::exists(dir + "/out/logs/servo_emulator_proposed.log")) << "the emulator ran";
  // The python servo's own count: every command checked and answered, none rejected.
  const nlohmann::json py = nlohmann::json::parse(ReadText(dir + "/out/python_servo.json"));
  for (const char* surface : {"aileron", "elevator", "rudder"}) {
    EXPECT_GE(py[surface]["ok"].get<int>(), 200) << surface;
    EXPECT_EQ(py[surface]["rejected"].get<int>(), 0) << surface;
  }
  EXPECT_GE(CountFrames(dir + "/out/candump_proposed.log", "210"), 200);
}

// The bridge's own SocketCAN backend end to end: everything inside the guest (slow: DDS there).
TEST(LauncherAllInGuest, LockstepOverTheBridgesSocketCanReproducesModelInTheLoop) {
  const std::string dir = TestDir("all_in_guest");
  const std::string text =
      PaperVariant(0.1, "[proposed]", BenchSection("    environment: all_in_guest\n"));
  WriteText(dir + "/scenario.yaml", text);
  const LauncherRun r = RunLauncher(dir + "/scenario.yaml", dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(Occurrences(r.output, "CAN: vcan0 inside user-mode Linux; DDS participants inside"), 1)
      << r.output;
  // The inner launcher's lines reach the terminal; the guest kernel's chatter does not.
  EXPECT_NE(r.output.find("proposed: all participants ready"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("SELinux"), std::string::npos) << r.output;
  const nlohmann::json s = Summary(dir + "/out");
  EXPECT_EQ(s["environment"], "all_in_guest");
  EXPECT_EQ(s["can_interface"], "vcan0");
  EXPECT_EQ(s["can_backend"], "socketcan");
  const bench::ScenarioConfig scenario = bench::ParseScenarioConfig(text, dir + "/scenario.yaml");
  bench::RunOptions o = bench::DefaultRunOptions(scenario, bench::ControllerKind::kProposed);
  o.record_history = false;
  const bench::RunResult mil = bench::RunClosedLoop(scenario, o);
  const auto& c = s["controllers"]["proposed"];
  EXPECT_EQ(c["control_steps"].get<std::uint64_t>(), 100u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(c["sigma_deg"][i].get<double>(), mil.sigma_deg[i], 0.01 * mil.sigma_deg[i]);
  }
  for (const char* id : {"110", "111", "112", "210", "211", "212"}) {
    EXPECT_GE(CountFrames(dir + "/out/candump_proposed.log", id), 100) << id;
  }
}

}  // namespace launcher_vcan_test
}  // namespace hgv::test
