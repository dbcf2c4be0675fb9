#include "perception_bridge/track_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace coopnav::perception {
namespace {

HumanTrack Human(uint64_t id, double x, double y, double theta = 0.0) {
  HumanTrack h;
  h.id = id;
  h.pose = {x, y, theta};
  return h;
}

TrackedHumansMsg Msg(double t_s, std::vector<HumanTrack> humans) {
  TrackedHumansMsg m;
  m.header.stamp = Time::FromSeconds(t_s);
  m.header.frame_id = "map";
  m.humans = std::move(humans);
  return m;
}

const FilteredTrack* Find(const TrackFilter& f, uint64_t id) {
  for (const auto& t : f.tracks()) {
    if (t.id == id && t.state != TrackState::kLost) return &t;
  }
  return nullptr;
}

constexpr Pose2D kRobotFarAway{100.0, 100.0, 0.0};

TEST(TrackFilter, VelocityFromNoisy100HzTrackIsWithin5cmPerSecondOfTruth) {
  TrackFilter f(TrackFilterOptions{});
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0.0, 0.01);
  const Vec2 v_true{0.8, -0.3};
  size_t outputs = 0;
  double worst = 0.0;
  for (int i = 0; i < 1000; ++i) {  // 10 s at 100 Hz
    const double t = 1000.0 + 0.01 * i;
    const double x = 1.0 + v_true.x * (t - 1000.0) + noise(rng);
    const double y = 2.0 + v_true.y * (t - 1000.0) + noise(rng);
    ASSERT_EQ(f.Update(Msg(t, {Human(7, x, y)}), kRobotFarAway), CycleStatus::kOk);
    if (!f.output_updated() || t < 1000.5) continue;  // window not yet full
    const FilteredTrack* tr = Find(f, 7);
    ASSERT_NE(tr, nullptr);
    ++outputs;
    worst = std::max(worst, (tr->velocity_mps - v_true).Norm());
    EXPECT_NEAR(tr->pose.theta, std::atan2(v_true.y, v_true.x), 0.1);
    // Lag-compensated: the position is the true current position within a few mm.
    const double t_s = (tr->stamp - Time::FromSeconds(1000.0)).Seconds();
    EXPECT_LT((tr->pose.Position() - Vec2{1.0 + v_true.x * t_s, 2.0 + v_true.y * t_s}).Norm(),
              0.02);
    EXPECT_FALSE(tr->is_static);
  }
  EXPECT_LT(worst, 0.05);
  // Resampled at 10 Hz: 9.5 s of full-window outputs.
  EXPECT_GE(outputs, 94u);
  EXPECT_LE(outputs, 96u);
  EXPECT_EQ(f.counters().samples_accepted, 1000u);
}

TEST(TrackFilter, OutputRateAndWindowAreConfigurable) {
  TrackFilterOptions o;
  o.output_rate_hz = 5.0;
  o.window_s = 0.2;
  o.min_velocity_span_s = 0.1;
  TrackFilter f(o);
  size_t outputs = 0;
  for (int i = 0; i < 200; ++i) {  // 2 s at 100 Hz, 1 m/s
    f.Update(Msg(10.0 + 0.01 * i, {Human(1, 0.01 * i, 0.0)}), std::nullopt);
    outputs += f.output_updated() ? 1 : 0;
  }
  EXPECT_EQ(outputs, 10u);
  EXPECT_NEAR(Find(f, 1)->velocity_mps.x, 1.0, 1e-6);
}

TEST(TrackFilter, TurningHumanHasTurnRate) {
  TrackFilter f(TrackFilterOptions{});
  const double w = 0.5, r = 2.0;  // 1 m/s on a 2 m circle: 0.5 rad/s
  for (int i = 0; i < 500; ++i) {
    const double t = 0.01 * i;
    f.Update(Msg(1.0 + t, {Human(3, r * std::sin(w * t), r - r * std::cos(w * t))}), std::nullopt);
  }
  const FilteredTrack* tr = Find(f, 3);
  ASSERT_NE(tr, nullptr);
  EXPECT_NEAR(tr->turn_rate_radps, 0.5, 0.02);
  EXPECT_NEAR(tr->speed_mps, 1.0, 0.02);
}

