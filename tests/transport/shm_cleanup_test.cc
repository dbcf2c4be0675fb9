// Clean shutdown deletes every DDS entity, so no shared-memory files are left in /dev/shm.
// Runs alone (RUN_SERIAL): /dev/shm is shared by every process on the machine.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "testing/sample_messages.h"
#include "transport/participant.h"
#include "transport/typed.h"

namespace coopnav::transport {
namespace {

std::unique_ptr<Participant> MakeParticipant(const std::string& profile) {
  ParticipantOptions o;
  const char* env = std::getenv("COOPNAV_TEST_DOMAIN_ID");
  o.domain_id = env != nullptr ? std::atoi(env) : 78;
  o.profiles_file = std::string(COOPNAV_SOURCE_DIR) + "/config/dds/coopnav_profiles.xml";
  o.profile_name = profile;
  std::string error;
  auto p = Participant::Create(o, &error);
  EXPECT_NE(p, nullptr) << error;
  return p;
}

TEST(Shutdown, LeavesNoSharedMemoryFiles) {
  auto count_shm = [] {
    int n = 0;
    if (!std::filesystem::exists("/dev/shm")) return 0;
    for (const auto& e : std::filesystem::directory_iterator("/dev/shm")) {
      if (e.path().filename().string().rfind("fastrtps_", 0) == 0) ++n;
    }
    return n;
  };
  const int before = count_shm();
  {
    auto a = MakeParticipant("coopnav_shm");
    auto b = MakeParticipant("coopnav_shm");
    Writer<OdometryMsg> w(*a, "rt/test/shm_cleanup", TopicKind::kReliableStream);
    ReaderOptions ro;
    ro.kind = TopicKind::kReliableStream;
    Reader<OdometryMsg> r(*b, "rt/test/shm_cleanup", ro);
    ASSERT_TRUE(w.WaitForReaders(1, Duration::FromSeconds(10)));
    ASSERT_TRUE(w.Write(testing::MakeOdometry()));
    ASSERT_TRUE(r.WaitForSamples(0, Duration::FromSeconds(10)));
    EXPECT_GT(count_shm(), before);
  }
  EXPECT_EQ(count_shm(), before);
}

}  // namespace
}  // namespace coopnav::transport
