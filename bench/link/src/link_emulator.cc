#include "hgv/link/link_emulator.h"

#include <signal.h>
#include <sys/epoll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/signalfd.h>
#include <sys/timerfd.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "hgv/link/tap_device.h"
#include "hgv/realtime/atomic_file.h"
#include "hgv/realtime/process_setup.h"

namespace hgv::link {

namespace {

std::int64_t NowNs() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return std::int64_t{t.tv_sec} * 1000000000 + t.tv_nsec;
}

std::runtime_error Failure(const std::string& what) {
  return std::runtime_error(what + ": " + std::strerror(errno));
}

// epoll data: the timer, the signals, or link i's host (2i) or hub (2i + 1) side.
constexpr std::uint64_t kTimerTag = ~std::uint64_t{0};
constexpr std::uint64_t kSignalTag = kTimerTag - 1;

}  // namespace

struct LinkEmulator::Link {
  Link(const LinkSpec& s, std::uint64_t seed, std::size_t queue)
      : spec(s),
        toward_hub(static_cast<std::int64_t>(s.delay_s * 1e9 + 0.5), s.loss_pct, seed, queue) {}
  ~Link() {
    if (host_fd >= 0) close(host_fd);
    if (hub_fd >= 0) close(hub_fd);
  }
  LinkSpec spec;
  DelayLine toward_hub;
  std::uint64_t toward_hub_write_errors = 0;
  DirectCounters toward_host;
  int host_fd = -1, hub_fd = -1;
};

LinkEmulator::LinkEmulator(EmulatorOptions options) : options_(std::move(options)), buffer_(65536) {
  // The launcher's death ends the emulator too (its TAPs with it): nothing outlives a run.
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  sigset_t stop;
  sigemptyset(&stop);
  for (int s : {SIGTERM, SIGINT, SIGHUP}) sigaddset(&stop, s);
  sigprocmask(SIG_BLOCK, &stop, nullptr);
  signals_ = signalfd(-1, &stop, SFD_NONBLOCK | SFD_CLOEXEC);
  epoll_ = epoll_create1(EPOLL_CLOEXEC);
  timer_ = timerfd_create(CLOCK_MONOTONIC, TFD_NONBLOCK | TFD_CLOEXEC);
  if (signals_ < 0 || epoll_ < 0 || timer_ < 0) throw Failure("link emulator: set-up");
  const auto watch = [this](int fd, std::uint64_t tag) {
    epoll_event ev{};
    ev.events = EPOLLIN;
    ev.data.u64 = tag;
    if (epoll_ctl(epoll_, EPOLL_CTL_ADD, fd, &ev) != 0) throw Failure("link emulator: epoll");
  };
  watch(signals_, kSignalTag);
  watch(timer_, kTimerTag);
  for (std::size_t i = 0; i < options_.links.size(); ++i) {
    const LinkSpec& spec = options_.links[i];
    links_.push_back(
        std::make_unique<Link>(spec, LinkSeed(options_.seed, i), options_.queue_frames));
    Link& link = *links_.back();
    try {
      link.host_fd = OpenTap("eth0", "/proc/" + std::to_string(spec.holder) + "/ns/net");
      link.hub_fd = OpenTap(spec.hub_tap);
    } catch (const std::exception& e) {
      throw std::runtime_error("link of host " + spec.host + ": " + e.what());
    }
    watch(link.host_fd, 2 * i);
    watch(link.hub_fd, 2 * i + 1);
  }
  SetUpScheduling();
}

LinkEmulator::~LinkEmulator() {
  links_.clear();
  for (int fd : {epoll_, timer_, signals_}) {
    if (fd >= 0) close(fd);
  }
}

void LinkEmulator::SetUpScheduling() {
  realtime::RealtimeOptions rt;
  rt.lock_memory = options_.fifo_priority > 0;  // a page fault is a late frame
  rt.fifo_priority = options_.fifo_priority;
  rt.timer_slack_ns = 1;
  const realtime::RealtimeReport got = realtime::ApplyRealtimeOptions(rt);
  scheduling_ = got.fifo_applied ? "SCHED_FIFO " + std::to_string(got.fifo_priority)
                                 : std::string("default scheduler");
  if (options_.fifo_priority == 0) scheduling_ += " (SCHED_FIFO not asked: not a real-time run)";
  scheduling_ += got.timer_slack_applied ? ", timer slack 1 ns" : ", default timer slack";
  for (const std::string& w : got.warnings) scheduling_ += "; " + w;
}