TEST(TrackFilter, LifecycleNewUpdatedLostAndReusedIdIsNewPerson) {
  TrackFilter f(TrackFilterOptions{});  // lost after 1 s
  f.Update(Msg(1.0, {Human(5, 1.0, 1.0)}), std::nullopt);
  ASSERT_TRUE(f.output_updated());
  ASSERT_NE(Find(f, 5), nullptr);
  EXPECT_EQ(Find(f, 5)->state, TrackState::kNew);
  const uint64_t first_uid = Find(f, 5)->uid;
  f.Update(Msg(1.1, {Human(5, 1.0, 1.0)}), std::nullopt);
  ASSERT_TRUE(f.output_updated());
  EXPECT_EQ(Find(f, 5)->state, TrackState::kUpdated);
  EXPECT_EQ(Find(f, 5)->uid, first_uid);

  // Silence for 1.5 s; Expire reports the loss once.
  f.Expire(Time::FromSeconds(2.0));
  EXPECT_FALSE(f.output_updated() && f.tracks().empty());
  f.Expire(Time::FromSeconds(2.2));
  ASSERT_TRUE(f.output_updated());
  ASSERT_EQ(f.tracks().size(), 1u);
  EXPECT_EQ(f.tracks()[0].state, TrackState::kLost);
  EXPECT_EQ(f.tracks()[0].uid, first_uid);
  EXPECT_EQ(f.counters().tracks_lost, 1u);

  // The same tracker id 5 m away: a new person, no jump rejection, fresh history.
  f.Update(Msg(2.5, {Human(5, 6.0, 1.0)}), std::nullopt);
  ASSERT_TRUE(f.output_updated());
  ASSERT_EQ(f.tracks().size(), 1u);
  EXPECT_EQ(f.tracks()[0].state, TrackState::kNew);
  EXPECT_NE(f.tracks()[0].uid, first_uid);
  EXPECT_DOUBLE_EQ(f.tracks()[0].pose.x, 6.0);
  EXPECT_EQ(f.counters().impossible_jump, 0u);
  EXPECT_EQ(f.counters().tracks_created, 2u);
}

TEST(TrackFilter, LossDetectedFromLaterMessagesWithoutExpire) {
  TrackFilter f(TrackFilterOptions{});
  f.Update(Msg(1.0, {Human(1, 0, 0), Human(2, 3, 0)}), std::nullopt);
  f.Update(Msg(1.6, {Human(2, 3, 0)}), std::nullopt);
  f.Update(Msg(2.2, {Human(2, 3, 0)}), std::nullopt);  // id 1 silent 1.2 s, id 2 for 0.6 s
  ASSERT_TRUE(f.output_updated());
  ASSERT_EQ(f.tracks().size(), 2u);
  size_t lost = 0;
  for (const auto& t : f.tracks()) lost += (t.state == TrackState::kLost && t.id == 1) ? 1 : 0;
  EXPECT_EQ(lost, 1u);
}

TEST(TrackFilter, StandingHumanBecomesStaticAfterMinDuration) {
  TrackFilter f(TrackFilterOptions{});  // < 0.1 m/s for 1 s
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.01);
  bool static_at_0_5 = true, static_at_1_6 = false;
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.01 * i;
    f.Update(Msg(5.0 + t, {Human(9, 2.0 + noise(rng), 1.0 + noise(rng), 1.2)}), std::nullopt);
    if (!f.output_updated()) continue;
    if (std::abs(t - 0.5) < 1e-9) static_at_0_5 = Find(f, 9)->is_static;
    if (std::abs(t - 1.6) < 1e-9) static_at_1_6 = Find(f, 9)->is_static;
  }
  EXPECT_FALSE(static_at_0_5);
  EXPECT_TRUE(static_at_1_6);
  EXPECT_NEAR(Find(f, 9)->pose.theta, 1.2, 1e-9);  // never moved: tracker's yaw
}

