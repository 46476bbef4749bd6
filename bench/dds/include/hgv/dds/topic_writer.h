#pragma once
// One DataWriter of the bench: QoS from the profile named after the topic, match and QoS problems
// tracked by its listener. The owner writes samples and asks whether it is matched or broken.

#include <atomic>
#include <mutex>
#include <string>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>

#include "hgv/dds/participant.h"
#include "hgv/dds/wakeup.h"

namespace hgv::dds {

template <typename PubSubType>
class TopicWriter {
 public:
  using Sample = typename PubSubType::type;

  // Throws DdsError if the profile `profile` (default: the topic's, DdsParticipant::WriterProfile)
  // is not in the QoS file, or if the writer is refused (QoS, or DDS-Security permissions).
  TopicWriter(DdsParticipant& participant, const std::string& topic, Wakeup* wakeup,
              const std::string& profile = "")
      : participant_(participant), topic_(topic), listener_(this, wakeup) {
    const std::string name = participant.WriterProfile(topic, profile);
    eprosima::fastdds::dds::DataWriterQos qos;
    if (participant.publisher()->get_datawriter_qos_from_profile(name, qos) !=
        ReturnCode_t::RETCODE_OK) {
      throw DdsError("data_writer QoS profile '" + name + "' (topic " + topic + ") not found in " +
                     participant.qos_file());
    }
    writer_ = participant.publisher()->create_datawriter(participant.GetTopic<PubSubType>(topic),
                                                         qos, &listener_,
                                                         eprosima::fastdds::dds::StatusMask::all());
    if (writer_ == nullptr) {
      throw DdsError("cannot create the writer of topic " + topic + " with profile '" + name + "'" +
                     participant.RefusalHint());
    }
  }
  // A reliable writer deleted with samples its readers have not acknowledged drops them: the last
  // record batch a node writes as it stops (after a divergence, a stop, an error) would be lost.
  // Bounded, so that a reader that died costs at most half a second.
  ~TopicWriter() {
    writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0, 500000000u));
    participant_.publisher()->delete_datawriter(writer_);
  }
  TopicWriter(const TopicWriter&) = delete;
  TopicWriter& operator=(const TopicWriter&) = delete;

  // Returns false if the middleware refused the sample (e.g. blocked longer than the profile's
  // max_blocking_time).
  bool Write(Sample& sample) { return writer_->write(&sample); }

  int matched() const { return matched_.load(); }
  // Non-empty once a reader with incompatible QoS showed up: names the topic and the policy.
  std::string error() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return error_;
  }
  const std::string& topic() const { return topic_; }
  eprosima::fastdds::dds::DataWriter* raw() { return writer_; }

 private:
  class Listener : public eprosima::fastdds::dds::DataWriterListener {
   public:
    Listener(TopicWriter* owner, Wakeup* wakeup) : owner_(owner), wakeup_(wakeup) {}
    void on_publication_matched(
        eprosima::fastdds::dds::DataWriter*,
        const eprosima::fastdds::dds::PublicationMatchedStatus& s) override {
      owner_->matched_ = s.current_count;
      if (wakeup_) wakeup_->Notify();
    }
    void on_offered_incompatible_qos(
        eprosima::fastdds::dds::DataWriter*,
        const eprosima::fastdds::dds::OfferedIncompatibleQosStatus& s) override {
      {
        std::lock_guard<std::mutex> lock(owner_->mutex_);
        owner_->error_ = "topic " + owner_->topic_ + ": a reader requests QoS this writer cannot " +
                         "offer (" + QosPolicyName(s.last_policy_id) + ")";
      }
      if (wakeup_) wakeup_->Notify();
    }

   private:
    TopicWriter* owner_;
    Wakeup* wakeup_;
  };

  DdsParticipant& participant_;
  std::string topic_;
  Listener listener_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::atomic<int> matched_{0};
  mutable std::mutex mutex_;
  std::string error_;
};

}  // namespace hgv::dds