void LinkEmulator::ReadFromHost(Link& link) {
  while (true) {
    const ssize_t n = read(link.host_fd, buffer_.data(), buffer_.size());
    if (n <= 0) return;
    link.toward_hub.Push(NowNs(), buffer_.data(), static_cast<std::size_t>(n));
  }
}

void LinkEmulator::ReadFromHub(Link& link) {
  while (true) {
    const ssize_t n = read(link.hub_fd, buffer_.data(), buffer_.size());
    if (n <= 0) return;
    ++link.toward_host.frames;
    if (write(link.host_fd, buffer_.data(), static_cast<std::size_t>(n)) != n) {
      ++link.toward_host.dropped_write;
    }
  }
}

void LinkEmulator::ReleaseDue() {
  for (auto& l : links_) {
    Link& link = *l;
    while (!link.toward_hub.empty()) {
      const DelayLine::Frame f = link.toward_hub.front();
      // Lateness is the wake-up's: write() itself carries the frame through the hub bridge to
      // the receiving socket, which is the link's far end, not the emulator being late.
      const std::int64_t now = NowNs();
      if (f.release_ns > now) break;
      if (write(link.hub_fd, f.data, f.bytes) != static_cast<ssize_t>(f.bytes)) {
        ++link.toward_hub_write_errors;
      }
      link.toward_hub.Pop(now);
    }
  }
}

std::int64_t LinkEmulator::NextRelease() const {
  std::int64_t next = -1;
  for (const auto& l : links_) {
    if (l->toward_hub.empty()) continue;
    const std::int64_t r = l->toward_hub.front().release_ns;
    if (next < 0 || r < next) next = r;
  }
  return next;
}

void LinkEmulator::ArmTimer(std::int64_t next) {
  itimerspec t{};  // all zero disarms
  if (next >= 0) {
    // An absolute deadline: a late wake-up never shifts the next one. 0 would disarm.
    next = std::max<std::int64_t>(next - options_.spin_ns, 1);
    t.it_value.tv_sec = next / 1000000000;
    t.it_value.tv_nsec = next % 1000000000;
  }
  timerfd_settime(timer_, TFD_TIMER_ABSTIME, &t, nullptr);
}

int LinkEmulator::Run(std::ostream& ready) {
  ready << "ready" << std::endl;
  epoll_event events[32];
  bool stop = getppid() == 1;  // the launcher died before PR_SET_PDEATHSIG was in place
  std::int64_t next = -1;
  while (!stop) {
    // Within the spin window of the next release: poll, so arrivals are still stamped on time.
    const bool poll = options_.spin_ns > 0 && next >= 0 && next - NowNs() <= options_.spin_ns;
    const int n = epoll_wait(epoll_, events, 32, poll ? 0 : -1);
    if (n < 0 && errno != EINTR) throw Failure("link emulator: epoll_wait");
    for (int i = 0; i < n; ++i) {
      const std::uint64_t tag = events[i].data.u64;
      if (tag == kSignalTag) {
        stop = true;
      } else if (tag == kTimerTag) {
        std::uint64_t expirations = 0;
        (void)!read(timer_, &expirations, sizeof expirations);
      } else if (tag % 2 == 0) {
        ReadFromHost(*links_[tag / 2]);
      } else {
        ReadFromHub(*links_[tag / 2]);
      }
    }
    ReleaseDue();
    const std::int64_t now_next = NextRelease();
    if (now_next != next || !poll) ArmTimer(now_next);
    next = now_next;
  }
  WriteReport();
  return 0;
}

void LinkEmulator::WriteReport() const {
  nlohmann::json j;
  j["scheduling"] = scheduling_;
  j["seed"] = options_.seed;
  j["queue_frames"] = options_.queue_frames;
  j["spin_us"] = options_.spin_ns / 1e3;
  // What polling before releases cost: the emulator's CPU time over the session.
  rusage use{};
  getrusage(RUSAGE_SELF, &use);
  j["cpu_s"] = use.ru_utime.tv_sec + use.ru_stime.tv_sec +
               (use.ru_utime.tv_usec + use.ru_stime.tv_usec) / 1e6;
  for (const auto& l : links_) {
    j["links"][l->spec.host] =
        LinkReport(l->spec, l->toward_hub, l->toward_hub_write_errors, l->toward_host);
  }
  if (!options_.report_path.empty()) {
    realtime::WriteFileAtomically(options_.report_path, j.dump(2) + "\n");
  }
}

}  // namespace hgv::link