// The pace is the person's own walking speed: unknown (0) while the velocity fit still
// averages the standing before the start in, then the speed they walked at, and kept when they
// slow down and stop (the planner must not learn our own "wait" proposal as their pace).
TEST(TrackFilter, PaceIsKnownAfterAWindowOfWalkingAndKeptWhenSlowingDown) {
  TrackFilter f(TrackFilterOptions{});  // 0.5 s window, 10 Hz output
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  double x = 0.0;
  double pace_at_0_3 = -1.0, speed_at_0_3 = -1.0, pace_at_0_8 = -1.0;
  double pace_slow = -1.0, speed_slow = -1.0, pace_stopped = -1.0;
  bool static_stopped = false;
  // Standing 1 s, walking at 1.0 m/s from t = 1 s to 4 s, at 0.2 m/s to 6 s, standing to 8 s.
  for (int i = 0; i <= 800; ++i) {
    const double t = 0.01 * i;
    if (i > 0) x += 0.01 * (t <= 1.0 ? 0.0 : t <= 4.0 ? 1.0 : t <= 6.0 ? 0.2 : 0.0);
    f.Update(Msg(t, {Human(4, x + noise(rng), noise(rng))}), std::nullopt);
    if (!f.output_updated()) continue;
    const FilteredTrack* h = Find(f, 4);
    ASSERT_NE(h, nullptr);
    if (std::abs(t - 1.3) < 1e-9) {
      pace_at_0_3 = h->pace_mps;  // 0.3 s after the start
      speed_at_0_3 = h->speed_mps;
    }
    if (std::abs(t - 1.8) < 1e-9) pace_at_0_8 = h->pace_mps;
    if (std::abs(t - 5.9) < 1e-9) {
      pace_slow = h->pace_mps;
      speed_slow = h->speed_mps;
    }
    if (std::abs(t - 8.0) < 1e-9) {
      pace_stopped = h->pace_mps;
      static_stopped = h->is_static;
    }
    EXPECT_LE(h->pace_mps, 1.05) << "t " << t;
  }
  EXPECT_GT(speed_at_0_3, 0.1);  // walking, but the fit still averages the standing in
  EXPECT_LT(speed_at_0_3, 0.8);
  EXPECT_EQ(pace_at_0_3, 0.0);  // not known yet
  EXPECT_NEAR(pace_at_0_8, 1.0, 0.05);
  EXPECT_NEAR(speed_slow, 0.2, 0.05);
  EXPECT_NEAR(pace_slow, 1.0, 0.05);
  EXPECT_TRUE(static_stopped);
  EXPECT_NEAR(pace_stopped, 1.0, 0.05);

  // Lost and seen again: a new person, whose pace is not known.
  f.Expire(Time::FromSeconds(9.5));
  f.Update(Msg(10.0, {Human(4, x, 0.0)}), std::nullopt);
  ASSERT_NE(Find(f, 4), nullptr);
  EXPECT_EQ(Find(f, 4)->pace_mps, 0.0);
}

TEST(TrackFilter, NonFiniteHumansAreDroppedAndCounted) {
  TrackFilter f(TrackFilterOptions{});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  HumanTrack bad_x = Human(1, nan, 0.0);
  HumanTrack bad_yaw = Human(2, 1.0, 0.0, inf);
  HumanTrack bad_vel = Human(3, 2.0, 0.0);
  bad_vel.velocity.vx = nan;
  HumanTrack bad_radius = Human(4, 3.0, 0.0);
  bad_radius.radius_m = -inf;
  EXPECT_EQ(
      f.Update(Msg(1.0, {bad_x, bad_yaw, bad_vel, bad_radius, Human(5, 4.0, 0.0)}), std::nullopt),
      CycleStatus::kOk);
  EXPECT_EQ(f.counters().non_finite, 4u);
  ASSERT_EQ(f.tracks().size(), 1u);
  EXPECT_EQ(f.tracks()[0].id, 5u);
}

