// The RAII DDS layer on the host: a sample crosses between two participants intact, QoS comes
// from the XML profiles by name, a missing profile is named, and incompatible QoS is reported
// with the policy that does not match.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "hgv/dds/participant.h"
#include "hgv/dds/topic_reader.h"
#include "hgv/dds/topic_writer.h"
#include "hgv/dds/topics.h"

namespace hgv::dds {
namespace dds_pubsub_test {

const std::string kQos = std::string(HGV_SOURCE_DIR) + "/config/qos/hgv_qos.xml";

// A domain of its own, so that tests running in parallel never meet.
int TestDomain(int offset) {
  return 1 + (getpid() * 7 + offset) % 200;
}

TEST(DdsPubSub, MeasurementCrossesBetweenParticipantsIntact) {
  Wakeup wakeup;
  DdsParticipant a(kQos, kParticipantProfileShm, TestDomain(0), "plant");  // measurement's writer
  DdsParticipant b(kQos, kParticipantProfileShm, TestDomain(0), "test_reader");
  TopicWriter<msg::MeasurementPubSubType> writer(a, kMeasurementTopic, &wakeup);
  TopicReader<msg::MeasurementPubSubType> reader(b, kMeasurementTopic, &wakeup);
  ASSERT_TRUE(wakeup.WaitFor(std::chrono::seconds(10), [&] {
    return writer.matched() == 1 && reader.matched() == 1;
  })) << "no discovery within 10 s";

  msg::Measurement m;
  std::uint64_t seq = 0;
  FillStamp(m.stamp(), 42, 0.042, 7, seq);
  m.attitude_rad({0.1, -0.2, 0.3});
  m.body_rates_radps({1e-3, -2e-3, 3e-3});
  m.dynamic_pressure_Pa(12345.5);
  m.mach(6.25);
  m.V_mps(1900.0);
  m.gamma_rad(-0.01);
  ASSERT_TRUE(writer.Write(m));
  EXPECT_EQ(seq, 1u);

  msg::Measurement got;
  ASSERT_TRUE(wakeup.WaitFor(std::chrono::seconds(5), [&] { return reader.Take(got); }));
  EXPECT_EQ(got.stamp().step(), 42u);
  EXPECT_EQ(got.stamp().seq(), 0u);
  EXPECT_EQ(got.stamp().run_id(), 7u);
  EXPECT_GT(got.stamp().source_time_ns(), 1'600'000'000'000'000'000LL);  // after 2020
  EXPECT_EQ(got.attitude_rad()[1], -0.2);
  EXPECT_EQ(got.body_rates_radps()[2], 3e-3);
  EXPECT_EQ(got.dynamic_pressure_Pa(), 12345.5);
  EXPECT_EQ(got.mach(), 6.25);
  EXPECT_EQ(got.gamma_rad(), -0.01);
}

TEST(DdsPubSub, MissingProfileIsNamed) {
  Wakeup wakeup;
  DdsParticipant a(kQos, kParticipantProfileShm, TestDomain(1), "test_missing");
  try {
    TopicWriter<msg::MeasurementPubSubType> w(a, kMeasurementTopic, &wakeup, "no_such_profile");
    FAIL() << "a writer was created without its profile";
  } catch (const DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("'no_such_profile'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(DdsParticipant(kQos, "no_participant_profile", TestDomain(1), "x"), DdsError);
}

// (A file missing a topic profile is checked in a fresh process: LauncherHost.MissingQosProfile.)
TEST(DdsPubSub, CheckQosProfilesAcceptsTheRepositoryFileAndNamesAMissingParticipantProfile) {
  EXPECT_NO_THROW(CheckQosProfiles(kQos, kParticipantProfileShm));
  EXPECT_NO_THROW(CheckQosProfiles(kQos, kParticipantProfileNetwork));
  try {
    CheckQosProfiles(kQos, "hgv_participant_tsn");
    FAIL() << "an absent participant profile passed";
  } catch (const DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("'hgv_participant_tsn'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CheckQosProfiles(std::string(HGV_SOURCE_DIR) + "/config/qos/none.xml",
                                kParticipantProfileShm),
               DdsError);
}

TEST(DdsPubSub, IncompatibleQosIsReportedWithThePolicy) {
  const std::string file = std::string(HGV_TEST_WORK_DIR) + "/best_effort_qos.xml";
  std::filesystem::create_directories(HGV_TEST_WORK_DIR);
  std::ofstream(file) << R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>
  <data_writer profile_name="best_effort_measurement">
    <qos><reliability><kind>BEST_EFFORT</kind></reliability></qos>
  </data_writer>
</profiles></dds>)";
  LoadQosProfiles(file);
  Wakeup wakeup;
  DdsParticipant a(kQos, kParticipantProfileShm, TestDomain(3), "plant");
  DdsParticipant b(kQos, kParticipantProfileShm, TestDomain(3), "test_reliable_reader");
  TopicWriter<msg::MeasurementPubSubType> writer(a, kMeasurementTopic, &wakeup,
                                                 "best_effort_measurement");
  TopicReader<msg::MeasurementPubSubType> reader(b, kMeasurementTopic, &wakeup);
  ASSERT_TRUE(wakeup.WaitFor(std::chrono::seconds(10), [&] { return !reader.error().empty(); }))
      << "no incompatible-QoS report within 10 s";
  EXPECT_NE(reader.error().find("RELIABILITY"), std::string::npos) << reader.error();
  EXPECT_NE(reader.error().find("measurement"), std::string::npos) << reader.error();
  EXPECT_EQ(reader.matched(), 0);
}

}  // namespace dds_pubsub_test
}  // namespace hgv::dds
