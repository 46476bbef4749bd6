#include "hgv/dds/writer_guard.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "hgv/dds/topics.h"

namespace hgv::dds {

namespace {

void CopyName(const std::string& from, char (&to)[kOriginNameSize]) {
  const std::size_t n = std::min(from.size(), kOriginNameSize - 1);
  std::memcpy(to, from.data(), n);
  to[n] = '\0';
}

std::string OriginKey(const char* name, const GuidPrefix& prefix) {
  return std::string(name[0] != '\0' ? name : "?") + " " + ToString(prefix);
}

}  // namespace

std::string ToString(const GuidPrefix& prefix) {
  char text[3 * sizeof(GuidPrefix)] = {};
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    std::snprintf(text + 3 * i, 4, i + 1 < prefix.size() ? "%02x." : "%02x", prefix[i]);
  }
  return text;
}

std::uint16_t PrefixProcessId(const GuidPrefix& prefix) {
  return static_cast<std::uint16_t>(prefix[4] | (prefix[5] << 8));
}

bool ExpectedWriters::Allows(const char* name) const {
  if (any) return true;
  for (const std::string& n : names) {
    if (n == name) return true;
  }
  return false;
}

ExpectedWriters ExpectedWritersOf(const std::string& topic) {
  static const std::map<std::string, std::vector<std::string>> kGrants = {
      {kMeasurementTopic, {"plant"}},
      {kTrueStateTopic, {"plant"}},
      {kSurfaceCommandTopic, {"controller"}},
      {kObserverEstimateTopic, {"controller"}},
      {kActuatorFeedbackTopic, {"bridge"}},
      {kFaultAckTopic, {"bridge"}},
      {kBenchControlTopic, {"launcher"}},
      {kFaultCommandTopic, {"launcher"}},
      {kHeartbeatTopic, {"plant", "controller", "bridge"}},
  };
  auto it = kGrants.find(topic);
  if (it == kGrants.end()) return ExpectedWriters::Any();
  return {it->second, false, false};
}

void ParticipantDirectory::RequireAuthentication() {
  std::lock_guard<std::mutex> lock(mutex_);
  secured_ = true;
}

void ParticipantDirectory::Bind(const GuidPrefix& prefix, Entry& e) {
  auto [it, inserted] = bound_.emplace(e.name, prefix);
  e.held = it->second == prefix;
  if (!e.held) {
    conflicts_.push_back("'" + e.name + "' announced by " + ToString(prefix) + " while " +
                         ToString(it->second) + " holds it");
  }
}

void ParticipantDirectory::Own(const GuidPrefix& prefix, const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  Entry& e = names_[prefix];
  e = {name, false, true, -1, Age(), true};
  Bind(prefix, e);
}

void ParticipantDirectory::Discovered(const GuidPrefix& prefix, const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto found = names_.find(prefix);
  if (found == names_.end())
    found = names_.emplace(prefix, Entry{"", false, true, -1, Age()}).first;
  Entry& e = found->second;
  e.name = name;
  e.held = false;
  e.live = true;
  if (MayBind(e)) Bind(prefix, e);
}

double ParticipantDirectory::Age() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - created_).count();
}

void ParticipantDirectory::Authenticated(const GuidPrefix& prefix, bool authorized) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = names_.find(prefix);
  if (it == names_.end()) {
    // Not discovered yet: no name, so it holds none.
    it = names_.emplace(prefix, Entry{"", false, false, -1, Age()}).first;
  }
  Entry& e = it->second;
  e.authenticated = authorized ? 1 : 0;
  // Without security a name is bound at discovery alone; the own name never needs a handshake.
  if (!secured_ || e.own || e.name.empty()) return;
  if (authorized && e.live && !e.held) {
    Bind(prefix, e);
  } else if (!authorized && e.held) {
    Release(prefix, e.name);
    e.held = false;
  }
}

void ParticipantDirectory::Release(const GuidPrefix& prefix, const std::string& name) {
  auto b = bound_.find(name);
  if (b != bound_.end() && b->second == prefix) bound_.erase(b);
}

