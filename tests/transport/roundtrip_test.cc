// Every message type through real Fast DDS: two participants in one process, on the domain id
// ctest assigned to this binary, so parallel tests never see each other.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "testing/sample_messages.h"
#include "transport/participant.h"
#include "transport/topics.h"
#include "transport/typed.h"

namespace coopnav::transport {
namespace {

int TestDomain() {
  const char* env = std::getenv("COOPNAV_TEST_DOMAIN_ID");
  return env != nullptr ? std::atoi(env) : 77;
}

std::string ProfilesFile() { return std::string(COOPNAV_SOURCE_DIR) + "/config/dds/coopnav_profiles.xml"; }

std::unique_ptr<Participant> MakeParticipant(const std::string& profile = "") {
  ParticipantOptions o;
  o.domain_id = TestDomain();
  if (!profile.empty()) {
    o.profiles_file = ProfilesFile();
    o.profile_name = profile;
  }
  std::string error;
  auto p = Participant::Create(o, &error);
  EXPECT_NE(p, nullptr) << error;
  return p;
}

template <typename Msg>
void ExpectRoundTrip(const Msg& sent, const std::string& topic, TopicKind kind,
                     const std::string& profile = "") {
  auto pub_participant = MakeParticipant(profile);
  auto sub_participant = MakeParticipant(profile);
  ASSERT_TRUE(pub_participant && sub_participant);
  Writer<Msg> writer(*pub_participant, topic, kind);
  ASSERT_TRUE(writer.ok()) << writer.error();
  ReaderOptions ro;
  ro.kind = kind;
  ro.delivery = Delivery::kQueue;
  Reader<Msg> reader(*sub_participant, topic, ro);
  ASSERT_TRUE(reader.ok()) << reader.error();
  ASSERT_TRUE(writer.WaitForReaders(1, Duration::FromSeconds(10))) << "no discovery on " << topic;
  ASSERT_TRUE(reader.WaitForWriters(1, Duration::FromSeconds(10)));
  // Best-effort samples sent before the reader's side of the match completes can be lost;
  // retry a few times rather than sleeping a fixed amount.
  for (int attempt = 0; attempt < 50 && reader.received_count() == 0; ++attempt) {
    ASSERT_TRUE(writer.Write(sent));
    reader.WaitForSamples(0, Duration::FromMilliseconds(100));
  }
  auto got = reader.queue().TryPop();
  ASSERT_TRUE(got.has_value()) << "nothing arrived on " << topic;
  EXPECT_EQ(got->msg, testing::AfterWire(sent));
}

TEST(RoundTrip, TrackedHumans) {
  ExpectRoundTrip(testing::MakeTrackedHumans(20), topics::kHumanTracks, TopicKind::kSensor);
}
TEST(RoundTrip, TrackedHumansEmptyAndLarge) {
  // More than the 100 elements unbounded sequences are preallocated for.
  ExpectRoundTrip(testing::MakeTrackedHumans(0), "rt/test/empty_tracks", TopicKind::kReliableStream);
  ExpectRoundTrip(testing::MakeTrackedHumans(250), "rt/test/many_tracks", TopicKind::kReliableStream);
}
TEST(RoundTrip, LaserScan720) {
  ExpectRoundTrip(testing::MakeScan(720), topics::kScan, TopicKind::kSensor);
}
TEST(RoundTrip, LaserScanLarge) {
  ExpectRoundTrip(testing::MakeScan(20000), "rt/test/big_scan", TopicKind::kReliableStream);
}
TEST(RoundTrip, Odometry) {
  ExpectRoundTrip(testing::MakeOdometry(), topics::kOdom, TopicKind::kSensor);
}
TEST(RoundTrip, GoalPose) {
  ExpectRoundTrip(testing::MakePoseStamped(), topics::kGoalPose, TopicKind::kEvent);
}
TEST(RoundTrip, Path) {
  ExpectRoundTrip(testing::MakePath(300), topics::kGlobalPlan, TopicKind::kEvent);
}
TEST(RoundTrip, Twist) {
  ExpectRoundTrip(TwistMsg{{0.4, 0.0, -0.3}}, topics::kCmdVel, TopicKind::kCommand);
}
TEST(RoundTrip, TwistStamped) {
  ExpectRoundTrip(TwistStampedMsg{testing::MakeHeader(3), {0.4, 0.1, -0.3}}, "rt/test/cmd_vel_stamped",
                  TopicKind::kCommand);
}
TEST(RoundTrip, OccupancyGrid) {
  ExpectRoundTrip(testing::MakeGrid(200, 100), topics::kMap, TopicKind::kLatched);
}
TEST(RoundTrip, CooperativePlan) {
  ExpectRoundTrip(testing::MakePlan(40, 8), topics::kLocalPlan, TopicKind::kEvent);
}
TEST(RoundTrip, PlannerStatus) {
  ExpectRoundTrip(testing::MakeStatus(), topics::kStatus, TopicKind::kLatched);
}

TEST(RoundTrip, EveryShippedProfileWorks) {
  for (const char* profile : {"coopnav_default", "coopnav_localhost", "coopnav_shm"}) {
    SCOPED_TRACE(profile);
    ExpectRoundTrip(testing::MakeOdometry(), std::string("rt/test/profile_") + profile,
                    TopicKind::kReliableStream, profile);
  }
}

TEST(Latched, LateJoinerGetsTheLastMap) {
  auto pub = MakeParticipant();
  Writer<OccupancyGridMsg> writer(*pub, "rt/test/latched_map", TopicKind::kLatched);
  const auto first = testing::MakeGrid(10, 10, 1);
  const auto last = testing::MakeGrid(20, 10, 2);
  ASSERT_TRUE(writer.Write(first));
  ASSERT_TRUE(writer.Write(last));
  // The reader is created after both writes: transient-local durability must deliver `last`.
  auto sub = MakeParticipant();
  ReaderOptions ro;
  ro.kind = TopicKind::kLatched;
  Reader<OccupancyGridMsg> reader(*sub, "rt/test/latched_map", ro);
  ASSERT_TRUE(reader.WaitForSamples(0, Duration::FromSeconds(10)));
  EXPECT_EQ(reader.latest().Latest()->msg, testing::AfterWire(last));
}

TEST(LatestDelivery, KeepsOnlyTheNewestSample) {
  auto pub = MakeParticipant();
  auto sub = MakeParticipant();
  Writer<OdometryMsg> writer(*pub, "rt/test/latest", TopicKind::kReliableStream);
  ReaderOptions ro;
  ro.kind = TopicKind::kReliableStream;
  Reader<OdometryMsg> reader(*sub, "rt/test/latest", ro);
  ASSERT_TRUE(writer.WaitForReaders(1, Duration::FromSeconds(10)));
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(writer.Write(testing::MakeOdometry(i)));
  ASSERT_TRUE(reader.WaitForSamples(19, Duration::FromSeconds(10)));
  EXPECT_EQ(reader.latest().Latest()->msg, testing::AfterWire(testing::MakeOdometry(19)));
  EXPECT_EQ(reader.latest().sequence(), 20u);
}

TEST(Participant, BadOptionsAreClearErrors) {
  std::string error;
  ParticipantOptions o;
  o.domain_id = 233;
  EXPECT_EQ(Participant::Create(o, &error), nullptr);
  EXPECT_NE(error.find("outside [0, 232]"), std::string::npos) << error;
  o.domain_id = TestDomain();
  o.profiles_file = "/nonexistent/profiles.xml";
  EXPECT_EQ(Participant::Create(o, &error), nullptr);
  EXPECT_NE(error.find("does not exist"), std::string::npos) << error;
  o.profiles_file = ProfilesFile();
  o.profile_name = "no_such_profile";
  EXPECT_EQ(Participant::Create(o, &error), nullptr);
  EXPECT_NE(error.find("no_such_profile"), std::string::npos) << error;
}

TEST(Participant, TopicWithTwoTypesIsRejected) {
  auto p = MakeParticipant();
  Writer<OdometryMsg> odom(*p, "rt/test/clash", TopicKind::kSensor);
  ASSERT_TRUE(odom.ok());
  Writer<LaserScanMsg> scan(*p, "rt/test/clash", TopicKind::kSensor);
  EXPECT_FALSE(scan.ok());
  EXPECT_NE(scan.error().find("already has type"), std::string::npos) << scan.error();
}

}  // namespace
}  // namespace coopnav::transport