TEST(TrackFilter, OutOfOrderAndDuplicateStampsAreRejected) {
  TrackFilter f(TrackFilterOptions{});
  EXPECT_EQ(f.Update(Msg(2.0, {Human(1, 0, 0)}), std::nullopt), CycleStatus::kOk);
  EXPECT_EQ(f.Update(Msg(2.0, {Human(1, 0.01, 0)}), std::nullopt), CycleStatus::kInvalidInput);
  EXPECT_EQ(f.Update(Msg(1.9, {Human(1, 0.02, 0)}), std::nullopt), CycleStatus::kInvalidInput);
  EXPECT_EQ(f.counters().duplicate_stamp, 1u);
  EXPECT_EQ(f.counters().out_of_order, 1u);
  EXPECT_EQ(f.counters().samples_accepted, 1u);
  EXPECT_EQ(f.Update(Msg(2.01, {Human(1, 0.01, 0)}), std::nullopt), CycleStatus::kOk);
  EXPECT_EQ(f.counters().samples_accepted, 2u);
}

// A message older than the previous one by more than lost_timeout_s (1 s) means the stamp
// clock stepped back: the old tracks are reported lost and the filter restarts from it,
// rather than dropping every message until the clock has caught up.
TEST(TrackFilter, StampStepBackBeyondTheLostTimeoutRestarts) {
  TrackFilter f(TrackFilterOptions{});
  for (int k = 0; k < 5; ++k) f.Update(Msg(100.0 + 0.1 * k, {Human(1, 0.1 * k, 0)}), std::nullopt);
  ASSERT_EQ(f.tracks().size(), 1u);
  const uint64_t old_uid = f.tracks()[0].uid;
  // 0.9 s back: within the lost timeout, only out of order.
  EXPECT_EQ(f.Update(Msg(99.5, {Human(1, 5, 5)}), std::nullopt), CycleStatus::kInvalidInput);
  EXPECT_EQ(f.counters().stamp_resets, 0u);
  // 10 s back: a restart; the person is a new track (new uid) at the new position.
  EXPECT_EQ(f.Update(Msg(90.4, {Human(1, 3, 0)}), std::nullopt), CycleStatus::kOk);
  EXPECT_EQ(f.counters().stamp_resets, 1u);
  EXPECT_EQ(f.counters().tracks_lost, 1u);
  EXPECT_EQ(f.Update(Msg(90.5, {Human(1, 3.1, 0)}), std::nullopt), CycleStatus::kOk);
  bool found_new = false;
  for (const auto& t : f.tracks()) {
    if (t.state != TrackState::kLost) {
      EXPECT_NE(t.uid, old_uid);
      EXPECT_NEAR(t.pose.x, 3.1, 0.15);
      found_new = true;
    }
  }
  EXPECT_TRUE(found_new);
  EXPECT_EQ(f.counters().out_of_order, 1u);
}

TEST(TrackFilter, DuplicateIdInOneMessageKeepsFirst) {
  TrackFilter f(TrackFilterOptions{});
  f.Update(Msg(1.0, {Human(1, 0, 0), Human(1, 5, 5)}), std::nullopt);
  EXPECT_EQ(f.counters().duplicate_id, 1u);
  ASSERT_EQ(f.tracks().size(), 1u);
  EXPECT_DOUBLE_EQ(f.tracks()[0].pose.x, 0.0);
}

TEST(TrackFilter, HumanInsideRobotIsDropped) {
  TrackFilter f(TrackFilterOptions{});  // robot radius 0.35 m
  const Pose2D robot{1.0, 1.0, 0.0};
  f.Update(Msg(1.0, {Human(1, 1.2, 1.1), Human(2, 1.5, 1.0)}), robot);
  EXPECT_EQ(f.counters().inside_robot, 1u);
  ASSERT_EQ(f.tracks().size(), 1u);
  EXPECT_EQ(f.tracks()[0].id, 2u);
}

