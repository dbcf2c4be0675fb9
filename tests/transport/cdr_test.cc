// CDR serialisation as on the wire, for recordings and fuzzing.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "testing/sample_messages.h"
#include "transport/typed.h"

namespace coopnav::transport {
namespace {

template <typename Msg>
void ExpectCdrRoundTrip(const Msg& msg) {
  std::vector<uint8_t> bytes;
  ASSERT_TRUE(SerializeCdr(msg, &bytes));
  ASSERT_GE(bytes.size(), 4u);
  EXPECT_EQ(bytes[0], 0x00);  // CDR_LE encapsulation, as ROS 2 writes it
  EXPECT_EQ(bytes[1], 0x01);
  Msg back;
  ASSERT_TRUE(DeserializeCdr(bytes.data(), bytes.size(), &back));
  EXPECT_EQ(back, testing::AfterWire(msg));
}

TEST(Cdr, RoundTripsEveryType) {
  ExpectCdrRoundTrip(testing::MakeTrackedHumans(20));
  ExpectCdrRoundTrip(testing::MakeScan(720));
  ExpectCdrRoundTrip(testing::MakeOdometry());
  ExpectCdrRoundTrip(testing::MakePoseStamped());
  ExpectCdrRoundTrip(testing::MakePath(150));
  ExpectCdrRoundTrip(TwistMsg{{0.1, 0.2, 0.3}});
  ExpectCdrRoundTrip(TwistStampedMsg{testing::MakeHeader(1), {0.1, 0.2, 0.3}});
  ExpectCdrRoundTrip(testing::MakeGrid(30, 20));
  ExpectCdrRoundTrip(testing::MakePlan(20, 3));
  ExpectCdrRoundTrip(testing::MakeStatus());
}

TEST(Cdr, TwistHasTheRos2WireLayout) {
  // geometry_msgs/Twist is six little-endian doubles after the encapsulation header.
  std::vector<uint8_t> bytes;
  ASSERT_TRUE(SerializeCdr(TwistMsg{{1.0, 0.0, 0.0}}, &bytes));
  ASSERT_EQ(bytes.size(), 4u + 48u);
  double vx = 0.0;
  std::memcpy(&vx, bytes.data() + 4, sizeof(vx));
  EXPECT_EQ(vx, 1.0);
}

TEST(Cdr, TruncatedAndGarbageInputIsRejectedNotCrashed) {
  std::vector<uint8_t> bytes;
  ASSERT_TRUE(SerializeCdr(testing::MakeScan(100), &bytes));
  LaserScanMsg out;
  for (size_t n : {size_t{0}, size_t{3}, size_t{4}, size_t{20}, bytes.size() / 2}) {
    EXPECT_FALSE(DeserializeCdr(bytes.data(), n, &out)) << n;
  }
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int i = 0; i < 2000; ++i) {
    std::vector<uint8_t> junk(4 + static_cast<size_t>(i % 300));
    for (auto& b : junk) b = static_cast<uint8_t>(byte(rng));
    junk[0] = 0;
    junk[1] = 1;
    TrackedHumansMsg t;
    DeserializeCdr(junk.data(), junk.size(), &t);  // must simply return
  }
}

}  // namespace
}  // namespace coopnav::transport