nlohmann::json ParticipantDirectory::Peers() const {
  std::lock_guard<std::mutex> lock(mutex_);
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [prefix, e] : names_) {
    j[ToString(prefix)] = {
        {"name", e.name},
        {"live", e.live},
        {"authenticated",
         e.authenticated < 0 ? nlohmann::json(nullptr) : nlohmann::json(e.authenticated == 1)},
        {"at_s", e.at_s}};
  }
  return j;
}

void ParticipantDirectory::Removed(const GuidPrefix& prefix) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = names_.find(prefix);
  if (it == names_.end()) return;
  // The name is free for the next participant; the entry stays, because samples it wrote before
  // it left may still wait in a reader's history (the controller's last record batch).
  Release(prefix, it->second.name);
  it->second.live = false;
}

OriginName ParticipantDirectory::Find(const GuidPrefix& prefix) const {
  OriginName o;
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = names_.find(prefix);
  // An entry with only an authentication outcome has not announced a name yet: unknown.
  if (it == names_.end() || it->second.name.empty()) return o;
  CopyName(it->second.name, o.name);
  if (it->second.held) {
    o.kind = OriginKind::kBound;
  } else if (secured_ && !it->second.own && it->second.authenticated == 0) {
    o.kind = OriginKind::kRefused;
  } else if (!MayBind(it->second)) {
    o.kind = OriginKind::kUnknown;  // its handshake is not over: judged on a later sample
  } else {
    o.kind = OriginKind::kImpostor;
  }
  return o;
}

bool ParticipantDirectory::Holder(const std::string& name, GuidPrefix& prefix) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = bound_.find(name);
  if (it == bound_.end()) return false;
  prefix = it->second;
  return true;
}

bool ParticipantDirectory::AnnouncedBy(const std::string& name, std::uint16_t pid) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [prefix, e] : names_) {
    if (e.live && e.name == name && PrefixProcessId(prefix) == pid) return true;
  }
  return false;
}

std::vector<std::string> ParticipantDirectory::Conflicts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return conflicts_;
}

ReaderGuard::ReaderGuard(const ParticipantDirectory* directory, std::string reader,
                         std::string topic, ExpectedWriters expected, bool log)
    : directory_(directory),
      reader_(std::move(reader)),
      topic_(std::move(topic)),
      expected_(std::move(expected)),
      unknown_logged_(!log),
      log_(log) {}

ReaderGuard::Origin* ReaderGuard::FindOrigin(const GuidPrefix& writer) {
  for (std::size_t i = 0; i < origin_count_; ++i) {
    if (origins_[i].prefix == writer) return &origins_[i];
  }
  return nullptr;
}

ReaderGuard::Origin ReaderGuard::Classify(const GuidPrefix& writer) const {
  Origin o;
  o.prefix = writer;
  if (directory_ == nullptr) {
    o.admitted = true;
    return o;
  }
  o.name = directory_->Find(writer);
  if (o.name.kind == OriginKind::kImpostor) {
    o.reason = "announces a participant name another participant holds";
  } else if (o.name.kind == OriginKind::kRefused) {
    o.reason = "DDS-Security refused its authentication";
  } else if (!expected_.Allows(o.name.name)) {
    o.reason = "not a writer the bench expects on this topic";
  } else {
    o.admitted = true;
  }
  return o;
}

void ReaderGuard::Drop(Origin& origin) {
  ++origin.dropped;
  ++dropped_;
  if (origin.logged || !log_) return;
  origin.logged = true;
  // stderr is unbuffered and fprintf allocates nothing: once per origin, from the loop.
  std::fprintf(stderr, "%s: %s: dropping samples of participant '%s' (GUID prefix %s): %s\n",
               reader_.c_str(), topic_.c_str(), origin.name.name[0] ? origin.name.name : "?",
               ToString(origin.prefix).c_str(), origin.reason);
}

