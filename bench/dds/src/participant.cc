#include "hgv/dds/participant.h"

#include <algorithm>
#include <mutex>
#include <set>

#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <fastdds/dds/core/policy/QosPolicies.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "hgv/dds/topics.h"

namespace hgv::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

// Fast DDS's factory is not safe to use from two threads at once: creating two participants
// concurrently in one process (the latency benchmark's ping and pong threads) races in its XML
// profile manager and in getpwuid (found by ThreadSanitizer). Every factory call of this file
// holds this lock; it is recursive because a participant's creation loads profiles too.
std::recursive_mutex& FactoryMutex() {
  static std::recursive_mutex mutex;
  return mutex;
}

}  // namespace

void LoadQosProfiles(const std::string& qos_file) {
  static std::set<std::string> loaded;
  std::lock_guard<std::recursive_mutex> lock(FactoryMutex());
  if (loaded.count(qos_file)) return;
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(qos_file) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot load the QoS profiles file '" + qos_file +
                   "' (missing or not valid Fast DDS XML)");
  }
  loaded.insert(qos_file);
}

namespace {

// The security profile's properties added to the base profile's (transports and discovery stay
// the base profile's).
void AddSecurityProperties(const SecurityProfile& security, fdds::DomainParticipantQos& qos) {
  LoadQosProfiles(security.file);
  fdds::DomainParticipantQos secured;
  if (fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
          security.profile, secured) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("security profile '" + security.profile + "' not found in " + security.file);
  }
  for (const auto& property : secured.properties().properties()) {
    qos.properties().properties().push_back(property);
  }
}

}  // namespace

DdsParticipant::DdsParticipant(const std::string& qos_file, const std::string& profile,
                               int domain_id, const std::string& name,
                               const SecurityProfile& security)
    : name_(name), qos_file_(qos_file), domain_id_(domain_id), secured_(security.enabled()) {
  std::lock_guard<std::recursive_mutex> lock(FactoryMutex());
  LoadQosProfiles(qos_file);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("participant profile '" + profile + "' not found in " + qos_file);
  }
  qos.name(name);
  if (security.enabled()) {
    AddSecurityProperties(security, qos);
    directory_.RequireAuthentication();  // before the listener can report anyone
  }
  // Discovery only: every entity has its own listener for its statuses.
  participant_ = factory->create_participant(domain_id, qos, &discovery_, fdds::StatusMask::none());
  if (participant_ == nullptr) {
    throw DdsError("cannot create the DDS participant '" + name + "' on domain " +
                   std::to_string(domain_id) +
                   (security.enabled() ? " (DDS-Security refused its keys, governance or "
                                         "permissions: " +
                                             security.file + ")"
                                       : std::string()));
  }
  directory_.Own(guid_prefix(), name);  // its own readers may read its own writers
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    throw DdsError("cannot create the publisher/subscriber of '" + name + "'");
  }
}