TEST(TrackFilter, ImpossibleJumpsAreDroppedThenTrackRestarts) {
  TrackFilterOptions o;  // 3 m/s + 0.15 m, reset after 5 jumps
  TrackFilter f(o);
  f.Update(Msg(1.00, {Human(1, 0.0, 0.0)}), std::nullopt);
  const uint64_t uid = f.tracks()[0].uid;
  f.Update(Msg(1.01, {Human(1, 0.01, 0.0)}), std::nullopt);  // 1 m/s: fine
  f.Update(Msg(1.02, {Human(1, 2.0, 0.0)}), std::nullopt);   // 2 m in 10 ms: a jump
  EXPECT_EQ(f.counters().impossible_jump, 1u);
  f.Update(Msg(1.03, {Human(1, 0.03, 0.0)}), std::nullopt);  // back on track
  EXPECT_EQ(f.counters().samples_accepted, 3u);
  // The tracker now keeps putting id 1 somewhere else: after 5 jumps it is a new person.
  for (int i = 0; i < 5; ++i) {
    f.Update(Msg(1.04 + 0.01 * i, {Human(1, 4.0 + 0.01 * i, 0.0)}), std::nullopt);
  }
  EXPECT_EQ(f.counters().impossible_jump, 6u);
  EXPECT_EQ(f.counters().jump_resets, 1u);
  f.Update(Msg(1.2, {Human(1, 4.06, 0.0)}), std::nullopt);
  ASSERT_TRUE(f.output_updated());
  const FilteredTrack* tr = Find(f, 1);
  ASSERT_NE(tr, nullptr);
  EXPECT_NE(tr->uid, uid);
  EXPECT_GT(tr->pose.x, 3.9);
}

TEST(TrackFilter, MoreThanMaxHumansKeepsNearestToRobot) {
  TrackFilterOptions o;
  o.max_humans = 3;
  TrackFilter f(o);
  const Pose2D robot{0.0, 0.0, 0.0};
  std::vector<HumanTrack> hs;
  for (uint64_t i = 0; i < 6; ++i) hs.push_back(Human(i, 6.0 - static_cast<double>(i), 0.0));
  f.Update(Msg(1.0, hs), robot);  // distances 6, 5, 4, 3, 2, 1
  EXPECT_EQ(f.counters().over_capacity, 3u);
  ASSERT_EQ(f.tracks().size(), 3u);
  for (const auto& t : f.tracks()) EXPECT_GE(t.id, 3u);
}

// Two trackers (or one cycling through subsets) can each stay under the cap and together exceed
// it: the cap is on live tracks, and the nearest to the robot are the ones kept.
TEST(TrackFilter, CapAppliesToLiveTracksAcrossMessagesNearestKept) {
  TrackFilterOptions o;
  o.max_humans = 3;
  TrackFilter f(o);
  const Pose2D robot{0.0, 0.0, 0.0};
  // Tracker A: ids 1..3 at 6, 5, 4 m; tracker B: ids 11..13 at 3, 2, 1 m.
  auto a = [](double t) {
    return Msg(t, {Human(1, 6.0, 0.0), Human(2, 5.0, 0.0), Human(3, 4.0, 0.0)});
  };
  auto b = [](double t) {
    return Msg(t, {Human(11, 3.0, 0.0), Human(12, 2.0, 0.0), Human(13, 1.0, 0.0)});
  };
  for (int k = 0; k < 10; ++k) {
    const double t = 1.0 + 0.1 * k;
    ASSERT_EQ(f.Update(a(t), robot), CycleStatus::kOk);
    ASSERT_EQ(f.Update(b(t + 0.05), robot), CycleStatus::kOk);
  }
  size_t live = 0;
  for (const auto& t : f.tracks()) {
    if (t.state == TrackState::kLost) continue;
    ++live;
    EXPECT_GE(t.id, 11u) << "a farther person kept over a nearer one";
  }
  EXPECT_EQ(live, 3u);
  // The far ones were tracked once, then displaced: 3 lost, and not re-admitted every message
  // (each later message of tracker A is over the cap by 3).
  EXPECT_EQ(f.counters().tracks_created, 6u);
  EXPECT_EQ(f.counters().tracks_lost, 3u);
  EXPECT_EQ(f.counters().over_capacity, 3u * 10u);
  // A nearer newcomer displaces the farthest live track.
  f.Update(Msg(2.0, {Human(11, 3.0, 0.0), Human(12, 2.0, 0.0), Human(13, 1.0, 0.0),
                     Human(21, 0.5, 0.5)}),
           robot);
  f.Update(Msg(2.05, {Human(11, 3.0, 0.0), Human(12, 2.0, 0.0), Human(13, 1.0, 0.0),
                      Human(21, 0.5, 0.5)}),
           robot);
  std::vector<uint64_t> ids;
  for (const auto& t : f.tracks()) {
    if (t.state != TrackState::kLost) ids.push_back(t.id);
  }
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<uint64_t>{12, 13, 21}));
}

