#include "hgv/launcher/launcher_app.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "hgv/dds/participant.h"
#include "hgv/dds/security.h"
#include "hgv/launcher/clock_offset.h"
#include "hgv/launcher/host_can.h"
#include "hgv/launcher/host_network.h"
#include "hgv/launcher/run_namespace.h"
#include "hgv/launcher/session.h"
#include "hgv/launcher/uml_guest.h"
#include "hgv/report/run_folder.h"

namespace hgv::launcher {

namespace fs = std::filesystem;

namespace {
// The DDS participants of a run, each with its own certificate (bench.dds.security: on).
constexpr const char* kSecuredParticipants[] = {"plant", "controller", "bridge", "launcher"};
}  // namespace

bool LauncherApp::LoadConfig() {
  try {
    if (!fs::is_regular_file(options_.config_path)) {
      throw bench::ConfigError(options_.config_path + ": no such file");
    }
    if (options_.inside_uml) {
      plan_ = config::LoadRunPlan(options_.config_path);  // the host launcher's plan
    } else {
      resolved_ = config::ResolveRunPlan(options_.config_path, static_cast<int>(getpid()),
                                         ChooseCanEnvironment);
      plan_ = resolved_.plan;
    }
    // Across hosts the run's own QoS file (host_network.h) holds this one's profiles and is
    // checked once written: one process loads a profile name once.
    if (!plan_.bench.hosts.cross_host()) {
      dds::CheckQosProfiles(plan_.bench.dds.qos_profiles, plan_.bench.dds.participant_profile);
    }
    for (const char* name : kSecuredParticipants) {
      if (plan_.bench.dds.security) dds::CheckSecurityKeys(plan_.bench.dds.security_keys, name);
    }
  } catch (const std::exception& e) {
    std::cerr << "config error: " << e.what() << "\nnothing was started\n";
    return false;
  }
  return true;
}

void LauncherApp::MakeRunFolder() {
  options_.out = report::MakeRunFolder(options_.out, plan_.scenario.name + "-hil");
  fs::create_directories(options_.out + "/logs");
  if (!options_.inside_uml) {
    report::CopyFile(options_.config_path, options_.out + "/config.yaml");
  }
}

// The plan every process of the run reads; the launcher itself runs on what it reads back.
void LauncherApp::WritePlan() {
  const std::string path = config::RunPlanPath(options_.out);
  config::WriteRunPlan(resolved_, path);
  plan_ = config::LoadRunPlan(path);
  if (plan_.bench.dds.security) WriteSecurityProfiles();
  // Servos not the launcher's own emulator get the mapping as a plain file.
  if (plan_.bench.actuator_path == bench::ActuatorPath::kCan &&
      (plan_.bench.participants.servo_emulator == bench::Launch::kExternal ||
       !plan_.bench.can.actuator_command.empty())) {
    config::WriteCanMappingFile(resolved_, ExternalCanMappingPath(options_.out));
  }
}

// Each DDS participant's security profile next to the plan, where it looks for it (also when it is
// started by hand on this plan).
void LauncherApp::WriteSecurityProfiles() const {
  for (const char* name : kSecuredParticipants) {
    dds::WriteSecurityProfile(plan_.bench.dds.security_keys, name,
                              config::SecurityProfilePath(plan_.path, name));
  }
}

// The whole bench in the guest: the plan says all_in_guest (decided from auto where this host has
// no CAN interface and cannot make the split placement's namespace).
bool LauncherApp::NeedsUmlGuest() const {
  return !options_.inside_uml && plan_.bench.can.environment == bench::CanEnvironment::kAllInGuest;
}

int LauncherApp::Run() {
  if (!LoadConfig()) return 2;
  try {
    MakeRunFolder();
    if (!options_.inside_uml && plan_.bench.hosts.cross_host()) {
      UseHostsQos(resolved_, options_.out);
    }
    if (!options_.inside_uml) WritePlan();
    if (plan_.bench.hosts.cross_host()) {
      dds::CheckQosProfiles(plan_.bench.dds.qos_profiles, plan_.bench.dds.participant_profile);
    }
    SessionOptions session{
        options_.out, bench::ToString(plan_.bench.can.environment), options_.stop_file, "", {},
        nullptr};
    // Said once, by the launcher the user started.
    if (!options_.inside_uml) {
      std::cout << DescribeCanPath(plan_) << "\n" << DescribePlacement(plan_.bench) << std::flush;
    }
    if (NeedsUmlGuest()) return RunInsideUml(plan_, options_.out);
    if (plan_.bench.can.environment == bench::CanEnvironment::kSplit) {
      EnterRunNetworkNamespace();  // before the recorder's DDS participant exists
      session.network_namespace = CurrentNetworkNamespace();
    }
    std::unique_ptr<HostNamespaces> hosts;
    if (plan_.bench.hosts.any_netns()) {
      EnterLauncherNetworkNamespace();  // before any participant, like the split placement's
      const bench::RealtimeConfig& rt = plan_.bench.realtime;
      const LinkSettings links{
          options_.out, plan_.scenario.seed,
          LinkEmulatorPriority(plan_.bench.realtime_mode(),
                               {rt.plant.fifo_priority, rt.controller.fifo_priority,
                                rt.bridge.fifo_priority, rt.servo_emulator.fifo_priority}),
          LinkEmulatorSpinUs(plan_.bench.realtime_mode())};
      hosts = std::make_unique<HostNamespaces>(plan_.bench.hosts,
                                               plan_.bench.hosts.discovery_server(), links);
      session.hosts = hosts.get();
      session.network_namespace = CurrentNetworkNamespace();
      for (const bench::HostConfig& h : plan_.bench.hosts.hosts) {
        if (!hosts->Path(h.name).empty()) session.host_netns[h.name] = hosts->Path(h.name);
      }
    }
    std::unique_ptr<ClockResponders> clocks;
    if (plan_.bench.hosts.cross_host()) {
      clocks = std::make_unique<ClockResponders>(plan_.bench.hosts, session.host_netns);
      session.clocks = clocks.get();
    }
    return RunSession(plan_, session);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace hgv::launcher
