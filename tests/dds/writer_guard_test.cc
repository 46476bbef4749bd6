// Integrity without security (writer_guard.h, sample_checks.h): who may write which topic, how a
// name is bound to the first participant that announced it, what a reader drops and counts, and
// that a sample of a known writer is admitted without a heap allocation.
#include <gtest/gtest.h>

#include "hgv/dds/sample_checks.h"
#include "hgv/dds/topics.h"
#include "hgv/dds/writer_guard.h"
#include "support/allocation_counter.h"

namespace hgv::dds {
namespace writer_guard_test {

GuidPrefix Prefix(std::uint8_t id) {
  GuidPrefix p{};
  p[0] = 0x01;
  p[1] = 0x0f;
  p[11] = id;
  return p;
}

TEST(WriterGuard, GrantsAreThoseOfThePermissions) {
  EXPECT_TRUE(ExpectedWritersOf(kMeasurementTopic).Allows("plant"));
  EXPECT_FALSE(ExpectedWritersOf(kMeasurementTopic).Allows("controller"));
  EXPECT_TRUE(ExpectedWritersOf(kSurfaceCommandTopic).Allows("controller"));
  EXPECT_FALSE(ExpectedWritersOf(kSurfaceCommandTopic).Allows("launcher"));
  EXPECT_TRUE(ExpectedWritersOf(kActuatorFeedbackTopic).Allows("bridge"));
  EXPECT_TRUE(ExpectedWritersOf(kFaultAckTopic).Allows("bridge"));
  EXPECT_TRUE(ExpectedWritersOf(kFaultCommandTopic).Allows("launcher"));
  EXPECT_FALSE(ExpectedWritersOf(kFaultCommandTopic).Allows("bridge"));
  EXPECT_TRUE(ExpectedWritersOf(kBenchControlTopic).Allows("launcher"));
  EXPECT_FALSE(ExpectedWritersOf(kBenchControlTopic).Allows("plant"));
  for (const char* n : {"plant", "controller", "bridge"}) {
    EXPECT_TRUE(ExpectedWritersOf(kHeartbeatTopic).Allows(n)) << n;
  }
  EXPECT_FALSE(ExpectedWritersOf(kHeartbeatTopic).Allows("launcher"));
  EXPECT_TRUE(ExpectedWritersOf("latency_topic").Allows("anyone"));
}

TEST(WriterGuard, TheFirstParticipantOfANameHoldsItUntilItLeaves) {
  ParticipantDirectory d;
  d.Discovered(Prefix(1), "controller");
  d.Discovered(Prefix(2), "controller");
  EXPECT_EQ(d.Find(Prefix(1)).kind, OriginKind::kBound);
  EXPECT_EQ(d.Find(Prefix(2)).kind, OriginKind::kImpostor);
  EXPECT_STREQ(d.Find(Prefix(2)).name, "controller");
  EXPECT_EQ(d.Find(Prefix(3)).kind, OriginKind::kUnknown);
  ASSERT_EQ(d.Conflicts().size(), 1u);
  EXPECT_NE(d.Conflicts()[0].find("'controller' announced by " + ToString(Prefix(2))),
            std::string::npos);
  // The holder leaves (a run's participants are restarted for the next run): a new one binds.
  d.Removed(Prefix(1));
  d.Removed(Prefix(2));
  d.Discovered(Prefix(4), "controller");
  EXPECT_EQ(d.Find(Prefix(4)).kind, OriginKind::kBound);
  // What the one that left wrote before it left is still its own (a last record batch waiting in
  // a reader's history); the impostor stays one.
  EXPECT_EQ(d.Find(Prefix(1)).kind, OriginKind::kBound);
  EXPECT_EQ(d.Find(Prefix(2)).kind, OriginKind::kImpostor);
}

// With security Fast DDS reports the handshake's outcome before or after the discovery: the
// directory keeps both, an entry with only an outcome is no origin yet, and the exit summary shows
// who was never authenticated (a start-up stall between two participants is then visible).
TEST(WriterGuard, PeersShowWhoWasAuthenticatedAndWhoWasOnlyDiscovered) {
  ParticipantDirectory d;
  d.Authenticated(Prefix(1), true);
  EXPECT_EQ(d.Find(Prefix(1)).kind, OriginKind::kUnknown);
  d.Discovered(Prefix(1), "plant");
  d.Discovered(Prefix(2), "controller");
  d.Authenticated(Prefix(3), false);
  EXPECT_EQ(d.Find(Prefix(1)).kind, OriginKind::kBound);
  const nlohmann::json peers = d.Peers();
  ASSERT_EQ(peers.size(), 3u) << peers.dump();
  EXPECT_EQ(peers[ToString(Prefix(1))]["name"], "plant");
  EXPECT_EQ(peers[ToString(Prefix(1))]["authenticated"], true);
  EXPECT_TRUE(peers[ToString(Prefix(2))]["authenticated"].is_null());
  EXPECT_EQ(peers[ToString(Prefix(3))]["authenticated"], false);
  EXPECT_EQ(peers[ToString(Prefix(3))]["name"], "");
  EXPECT_LE(peers[ToString(Prefix(1))]["at_s"].get<double>(),
            peers[ToString(Prefix(2))]["at_s"].get<double>());
}

// With DDS-Security a name belongs to the first participant the handshake authorised, in
// either order of discovery and outcome. A participant of another CA that is discovered first
// (Fast DDS reports it, measured in LauncherSecurity.OutsidersReachNothing...) holds nothing.
TEST(WriterGuard, WithSecurityOnlyAnAuthorisedParticipantHoldsAName) {
  ParticipantDirectory d;
  d.RequireAuthentication();
  d.Own(Prefix(9), "launcher");
  EXPECT_EQ(d.Find(Prefix(9)).kind, OriginKind::kBound);
  d.Discovered(Prefix(1), "controller");  // another CA's: discovered, handshake not over
  EXPECT_EQ(d.Find(Prefix(1)).kind, OriginKind::kUnknown);
  d.Authenticated(Prefix(1), false);
  EXPECT_EQ(d.Find(Prefix(1)).kind, OriginKind::kRefused);
  d.Discovered(Prefix(2), "controller");  // the bench's, discovered before its outcome
  EXPECT_EQ(d.Find(Prefix(2)).kind, OriginKind::kUnknown);
  d.Authenticated(Prefix(2), true);
  EXPECT_EQ(d.Find(Prefix(2)).kind, OriginKind::kBound);
  d.Authenticated(Prefix(3), true);  // outcome before discovery
  d.Discovered(Prefix(3), "plant");
  EXPECT_EQ(d.Find(Prefix(3)).kind, OriginKind::kBound);
  EXPECT_TRUE(d.Conflicts().empty());
  // A second authorised participant of a held name (one certificate used twice) is an impostor.
  d.Authenticated(Prefix(4), true);
  d.Discovered(Prefix(4), "plant");
  EXPECT_EQ(d.Find(Prefix(4)).kind, OriginKind::kImpostor);
  ASSERT_EQ(d.Conflicts().size(), 1u);
  // A holder whose handshake is refused later (a revalidation) frees its name.
  d.Discovered(Prefix(5), "bridge");
  d.Authenticated(Prefix(5), true);
  d.Authenticated(Prefix(5), false);
  EXPECT_EQ(d.Find(Prefix(5)).kind, OriginKind::kRefused);
  d.Authenticated(Prefix(6), true);
  d.Discovered(Prefix(6), "bridge");
  EXPECT_EQ(d.Find(Prefix(6)).kind, OriginKind::kBound);
  // A reader drops the refused participant's samples and says why; the holder's pass.
  ReaderGuard g(&d, "bridge", kSurfaceCommandTopic, ExpectedWritersOf(kSurfaceCommandTopic));
  EXPECT_EQ(g.Admit(Prefix(1)), nullptr);
  EXPECT_STREQ(g.Admit(Prefix(2)), "controller");
  EXPECT_EQ(g.Report()["origins"]["controller " + ToString(Prefix(1))]["reason"],
            "DDS-Security refused its authentication");
  // Without security the same order makes the first announcer the holder (the limit stated in
  // writer_guard.h).
  ParticipantDirectory open;
  open.Discovered(Prefix(1), "controller");
  open.Authenticated(Prefix(1), false);
  open.Discovered(Prefix(2), "controller");
  EXPECT_EQ(open.Find(Prefix(1)).kind, OriginKind::kBound);
  EXPECT_EQ(open.Find(Prefix(2)).kind, OriginKind::kImpostor);
}

TEST(WriterGuard, ForeignWritersAreDroppedAndCountedPerOrigin) {
  ParticipantDirectory d;
  d.Discovered(Prefix(1), "controller");
  d.Discovered(Prefix(2), "rogue");
  d.Discovered(Prefix(3), "controller");  // an impostor of the controller
  ReaderGuard g(&d, "bridge", kSurfaceCommandTopic, ExpectedWritersOf(kSurfaceCommandTopic));
  ASSERT_NE(g.Admit(Prefix(1)), nullptr);
  EXPECT_STREQ(g.Admit(Prefix(1)), "controller");
  for (int i = 0; i < 5; ++i) EXPECT_EQ(g.Admit(Prefix(2)), nullptr);
  for (int i = 0; i < 2; ++i) EXPECT_EQ(g.Admit(Prefix(3)), nullptr);
  EXPECT_EQ(g.Admit(Prefix(9)), nullptr);  // not discovered
  EXPECT_EQ(g.dropped(), 8u);
  const nlohmann::json r = g.Report();
  EXPECT_EQ(r["origins"]["rogue " + ToString(Prefix(2))]["dropped"], 5);
  EXPECT_EQ(r["origins"]["controller " + ToString(Prefix(3))]["dropped"], 2);
  EXPECT_EQ(r["origins"]["controller " + ToString(Prefix(3))]["reason"],
            "announces a participant name another participant holds");
  EXPECT_EQ(r["origins"]["(undiscovered)"]["dropped"], 1);
  // Discovered later, after the controller left: admitted (an undiscovered origin is not
  // remembered, its discovery may have been on the way).
  d.Removed(Prefix(1));
  d.Discovered(Prefix(9), "controller");
  EXPECT_STREQ(g.Admit(Prefix(9)), "controller");
}

TEST(WriterGuard, RefusedContentCountsAgainstItsWriter) {
  ParticipantDirectory d;
  d.Discovered(Prefix(1), "bridge");
  ReaderGuard g(&d, "launcher", kHeartbeatTopic, ExpectedWritersOf(kHeartbeatTopic));
  ASSERT_NE(g.Admit(Prefix(1)), nullptr);
  g.Refuse(Prefix(1), "heartbeat in another participant's name");
  EXPECT_EQ(g.dropped(), 1u);
  EXPECT_EQ(g.Report()["origins"]["bridge " + ToString(Prefix(1))]["reason"],
            "heartbeat in another participant's name");
  // Still admitted: its own heartbeats are its to send.
  EXPECT_NE(g.Admit(Prefix(1)), nullptr);
}

TEST(WriterGuard, MoreOriginsThanTheTableAreStillJudgedAndCounted) {
  ParticipantDirectory d;
  for (std::uint8_t i = 0; i < 20; ++i) d.Discovered(Prefix(i), "rogue" + std::to_string(i));
  d.Discovered(Prefix(100), "plant");
  ReaderGuard g(&d, "controller", kMeasurementTopic, ExpectedWritersOf(kMeasurementTopic));
  for (std::uint8_t i = 0; i < 20; ++i) EXPECT_EQ(g.Admit(Prefix(i)), nullptr);
  EXPECT_STREQ(g.Admit(Prefix(100)), "plant");
  EXPECT_EQ(g.dropped(), 20u);
  EXPECT_EQ(g.Report()["origins"]["(others)"]["dropped"], 20 - ReaderGuard::kOrigins);
}

TEST(WriterGuard, AKnownWriterIsAdmittedWithoutAllocation) {
  ParticipantDirectory d;
  d.Discovered(Prefix(1), "plant");
  d.Discovered(Prefix(2), "rogue");
  ReaderGuard g(&d, "controller", kMeasurementTopic, ExpectedWritersOf(kMeasurementTopic));
  g.Admit(Prefix(1));
  g.Admit(Prefix(2));  // classified and logged once
  test::CountAllocations count;
  for (int i = 0; i < 1000; ++i) {
    g.Admit(Prefix(1));
    g.Admit(Prefix(2));
  }
  EXPECT_EQ(count.count(), 0);
  EXPECT_EQ(g.dropped(), 1001u);
}

TEST(WriterGuard, LedgerKeepsTheReportsOfDestroyedReaders) {
  ParticipantDirectory d;
  d.Discovered(Prefix(2), "rogue");
  IntegrityLedger ledger;
  {
    ReaderGuard g(&d, "plant", kSurfaceCommandTopic, ExpectedWritersOf(kSurfaceCommandTopic));
    ledger.Register(&g);
    g.Admit(Prefix(2));
    g.Admit(Prefix(2));
    EXPECT_EQ(ledger.dropped(), 2u);
    ledger.Unregister(&g);
  }
  ReaderGuard g2(&d, "plant", kSurfaceCommandTopic, ExpectedWritersOf(kSurfaceCommandTopic));
  ledger.Register(&g2);
  g2.Admit(Prefix(2));
  EXPECT_EQ(ledger.dropped(), 3u);
  EXPECT_EQ(
      ledger.Report()[kSurfaceCommandTopic]["origins"]["rogue " + ToString(Prefix(2))]["dropped"],
      3);
  ledger.Unregister(&g2);
}

TEST(SampleChecks, ControlOfThisRunStartsOnceAndStops) {
  msg::BenchControl c;
  c.stamp().run_id(2);
  c.command(kCommandStart);
  c.steps(1000);
  EXPECT_EQ(AcceptControl(c, 1, false, false), ControlDecision::kOtherRun);
  EXPECT_EQ(AcceptControl(c, 2, false, false), ControlDecision::kStart);
  EXPECT_EQ(AcceptControl(c, 2, true, false), ControlDecision::kIgnored);
  EXPECT_EQ(AcceptControl(c, 2, false, true), ControlDecision::kIgnored);
  c.steps(0);
  EXPECT_EQ(AcceptControl(c, 2, false, false), ControlDecision::kIgnored);
  c.command(kCommandStop);
  EXPECT_EQ(AcceptControl(c, 2, true, false), ControlDecision::kStop);
  c.command(7);
  EXPECT_EQ(AcceptControl(c, 2, false, false), ControlDecision::kIgnored);
}

TEST(SampleChecks, AHeartbeatSpeaksOnlyForItsWriter) {
  msg::Heartbeat hb;
  hb.participant("plant");
  hb.stamp().run_id(1);
  hb.state(static_cast<std::uint8_t>(NodeState::kFailed));
  EXPECT_EQ(AcceptHeartbeat(hb, "plant", 1), HeartbeatDecision::kAccept);
  EXPECT_EQ(AcceptHeartbeat(hb, "bridge", 1), HeartbeatDecision::kForgedName);
  EXPECT_EQ(AcceptHeartbeat(hb, "plant", 2), HeartbeatDecision::kOtherRun);
  hb.state(5);
  EXPECT_EQ(AcceptHeartbeat(hb, "plant", 1), HeartbeatDecision::kInvalidState);
}

TEST(SampleChecks, AnswersAndRecordStepsAreBounded) {
  msg::Stamp s;
  s.step(4);
  s.run_id(1);
  EXPECT_TRUE(IsAnswerOf(s, 4, 1));
  EXPECT_FALSE(IsAnswerOf(s, 3, 1));
  EXPECT_FALSE(IsAnswerOf(s, 4, 2));
  EXPECT_TRUE(AcceptRecordStep(5, 5, 1000));
  EXPECT_FALSE(AcceptRecordStep(4, 5, 1000));  // already joined
  EXPECT_FALSE(AcceptRecordStep(1000, 5, 1000));
  EXPECT_FALSE(AcceptRecordStep(~0ull, 5, 1000));
}

}  // namespace writer_guard_test
}  // namespace hgv::dds