const char* ReaderGuard::Admit(const GuidPrefix& writer) {
  if (Origin* o = FindOrigin(writer)) {
    if (o->admitted) return o->name.name;
    Drop(*o);
    return nullptr;
  }
  Origin o = Classify(writer);
  if (directory_ != nullptr && o.name.kind == OriginKind::kUnknown) {
    // Not cached: its discovery may still be on the way.
    ++unknown_dropped_;
    ++dropped_;
    if (!unknown_logged_) {
      unknown_logged_ = true;
      std::fprintf(stderr, "%s: %s: dropping samples of an undiscovered participant (%s)\n",
                   reader_.c_str(), topic_.c_str(), ToString(writer).c_str());
    }
    return nullptr;
  }
  Origin* slot = origin_count_ < kOrigins ? &origins_[origin_count_++] : &overflow_;
  if (slot == &overflow_) {
    // Full table: admitted writers are still admitted (looked up each time), the rest counted.
    if (o.admitted) {
      overflow_admitted_ = o.name;
      return overflow_admitted_.name;
    }
    overflow_.reason = "(more origins than the table holds)";
    Drop(overflow_);
    return nullptr;
  }
  *slot = o;
  if (slot->admitted) return slot->name.name;
  Drop(*slot);
  return nullptr;
}

void ReaderGuard::Refuse(const GuidPrefix& writer, const char* why) {
  Origin* o = FindOrigin(writer);
  if (o == nullptr) o = &overflow_;
  if (!o->logged) o->reason = why;
  Drop(*o);
}

nlohmann::json ReaderGuard::Report() const {
  nlohmann::json j;
  j["dropped"] = dropped_;
  j["origins"] = nlohmann::json::object();
  const auto add = [&](const Origin& o) {
    if (o.dropped == 0) return;
    j["origins"][OriginKey(o.name.name, o.prefix)] = {{"dropped", o.dropped}, {"reason", o.reason}};
  };
  for (std::size_t i = 0; i < origin_count_; ++i) add(origins_[i]);
  if (overflow_.dropped > 0) {
    j["origins"]["(others)"] = {{"dropped", overflow_.dropped}, {"reason", overflow_.reason}};
  }
  if (unknown_dropped_ > 0) {
    j["origins"]["(undiscovered)"] = {{"dropped", unknown_dropped_},
                                      {"reason", "participant not discovered"}};
  }
  return j;
}

void MergeIntegrity(nlohmann::json& a, const nlohmann::json& b) {
  for (const auto& [topic, r] : b.items()) {
    nlohmann::json& t = a[topic];
    if (!t.is_object()) t = nlohmann::json::object();
    t["dropped"] = t.value("dropped", std::uint64_t{0}) + r.value("dropped", std::uint64_t{0});
    if (!t.contains("origins")) t["origins"] = nlohmann::json::object();
    for (const auto& [origin, o] : r["origins"].items()) {
      nlohmann::json& to = t["origins"][origin];
      if (!to.is_object()) to = nlohmann::json::object();
      to["dropped"] = to.value("dropped", std::uint64_t{0}) + o.value("dropped", std::uint64_t{0});
      to["reason"] = o.value("reason", std::string());
    }
  }
}

void IntegrityLedger::Register(const ReaderGuard* guard) {
  std::lock_guard<std::mutex> lock(mutex_);
  live_.push_back(guard);
}

void IntegrityLedger::Unregister(const ReaderGuard* guard) {
  std::lock_guard<std::mutex> lock(mutex_);
  live_.erase(std::remove(live_.begin(), live_.end(), guard), live_.end());
  if (guard->dropped() > 0) MergeIntegrity(archived_, {{guard->topic(), guard->Report()}});
}

nlohmann::json IntegrityLedger::Report() const {
  std::lock_guard<std::mutex> lock(mutex_);
  nlohmann::json j = archived_;
  for (const ReaderGuard* g : live_) {
    if (g->dropped() > 0) MergeIntegrity(j, {{g->topic(), g->Report()}});
  }
  return j;
}

std::uint64_t IntegrityLedger::dropped() const {
  std::uint64_t n = 0;
  const nlohmann::json report = Report();
  for (const auto& [topic, r] : report.items()) n += r.value("dropped", std::uint64_t{0});
  return n;
}

}  // namespace hgv::dds
