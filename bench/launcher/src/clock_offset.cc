#include "hgv/launcher/clock_offset.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace hgv::launcher {

namespace {

std::int64_t MonotonicNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

sockaddr_in Address(const std::string& ip) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(kClockPort);
  inet_pton(AF_INET, ip.c_str(), &a.sin_addr);
  return a;
}

// The responder's loop: syscalls only (it is a fork of the launcher). Tells the parent through
// `ready` whether it is listening.
[[noreturn]] void Respond(const std::string& netns, const std::string& ip, int ready) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  const int ns = open(netns.c_str(), O_RDONLY | O_CLOEXEC);
  const int s = ns >= 0 && setns(ns, CLONE_NEWNET) == 0 ? socket(AF_INET, SOCK_DGRAM, 0) : -1;
  const sockaddr_in self = Address(ip);
  const char ok = s >= 0 && bind(s, reinterpret_cast<const sockaddr*>(&self), sizeof self) == 0;
  (void)!write(ready, &ok, 1);
  close(ready);
  if (!ok) _exit(1);
  while (true) {
    std::int64_t msg[3];
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t n = recvfrom(s, msg, sizeof msg[0], 0, reinterpret_cast<sockaddr*>(&from), &len);
    msg[1] = MonotonicNs();
    if (n != sizeof msg[0]) continue;
    msg[2] = MonotonicNs();
    sendto(s, msg, sizeof msg, 0, reinterpret_cast<const sockaddr*>(&from), len);
  }
}

std::vector<Exchange> Ping(const std::string& ip, int count) {
  std::vector<Exchange> out;
  const int s = socket(AF_INET, SOCK_DGRAM, 0);
  if (s < 0) return out;
  timeval timeout{0, 100000};
  setsockopt(s, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  const sockaddr_in peer = Address(ip);
  if (connect(s, reinterpret_cast<const sockaddr*>(&peer), sizeof peer) == 0) {
    for (int i = 0; i < count; ++i) {
      std::int64_t msg[3] = {MonotonicNs(), 0, 0};
      if (send(s, msg, sizeof msg[0], 0) != sizeof msg[0]) break;
      // A late answer to an earlier ping is told apart by its t1.
      const std::int64_t t1 = msg[0];
      if (recv(s, msg, sizeof msg, 0) != sizeof msg || msg[0] != t1) continue;
      out.push_back({t1, msg[1], msg[2], MonotonicNs()});
    }
  }
  close(s);
  return out;
}

nlohmann::json OffsetJson(const ClockOffset& o) {
  if (!o.measured) return {{"measured", false}, {"note", o.note}};
  return {{"measured", true},
          {"offset_us", o.offset_us},
          {"uncertainty_us", o.uncertainty_us},
          {"rtt_us", o.rtt_us},
          {"exchanges", o.exchanges}};
}

// Whether linuxptp can say anything of a PTP hardware clock here.
std::string PtpStatus() {
  const bool pmc = std::filesystem::exists("/usr/sbin/pmc");
  bool phc = false;
  for (const auto& e : std::filesystem::directory_iterator("/dev")) {
    phc |= e.path().filename().string().rfind("ptp", 0) == 0;
  }
  if (!pmc) {
    return std::string("linuxptp is not installed (no pmc): no PTP synchronisation is known; ") +
           (phc ? "a PTP hardware clock exists"
                : "this machine has no PTP hardware clock (/dev/ptp*)") +
           "; offsets are the launcher's own measurement";
  }
  return phc ? "linuxptp installed and a PTP hardware clock exists; its synchronisation is not "
               "queried (no ptp4l run by the bench): offsets are the launcher's own measurement"
             : "linuxptp installed, but no PTP hardware clock (/dev/ptp*): offsets are the "
               "launcher's own measurement";
}

}  // namespace