// Without a robot pose there is no "nearest": the people already tracked are kept and
// newcomers beyond the cap wait for a free place.
TEST(TrackFilter, CapWithoutRobotPoseKeepsTheTrackedPeople) {
  TrackFilterOptions o;
  o.max_humans = 2;
  TrackFilter f(o);
  f.Update(Msg(1.0, {Human(1, 6.0, 0.0), Human(2, 5.0, 0.0)}), std::nullopt);
  f.Update(Msg(1.05, {Human(3, 1.0, 0.0)}), std::nullopt);
  f.Update(Msg(1.1, {Human(1, 6.0, 0.0), Human(2, 5.0, 0.0)}), std::nullopt);
  std::vector<uint64_t> ids;
  for (const auto& t : f.tracks()) ids.push_back(t.id);
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<uint64_t>{1, 2}));
  EXPECT_EQ(f.counters().over_capacity, 1u);
  EXPECT_EQ(f.counters().tracks_created, 2u);
}

TEST(TrackFilter, RadiusOutOfRangeIsClamped) {
  TrackFilter f(TrackFilterOptions{});  // [0.1, 1.0]
  HumanTrack h = Human(1, 0, 0);
  h.radius_m = 3.0;
  f.Update(Msg(1.0, {h}), std::nullopt);
  EXPECT_EQ(f.counters().radius_clamped, 1u);
  EXPECT_DOUBLE_EQ(f.tracks()[0].radius_m, 1.0);
}

TEST(TrackFilter, GarbageStreamNeverCrashesAndStaysFinite) {
  TrackFilterOptions o;
  o.max_humans = 4;
  TrackFilter f(o);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  std::uniform_int_distribution<int> id(0, 9);
  const double specials[] = {std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity(), 0.0, 1e300, -1e-300};
  for (int i = 0; i < 2000; ++i) {
    std::vector<HumanTrack> hs;
    for (int k = 0; k < 8; ++k) {
      HumanTrack h = Human(static_cast<uint64_t>(id(rng)), u(rng), u(rng), u(rng));
      if (k % 3 == 0) h.pose.x = specials[(i + k) % 5];
      if (k % 4 == 0) h.radius_m = specials[(i + k + 1) % 5];
      hs.push_back(h);
    }
    const double t = 1.0 + 0.01 * i - ((i % 7 == 0) ? 0.05 : 0.0);
    f.Update(Msg(t, hs), Pose2D{u(rng), u(rng), 0.0});
    for (const auto& tr : f.tracks()) {
      ASSERT_TRUE(IsFinite(tr.pose));
      ASSERT_TRUE(IsFinite(tr.velocity_mps));
      ASSERT_TRUE(std::isfinite(tr.turn_rate_radps));
    }
  }
  EXPECT_GT(f.counters().non_finite, 0u);
  EXPECT_GT(f.counters().out_of_order, 0u);
}

}  // namespace
}  // namespace coopnav::perception
