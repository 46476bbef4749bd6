// Integrity without security on real participants: a reader takes the samples of the
// participant its topic grants and drops, counts and names those of any other, including a second
// participant announcing a name the first one holds; the participants' GUID prefixes carry their
// process id, which the launcher checks its children by.
#include <gtest/gtest.h>

#include <unistd.h>

#include "hgv/dds/participant.h"
#include "hgv/dds/topic_reader.h"
#include "hgv/dds/topic_writer.h"
#include "hgv/dds/topics.h"

namespace hgv::dds {
namespace dds_integrity_test {

const std::string kQos = std::string(HGV_SOURCE_DIR) + "/config/qos/hgv_qos.xml";

// A domain of its own (the pub/sub test's formula, other offsets).
int TestDomain(int offset) {
  return 1 + (getpid() * 7 + offset) % 200;
}

void Write(TopicWriter<msg::MeasurementPubSubType>& w, std::uint64_t step) {
  msg::Measurement m;
  std::uint64_t seq = step;
  FillStamp(m.stamp(), step, 0.0, 1, seq);
  ASSERT_TRUE(w.Write(m));
}

TEST(DdsIntegrity, OnlyTheGrantedParticipantReachesTheReader) {
  const int domain = TestDomain(20);
  Wakeup wakeup;
  DdsParticipant plant(kQos, kParticipantProfileShm, domain, "plant");
  DdsParticipant rogue(kQos, kParticipantProfileShm, domain, "rogue");
  DdsParticipant controller(kQos, kParticipantProfileShm, domain, "controller");
  TopicWriter<msg::MeasurementPubSubType> good(plant, kMeasurementTopic, &wakeup);
  TopicWriter<msg::MeasurementPubSubType> bad(rogue, kMeasurementTopic, &wakeup);
  TopicReader<msg::MeasurementPubSubType> reader(controller, kMeasurementTopic, &wakeup);
  ASSERT_TRUE(wakeup.WaitFor(std::chrono::seconds(10), [&] {
    return reader.matched() == 2 && good.matched() == 1 && bad.matched() == 1;
  }));
  // The impostor announces the name "plant" after the plant did.
  DdsParticipant impostor(kQos, kParticipantProfileShm, domain, "plant");
  TopicWriter<msg::MeasurementPubSubType> fake(impostor, kMeasurementTopic, &wakeup);
  ASSERT_TRUE(wakeup.WaitFor(std::chrono::seconds(10),
                             [&] { return reader.matched() == 3 && fake.matched() == 1; }));

  // One sample at a time: the loop topics keep the last sample only.
  std::vector<std::uint64_t> taken;
  msg::Measurement m;
  const auto send = [&](TopicWriter<msg::MeasurementPubSubType>& w, std::uint64_t step) {
    const std::size_t before = taken.size() + reader.guard().dropped();
    Write(w, step);
    ASSERT_TRUE(wakeup.WaitFor(std::chrono::seconds(5),
                               [&] {
                                 while (reader.Take(m)) {
                                   taken.push_back(m.stamp().step());
                                   EXPECT_STREQ(reader.last_origin(), "plant");
                                   EXPECT_EQ(reader.last_writer(), plant.guid_prefix());
                                 }
                                 return taken.size() + reader.guard().dropped() > before;
                               }))
        << "sample " << step << " neither taken nor dropped";
  };
  for (std::uint64_t k = 0; k < 3; ++k) {
    send(bad, 100 + k);
    send(fake, 200 + k);
    send(good, k);
  }
  EXPECT_EQ(taken, (std::vector<std::uint64_t>{0, 1, 2}));
  EXPECT_EQ(reader.guard().dropped(), 6u);
  const nlohmann::json r = controller.ledger().Report()[kMeasurementTopic]["origins"];
  EXPECT_EQ(r["rogue " + ToString(rogue.guid_prefix())]["dropped"], 3) << r.dump();
  EXPECT_EQ(r["plant " + ToString(impostor.guid_prefix())]["dropped"], 3) << r.dump();
  EXPECT_EQ(controller.directory().Conflicts().size(), 1u);
}

TEST(DdsIntegrity, TheGuidPrefixCarriesTheProcessId) {
  DdsParticipant p(kQos, kParticipantProfileShm, TestDomain(21), "plant");
  EXPECT_EQ(PrefixProcessId(p.guid_prefix()), static_cast<std::uint16_t>(getpid() & 0xffff))
      << ToString(p.guid_prefix()) << " pid " << getpid()
      << ": Fast DDS lays out its prefixes otherwise; the launcher's check of its children's "
         "names (Run::NameTaken) needs another source of the process id";
}

}  // namespace dds_integrity_test
}  // namespace hgv::dds
