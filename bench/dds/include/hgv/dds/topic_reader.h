#pragma once
// One DataReader of the bench: QoS from the profile named after the topic; its listener wakes the
// node's loop on data, matches, liveliness changes and QoS problems, and counts missed deadlines.

#include <atomic>
#include <mutex>
#include <string>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "hgv/dds/participant.h"
#include "hgv/dds/wakeup.h"

namespace hgv::dds {

template <typename PubSubType>
class TopicReader {
 public:
  using Sample = typename PubSubType::type;

  // Throws DdsError if the profile `profile` (default: the topic's, DdsParticipant::ReaderProfile)
  // is not in the QoS file, or if the reader is refused (QoS, or DDS-Security permissions).
  TopicReader(DdsParticipant& participant, const std::string& topic, Wakeup* wakeup,
              const std::string& profile = "")
      : participant_(participant), topic_(topic), listener_(this, wakeup) {
    const std::string name = participant.ReaderProfile(topic, profile);
    eprosima::fastdds::dds::DataReaderQos qos;
    if (participant.subscriber()->get_datareader_qos_from_profile(name, qos) !=
        ReturnCode_t::RETCODE_OK) {
      throw DdsError("data_reader QoS profile '" + name + "' (topic " + topic + ") not found in " +
                     participant.qos_file());
    }
    reader_ = participant.subscriber()->create_datareader(
        participant.GetTopic<PubSubType>(topic), qos, &listener_,
        eprosima::fastdds::dds::StatusMask::all());
    if (reader_ == nullptr) {
      throw DdsError("cannot create the reader of topic " + topic + " with profile '" + name + "'" +
                     participant.RefusalHint());
    }
  }
  ~TopicReader() { participant_.subscriber()->delete_datareader(reader_); }
  TopicReader(const TopicReader&) = delete;
  TopicReader& operator=(const TopicReader&) = delete;

  // Takes the next valid sample, if any. Never blocks.
  bool Take(Sample& out) {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&out, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) return true;
    }
    return false;
  }

  int matched() const { return matched_.load(); }
  std::uint64_t deadlines_missed() const { return deadlines_missed_.load(); }
  std::string error() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return error_;
  }
  const std::string& topic() const { return topic_; }

 private:
  class Listener : public eprosima::fastdds::dds::DataReaderListener {
   public:
    Listener(TopicReader* owner, Wakeup* wakeup) : owner_(owner), wakeup_(wakeup) {}
    void on_data_available(eprosima::fastdds::dds::DataReader*) override { Wake(); }
    void on_subscription_matched(
        eprosima::fastdds::dds::DataReader*,
        const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
      owner_->matched_ = s.current_count;
      Wake();
    }
    void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::LivelinessChangedStatus&) override {
      Wake();
    }
    void on_requested_deadline_missed(
        eprosima::fastdds::dds::DataReader*,
        const eprosima::fastdds::dds::RequestedDeadlineMissedStatus&) override {
      ++owner_->deadlines_missed_;
    }
    void on_requested_incompatible_qos(
        eprosima::fastdds::dds::DataReader*,
        const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& s) override {
      {
        std::lock_guard<std::mutex> lock(owner_->mutex_);
        owner_->error_ = "topic " + owner_->topic_ + ": a writer offers QoS this reader cannot " +
                         "accept (" + QosPolicyName(s.last_policy_id) + ")";
      }
      Wake();
    }

   private:
    void Wake() {
      if (wakeup_) wakeup_->Notify();
    }
    TopicReader* owner_;
    Wakeup* wakeup_;
  };

  DdsParticipant& participant_;
  std::string topic_;
  Listener listener_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::atomic<int> matched_{0};
  std::atomic<std::uint64_t> deadlines_missed_{0};
  mutable std::mutex mutex_;
  std::string error_;
};

}  // namespace hgv::dds
