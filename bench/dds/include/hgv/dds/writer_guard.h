#pragma once
// Integrity without DDS-Security: every reader knows which bench participant may write its topic
// (the same grants as DDS-Security's permissions.xml) and drops, counts and logs samples of any
// other writer before they reach a node's loop.
//
// Who is who comes from discovery: each participant announces its name (DomainParticipantQos
// name) with its GUID prefix. The directory binds a name to the first live participant that
// announced it; a second participant announcing a bound name is an impostor. A reader classifies
// each writer's GUID prefix once, on its first sample, and then compares a fixed-size prefix
// against a fixed table: the loop allocates nothing.
//
// Limit: without security a GUID prefix and a name are only claims. A rogue that announces a
// bench name before the bench's own participant does, or forges a bench participant's GUID
// prefix, is only kept out by DDS-Security (bench.dds.security: on).
//
// With DDS-Security (RequireAuthentication) only a participant the handshake authorised binds a
// name. Fast DDS reports the discovery of a participant whether its handshake succeeds, fails or
// never ends (measured: a participant of another CA named "controller" was discovered by every
// bench participant, before the bench's own controller, and took its name, so the bench's
// controller was dropped as an impostor and every start stalled).

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hgv::dds {

using GuidPrefix = std::array<std::uint8_t, 12>;
inline constexpr std::size_t kOriginNameSize = 32;

// "01.0f.3a.7c...": a prefix in logs and reports.
std::string ToString(const GuidPrefix& prefix);

// The low 16 bits of the process id Fast DDS (2.x) puts into the prefixes it makes (bytes 4 and
// 5, little-endian): lets the launcher tell its own children from a participant that took their
// name. Only a hint: a participant may choose its prefix.
std::uint16_t PrefixProcessId(const GuidPrefix& prefix);

// The bench participants that may write a topic. `any`: no restriction (topics of the latency
// benchmark's ping-pong, test topics).
struct ExpectedWriters {
  std::vector<std::string> names;
  bool any = false;
  bool use_grants = false;  // TopicReader's default: ExpectedWritersOf(its topic)
  static ExpectedWriters Any() { return {{}, true, false}; }
  bool Allows(const char* name) const;
};

// The grants of the bench's topics: plant measurement and true_state; controller surface_command
// and observer_estimate; bridge actuator_feedback and fault_ack; launcher bench_control and
// fault_command; heartbeat: plant, controller, bridge (each only in its own name, checked by
// the reader of the heartbeats). Any other topic: Any().
ExpectedWriters ExpectedWritersOf(const std::string& topic);

enum class OriginKind : std::uint8_t {
  kUnknown,   // not (yet) discovered
  kBound,     // the participant that holds its name
  kImpostor,  // announced a name another live participant holds
  kRefused,   // DDS-Security refused its handshake
};

struct OriginName {
  OriginKind kind = OriginKind::kUnknown;
  char name[kOriginNameSize] = {};
};

// Every participant discovered on the domain, by GUID prefix. Thread-safe: discovery writes it
// from Fast DDS's threads, readers look up new origins from the loop. A participant that left
// keeps its entry (what it wrote may still be read) but frees its name.
class ParticipantDirectory {
 public:
  // From now on a remote participant binds its name only once authorised (DDS-Security on).
  void RequireAuthentication();
  // The directory's own participant: holds its name without a handshake.
  void Own(const GuidPrefix& prefix, const std::string& name);
  void Discovered(const GuidPrefix& prefix, const std::string& name);
  void Removed(const GuidPrefix& prefix);
  // Copies the name into fixed storage: no allocation.
  OriginName Find(const GuidPrefix& prefix) const;
  // "'controller' announced by <prefix> while <prefix> holds it", one per impostor seen.
  std::vector<std::string> Conflicts() const;
  // The participant that holds `name`; false if nobody does.
  bool Holder(const std::string& name, GuidPrefix& prefix) const;
  // Whether a live participant announced `name` from process `pid` (PrefixProcessId).
  bool AnnouncedBy(const std::string& name, std::uint16_t pid) const;
  // With DDS-Security: the outcome of the authentication handshake with a remote participant,
  // before or after its discovery (both orders occur). Authorised, it may bind its name now;
  // refused, it frees a name it held.
  void Authenticated(const GuidPrefix& prefix, bool authorized);
  // Every participant seen, for the exit summary: {"<prefix>": {"name", "live", "authenticated",
  // "at_s"}} ("at_s": seconds after this directory was made, when it was first seen). A pair
  // that stalls at the start shows here which side never saw (or never authenticated) the other.
  nlohmann::json Peers() const;

 private:
  struct Entry {
    std::string name;
    bool held = false;       // it held its name when it announced it
    bool live = true;        // not removed (yet)
    int authenticated = -1;  // -1 no handshake reported, 0 refused, 1 authorised
    double at_s = 0.0;
    bool own = false;  // the directory's own participant
  };
  double Age() const;
  // Whether the entry may hold its name now (without security: always).
  bool MayBind(const Entry& e) const { return !secured_ || e.own || e.authenticated == 1; }
  // Binds the entry's name to it if free, else records the conflict. Called with mutex_ held.
  void Bind(const GuidPrefix& prefix, Entry& e);
  // Frees `name` if `prefix` holds it. Called with mutex_ held.
  void Release(const GuidPrefix& prefix, const std::string& name);
  const std::chrono::steady_clock::time_point created_ = std::chrono::steady_clock::now();
  mutable std::mutex mutex_;
  std::map<GuidPrefix, Entry> names_;        // every participant discovered, also those gone
  std::map<std::string, GuidPrefix> bound_;  // name -> the live participant that holds it
  std::vector<std::string> conflicts_;
  bool secured_ = false;
};

// One reader's admission of samples by writer. Used from the one thread that takes the reader's
// samples. Fixed tables: a new origin costs one directory look-up, every later sample a compare
// of at most kOrigins prefixes.
class ReaderGuard {
 public:
  static constexpr std::size_t kOrigins = 8;

  // `directory` null: every writer is admitted. `log` false: counts only (the fuzz target).
  ReaderGuard(const ParticipantDirectory* directory, std::string reader, std::string topic,
              ExpectedWriters expected, bool log = true);

  // The name of the writer's participant if its sample may pass, else null (the sample is
  // counted as dropped and the origin logged once).
  const char* Admit(const GuidPrefix& writer);
  // A sample of an admitted writer that says something its writer may not say (a heartbeat in
  // another participant's name): counted and logged once per origin with `why`.
  void Refuse(const GuidPrefix& writer, const char* why);

  const std::string& topic() const { return topic_; }
  std::uint64_t dropped() const { return dropped_; }
  // {"dropped": n, "origins": {"<name> <prefix>": {"dropped": n, "reason": "..."}}}
  nlohmann::json Report() const;

 private:
  struct Origin {
    GuidPrefix prefix{};
    OriginName name;
    bool admitted = false;
    bool logged = false;
    const char* reason = "";
    std::uint64_t dropped = 0;
  };
  Origin* FindOrigin(const GuidPrefix& writer);
  Origin Classify(const GuidPrefix& writer) const;
  void Drop(Origin& origin);

  const ParticipantDirectory* directory_;
  std::string reader_;
  std::string topic_;
  ExpectedWriters expected_;
  std::array<Origin, kOrigins> origins_{};
  std::size_t origin_count_ = 0;
  Origin overflow_;               // origins beyond the table, counted together
  OriginName overflow_admitted_;  // the name of an admitted writer beyond the table
  std::uint64_t dropped_ = 0;
  std::uint64_t unknown_dropped_ = 0;  // from participants not discovered (yet)
  bool unknown_logged_ = false;
  bool log_;
};

// A participant's readers' guards, for the exit summary: live guards are asked, those of readers
// already destroyed left their report here.
class IntegrityLedger {
 public:
  void Register(const ReaderGuard* guard);
  void Unregister(const ReaderGuard* guard);
  // {"<topic>": ReaderGuard::Report()} over every reader that dropped something, merged per
  // topic; {} when nothing was dropped.
  nlohmann::json Report() const;
  std::uint64_t dropped() const;

 private:
  mutable std::mutex mutex_;
  std::vector<const ReaderGuard*> live_;
  nlohmann::json archived_ = nlohmann::json::object();
};

// Adds report b into a (counts summed per topic and origin).
void MergeIntegrity(nlohmann::json& a, const nlohmann::json& b);

}  // namespace hgv::dds