ClockOffset BestExchange(const std::vector<Exchange>& exchanges) {
  ClockOffset o;
  o.exchanges = static_cast<int>(exchanges.size());
  if (exchanges.empty()) {
    o.note = "no answer";
    return o;
  }
  const auto rtt = [](const Exchange& e) { return (e.t4 - e.t1) - (e.t3 - e.t2); };
  const Exchange& best =
      *std::min_element(exchanges.begin(), exchanges.end(),
                        [&](const Exchange& a, const Exchange& b) { return rtt(a) < rtt(b); });
  o.measured = true;
  o.rtt_us = static_cast<double>(rtt(best)) * 1e-3;
  o.offset_us = static_cast<double>((best.t2 - best.t1) + (best.t3 - best.t4)) * 0.5e-3;
  o.uncertainty_us = o.rtt_us / 2.0;
  return o;
}

ClockResponders::ClockResponders(const bench::HostsConfig& hosts,
                                 const std::map<std::string, std::string>& netns)
    : hosts_(hosts) {
  for (const bench::HostConfig& h : hosts.hosts) {
    auto ns = netns.find(h.name);
    if (ns == netns.end()) continue;
    int ready[2];
    if (pipe(ready) != 0) throw std::runtime_error("clock responder: pipe failed");
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("clock responder: fork failed");
    if (pid == 0) {
      close(ready[0]);
      Respond(ns->second, h.address, ready[1]);
    }
    pids_[h.name] = pid;
    close(ready[1]);
    char ok = 0;
    const bool got = read(ready[0], &ok, 1) == 1;
    close(ready[0]);
    if (!got || ok != 1) {
      throw std::runtime_error("bench.hosts." + h.name + ": the clock responder cannot listen on " +
                               h.address + ":" + std::to_string(kClockPort));
    }
  }
}

ClockResponders::~ClockResponders() {
  for (const auto& [name, pid] : pids_) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
}

std::vector<ClockOffset> ClockResponders::Measure(int count) const {
  std::vector<ClockOffset> out;
  for (const bench::HostConfig& h : hosts_.hosts) {
    if (h.kind == bench::HostKind::kLocal) continue;
    ClockOffset o;
    if (pids_.count(h.name)) {
      o = BestExchange(Ping(h.address, count));
    } else {
      o.note = "remote host: no responder of the launcher's runs there";
    }
    o.host = h.name;
    out.push_back(o);
  }
  return out;
}

nlohmann::json ClockOffsetsJson(const std::vector<ClockOffset>& before,
                                const std::vector<ClockOffset>& after) {
  nlohmann::json j;
  j["clock"] = "CLOCK_MONOTONIC of each host against the launcher host's";
  j["ptp"] = PtpStatus();
  for (std::size_t i = 0; i < before.size(); ++i) {
    const ClockOffset& b = before[i];
    const ClockOffset* a = i < after.size() ? &after[i] : nullptr;
    nlohmann::json h = {{"before", OffsetJson(b)}, {"after", a ? OffsetJson(*a) : nullptr}};
    if (b.measured && a && a->measured) {
      h["offset_us"] = (b.offset_us + a->offset_us) / 2.0;
      h["uncertainty_us"] = std::max(b.uncertainty_us, a->uncertainty_us) +
                            std::abs(b.offset_us - a->offset_us) / 2.0;
    } else if (b.measured) {
      h["offset_us"] = b.offset_us;
      h["uncertainty_us"] = b.uncertainty_us;
    }
    j["hosts"][b.host] = h;
  }
  return j;
}

std::map<std::string, std::int64_t> CorrectionsNs(const nlohmann::json& offsets) {
  std::map<std::string, std::int64_t> c;
  if (!offsets.contains("hosts")) return c;
  for (const auto& [host, h] : offsets["hosts"].items()) {
    if (h.contains("offset_us")) c[host] = std::llround(h["offset_us"].get<double>() * 1e3);
  }
  return c;
}

}  // namespace hgv::launcher
