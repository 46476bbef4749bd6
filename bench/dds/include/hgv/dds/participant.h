#pragma once
// One DDS domain participant of the bench, with every QoS taken from the XML profiles file by name.
// Owns its publisher, subscriber and topics; writers and readers created from it must be destroyed
// before it (declare them after it in the owning class).

#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "hgv/dds/security.h"
#include "hgv/dds/writer_guard.h"

namespace hgv::dds {

// A DDS setup failure: missing profile, incompatible QoS, entity creation refused.
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The participant profiles of the QoS file: shared memory only (one machine: the default, and the
// only sensible one inside user-mode Linux, where every UDP packet is expensive), or shared memory
// and UDP (participants on several machines).
inline constexpr const char* kParticipantProfileShm = "hgv_participant_shm";
inline constexpr const char* kParticipantProfileNetwork = "hgv_participant";
// A topic's profile for secured participants, where it differs: <topic>_secured.
inline constexpr const char* kSecuredProfileSuffix = "_secured";

class DdsParticipant {
 public:
  // Loads qos_file (once per process), then creates the participant from the participant
  // profile `profile` on domain_id. `name` is the participant's name in discovery and in error
  // messages. With a security profile (security.h), its properties are added to the profile's:
  // the participant authenticates, is access-controlled and encrypts. Throws DdsError naming the
  // file or the profile.
  DdsParticipant(const std::string& qos_file, const std::string& profile, int domain_id,
                 const std::string& name, const SecurityProfile& security = {});
  ~DdsParticipant();
  DdsParticipant(const DdsParticipant&) = delete;
  DdsParticipant& operator=(const DdsParticipant&) = delete;

  // The topic `topic_name` of type `PubSubType`, created on first use (the type is registered).
  template <typename PubSubType>
  eprosima::fastdds::dds::Topic* GetTopic(const std::string& topic_name) {
    auto it = topics_.find(topic_name);
    if (it != topics_.end()) return it->second;
    eprosima::fastdds::dds::TypeSupport type(new PubSubType());
    return CreateTopic(topic_name, type);
  }

  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }
  const std::string& name() const { return name_; }
  const std::string& qos_file() const { return qos_file_; }
  int domain_id() const { return domain_id_; }
  bool secured() const { return secured_; }

  // The data_writer / data_reader profile an endpoint of `topic` uses: `profile` if given, else
  // the topic's. A secured participant takes the topic's secured profile <topic>_secured where
  // the QoS file has one: Fast DDS refuses data-sharing on protected endpoints (the payload
  // would bypass the encryption), so the loop topics have variants without it.
  std::string WriterProfile(const std::string& topic, const std::string& profile) const;
  std::string ReaderProfile(const std::string& topic, const std::string& profile) const;
  // What to add to "cannot create the writer/reader" messages: with security, why it may be.
  std::string RefusalHint() const;

  // Who announced which name on the domain (writer_guard.h); this participant is in it too.
  const ParticipantDirectory& directory() const { return directory_; }
  // What its readers dropped, for the exit summary.
  IntegrityLedger& ledger() { return ledger_; }
  const IntegrityLedger& ledger() const { return ledger_; }
  GuidPrefix guid_prefix() const;

 private:
  // Participant discovery into the directory (Fast DDS's threads).
  class DiscoveryListener : public eprosima::fastdds::dds::DomainParticipantListener {
   public:
    explicit DiscoveryListener(ParticipantDirectory& directory) : directory_(directory) {}
    void on_participant_discovery(
        eprosima::fastdds::dds::DomainParticipant*,
        eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
#if HAVE_SECURITY
    void onParticipantAuthentication(
        eprosima::fastdds::dds::DomainParticipant*,
        eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;
#endif

   private:
    ParticipantDirectory& directory_;
  };

  eprosima::fastdds::dds::Topic* CreateTopic(const std::string& topic_name,
                                             eprosima::fastdds::dds::TypeSupport type);

  std::string name_;
  std::string qos_file_;
  int domain_id_;
  bool secured_ = false;
  ParticipantDirectory directory_;
  IntegrityLedger ledger_;
  DiscoveryListener discovery_{directory_};
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

// Loads a QoS profiles file into the process (idempotent per path). Throws DdsError.
void LoadQosProfiles(const std::string& qos_file);

// Loads qos_file and checks that it has the participant profile and a data_writer and a
// data_reader profile for every topic of topics.h. Throws DdsError naming the first one missing.
void CheckQosProfiles(const std::string& qos_file, const std::string& participant_profile);

// The name of a QoS policy, for error messages ("DEADLINE", "RELIABILITY", ...).
std::string QosPolicyName(std::uint32_t policy_id);

}  // namespace hgv::dds
