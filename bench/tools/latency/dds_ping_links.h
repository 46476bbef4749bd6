#pragma once
// The two ways the bare DDS ping-pong waits for a sample (dds_ping.h), behind one interface
// (Write, Take, WaitFor, Matched) so that one ping loop times both:
// - ListenerLink: the bench's own endpoints (hgv/dds TopicWriter/TopicReader), the reader's
//   listener notifying a Wakeup the loop thread sleeps on: exactly what a participant does.
// - WaitSetLink: Fast DDS at its plainest: no listener on any entity, the loop thread itself waits
//   on a WaitSet holding the reader's data-available StatusCondition. Fast DDS's own floor for a
//   hop on a given transport and QoS profile.

#include <chrono>
#include <string>

#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "hgv/dds/participant.h"
#include "hgv/dds/topic_reader.h"
#include "hgv/dds/topic_writer.h"
#include "hgv/dds/wakeup.h"

namespace hgv::latency {

template <typename WriteType, typename ReadType>
class ListenerLink {
 public:
  ListenerLink(dds::DdsParticipant& p, const std::string& write_topic,
               const std::string& write_profile, const std::string& read_topic,
               const std::string& read_profile)
      : writer_(p, write_topic, &wakeup_, write_profile),
        // The ping and the pong borrow the loop's topics under their own names.
        reader_(p, read_topic, &wakeup_, read_profile, dds::ExpectedWriters::Any()) {}
  bool Write(typename WriteType::type& s) { return writer_.Write(s); }
  bool Take(typename ReadType::type& s) { return reader_.Take(s); }
  bool Matched() const { return writer_.matched() > 0 && reader_.matched() > 0; }
  template <typename Pred>
  bool WaitFor(std::chrono::nanoseconds timeout, Pred ready) {
    return wakeup_.WaitFor(timeout, ready);
  }

 private:
  dds::Wakeup wakeup_;
  dds::TopicWriter<WriteType> writer_;
  dds::TopicReader<ReadType> reader_;
};

template <typename WriteType, typename ReadType>
class WaitSetLink {
 public:
  // Throws dds::DdsError naming a profile missing from the participant's QoS file.
  WaitSetLink(dds::DdsParticipant& p, const std::string& write_topic,
              const std::string& write_profile, const std::string& read_topic,
              const std::string& read_profile)
      : participant_(p) {
    namespace fdds = eprosima::fastdds::dds;
    fdds::DataWriterQos wq;
    fdds::DataReaderQos rq;
    if (p.publisher()->get_datawriter_qos_from_profile(write_profile, wq) !=
            ReturnCode_t::RETCODE_OK ||
        p.subscriber()->get_datareader_qos_from_profile(read_profile, rq) !=
            ReturnCode_t::RETCODE_OK) {
      throw dds::DdsError("profiles '" + write_profile + "' (data_writer) / '" + read_profile +
                          "' (data_reader) not both in " + p.qos_file());
    }
    writer_ = p.publisher()->create_datawriter(p.GetTopic<WriteType>(write_topic), wq, nullptr,
                                               fdds::StatusMask::none());
    reader_ = p.subscriber()->create_datareader(p.GetTopic<ReadType>(read_topic), rq, nullptr,
                                                fdds::StatusMask::none());
    if (writer_ == nullptr || reader_ == nullptr) {
      throw dds::DdsError("waitset ping: cannot create the endpoints of profiles '" +
                          write_profile + "' / '" + read_profile + "'");
    }
    reader_->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
    waitset_.attach_condition(reader_->get_statuscondition());
  }
  ~WaitSetLink() {
    waitset_.detach_condition(reader_->get_statuscondition());
    participant_.subscriber()->delete_datareader(reader_);
    participant_.publisher()->delete_datawriter(writer_);
  }
  WaitSetLink(const WaitSetLink&) = delete;
  WaitSetLink& operator=(const WaitSetLink&) = delete;

  bool Write(typename WriteType::type& s) { return writer_->write(&s); }
  bool Take(typename ReadType::type& s) {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) return true;
    }
    return false;
  }
  bool Matched() const {
    eprosima::fastdds::dds::PublicationMatchedStatus w;
    eprosima::fastdds::dds::SubscriptionMatchedStatus r;
    writer_->get_publication_matched_status(w);
    reader_->get_subscription_matched_status(r);
    return w.current_count > 0 && r.current_count > 0;
  }
  // The matches are polled (no listener): match-up is outside the timed loop.
  template <typename Pred>
  bool WaitFor(std::chrono::nanoseconds timeout, Pred ready) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
      if (ready()) return true;
      const auto left = deadline - std::chrono::steady_clock::now();
      if (left <= std::chrono::nanoseconds(0)) return false;
      const int64_t ns = std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
      eprosima::fastdds::dds::ConditionSeq active;
      waitset_.wait(active, eprosima::fastrtps::Duration_t(static_cast<int32_t>(ns / 1000000000),
                                                           static_cast<uint32_t>(ns % 1000000000)));
    }
  }

 private:
  dds::DdsParticipant& participant_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  eprosima::fastdds::dds::WaitSet waitset_;
};

}  // namespace hgv::latency