DdsParticipant::~DdsParticipant() {
  if (participant_ == nullptr) return;
  // Writers and readers belong to their owners and are gone by now; the rest goes here.
  participant_->delete_contained_entities();
  std::lock_guard<std::recursive_mutex> lock(FactoryMutex());
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

namespace {
GuidPrefix PrefixOf(const eprosima::fastrtps::rtps::GuidPrefix_t& p) {
  GuidPrefix out;
  std::copy(std::begin(p.value), std::end(p.value), out.begin());
  return out;
}
}  // namespace

GuidPrefix DdsParticipant::guid_prefix() const {
  return PrefixOf(participant_->guid().guidPrefix);
}

void DdsParticipant::DiscoveryListener::on_participant_discovery(
    fdds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS;
  const GuidPrefix prefix = PrefixOf(info.info.m_guid.guidPrefix);
  switch (info.status) {
    case Status::DISCOVERED_PARTICIPANT:
    case Status::CHANGED_QOS_PARTICIPANT:
      directory_.Discovered(prefix, info.info.m_participantName.to_string());
      break;
    case Status::REMOVED_PARTICIPANT:
    case Status::DROPPED_PARTICIPANT:
      directory_.Removed(prefix);
      break;
    default:
      break;
  }
}

#if HAVE_SECURITY
void DdsParticipant::DiscoveryListener::onParticipantAuthentication(
    fdds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::AUTHENTICATION_STATUS;
  directory_.Authenticated(PrefixOf(info.guid.guidPrefix),
                           info.status == Status::AUTHORIZED_PARTICIPANT);
}
#endif

std::string DdsParticipant::WriterProfile(const std::string& topic,
                                          const std::string& profile) const {
  if (!profile.empty()) return profile;
  eprosima::fastrtps::PublisherAttributes unused;
  if (secured_ && eprosima::fastrtps::xmlparser::XMLProfileManager::fillPublisherAttributes(
                      topic + kSecuredProfileSuffix, unused, false) ==
                      eprosima::fastrtps::xmlparser::XMLP_ret::XML_OK) {
    return topic + kSecuredProfileSuffix;
  }
  return topic;
}

std::string DdsParticipant::ReaderProfile(const std::string& topic,
                                          const std::string& profile) const {
  if (!profile.empty()) return profile;
  eprosima::fastrtps::SubscriberAttributes unused;
  if (secured_ && eprosima::fastrtps::xmlparser::XMLProfileManager::fillSubscriberAttributes(
                      topic + kSecuredProfileSuffix, unused, false) ==
                      eprosima::fastrtps::xmlparser::XMLP_ret::XML_OK) {
    return topic + kSecuredProfileSuffix;
  }
  return topic;
}

std::string DdsParticipant::RefusalHint() const {
  return secured_ ? " (DDS-Security: not granted to '" + name_ + "' by permissions.xml?)"
                  : " (inconsistent QoS?)";
}

fdds::Topic* DdsParticipant::CreateTopic(const std::string& topic_name, fdds::TypeSupport type) {
  if (participant_->register_type(type) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot register type " + type.get_type_name() + " for topic " + topic_name);
  }
  fdds::Topic* topic =
      participant_->create_topic(topic_name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw DdsError("cannot create topic " + topic_name);
  topics_[topic_name] = topic;
  return topic;
}

void CheckQosProfiles(const std::string& qos_file, const std::string& participant_profile) {
  using eprosima::fastrtps::xmlparser::XMLP_ret;
  using eprosima::fastrtps::xmlparser::XMLProfileManager;
  LoadQosProfiles(qos_file);
  eprosima::fastrtps::ParticipantAttributes participant;
  if (XMLProfileManager::fillParticipantAttributes(participant_profile, participant, false) !=
      XMLP_ret::XML_OK) {
    throw DdsError("participant profile '" + participant_profile + "' not found in " + qos_file);
  }
  for (const char* topic : {kMeasurementTopic, kTrueStateTopic, kSurfaceCommandTopic,
                            kActuatorFeedbackTopic, kObserverEstimateTopic, kFaultCommandTopic,
                            kFaultAckTopic, kBenchControlTopic, kHeartbeatTopic}) {
    eprosima::fastrtps::PublisherAttributes pub;
    if (XMLProfileManager::fillPublisherAttributes(topic, pub, false) != XMLP_ret::XML_OK) {
      throw DdsError(std::string("data_writer QoS profile '") + topic + "' not found in " +
                     qos_file);
    }
    eprosima::fastrtps::SubscriberAttributes sub;
    if (XMLProfileManager::fillSubscriberAttributes(topic, sub, false) != XMLP_ret::XML_OK) {
      throw DdsError(std::string("data_reader QoS profile '") + topic + "' not found in " +
                     qos_file);
    }
  }
}

std::string QosPolicyName(std::uint32_t policy_id) {
  switch (policy_id) {
    case fdds::DURABILITY_QOS_POLICY_ID:
      return "DURABILITY";
    case fdds::DEADLINE_QOS_POLICY_ID:
      return "DEADLINE";
    case fdds::LATENCYBUDGET_QOS_POLICY_ID:
      return "LATENCY_BUDGET";
    case fdds::OWNERSHIP_QOS_POLICY_ID:
      return "OWNERSHIP";
    case fdds::LIVELINESS_QOS_POLICY_ID:
      return "LIVELINESS";
    case fdds::RELIABILITY_QOS_POLICY_ID:
      return "RELIABILITY";
    case fdds::DESTINATIONORDER_QOS_POLICY_ID:
      return "DESTINATION_ORDER";
    case fdds::HISTORY_QOS_POLICY_ID:
      return "HISTORY";
    case fdds::RESOURCELIMITS_QOS_POLICY_ID:
      return "RESOURCE_LIMITS";
    case fdds::PRESENTATION_QOS_POLICY_ID:
      return "PRESENTATION";
    case fdds::DATAREPRESENTATION_QOS_POLICY_ID:
      return "DATA_REPRESENTATION";
    case fdds::DISABLEPOSITIVEACKS_QOS_POLICY_ID:
      return "DISABLE_POSITIVE_ACKS";
    default:
      return "policy #" + std::to_string(policy_id);
  }
}

}  // namespace hgv::dds
