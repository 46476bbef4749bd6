#pragma once
// One DataReader of the bench: QoS from the profile named after the topic; its listener wakes the
// node's loop on data, matches, liveliness changes and QoS problems, and counts missed deadlines.
// Samples of writers the bench does not expect on the topic are dropped in Take (writer_guard.h).

#include <algorithm>
#include <atomic>
#include <mutex>
#include <string>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "hgv/dds/participant.h"
#include "hgv/dds/wakeup.h"
#include "hgv/dds/writer_guard.h"

namespace hgv::dds {

template <typename PubSubType>
class TopicReader {
 public:
  using Sample = typename PubSubType::type;

  // Throws DdsError if the profile `profile` (default: the topic's, DdsParticipant::ReaderProfile)
  // is not in the QoS file, or if the reader is refused (QoS, or DDS-Security permissions).
  // `expected`: whose samples pass (default: the bench's grants of the topic).
  TopicReader(DdsParticipant& participant, const std::string& topic, Wakeup* wakeup,
              const std::string& profile = "",
              const ExpectedWriters& expected = ExpectedWriters{{}, false, true})
      : participant_(participant),
        topic_(topic),
        listener_(this, wakeup),
        guard_(&participant.directory(), participant.name(), topic,
               expected.use_grants ? ExpectedWritersOf(topic) : expected) {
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
    participant.ledger().Register(&guard_);
  }
  ~TopicReader() {
    participant_.subscriber()->delete_datareader(reader_);
    participant_.ledger().Unregister(&guard_);
  }
  TopicReader(const TopicReader&) = delete;
  TopicReader& operator=(const TopicReader&) = delete;

  // Takes the next valid sample of an expected writer, if any; the others are dropped and
  // counted. Never blocks, allocates nothing.
  bool Take(Sample& out) {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&out, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const auto& prefix = info.sample_identity.writer_guid().guidPrefix.value;
      std::copy(std::begin(prefix), std::end(prefix), last_writer_.begin());
      last_origin_ = guard_.Admit(last_writer_);
      if (last_origin_ != nullptr) return true;
    }
    return false;
  }
  // The participant name of the writer of the sample Take returned last.
  const char* last_origin() const { return last_origin_ != nullptr ? last_origin_ : ""; }
  const GuidPrefix& last_writer() const { return last_writer_; }
  // The sample Take returned last says what its writer may not say: counted against its writer.
  void Refuse(const char* why) { guard_.Refuse(last_writer_, why); }
  const ReaderGuard& guard() const { return guard_; }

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
  ReaderGuard guard_;
  GuidPrefix last_writer_{};
  const char* last_origin_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::atomic<int> matched_{0};
  std::atomic<std::uint64_t> deadlines_missed_{0};
  mutable std::mutex mutex_;
  std::string error_;
};

}  // namespace hgv::dds
