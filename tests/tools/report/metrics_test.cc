// The run metrics against values computed by hand on synthetic runs.
#include "tools/report/metrics.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "tools/report/run_builder.h"

namespace coopnav::report {
namespace {

using testing::AddHuman;
using testing::RobotCommand;
using testing::RobotRun;

constexpr double kInf = std::numeric_limits<double>::infinity();

HumanInfo Human(uint64_t id, double radius_m = 0.3) {
  HumanInfo h;
  h.track_id = id;
  h.radius_m = radius_m;
  h.model = "path_follower";
  return h;
}

// 1 m/s along +x from the origin for 5 s (51 samples, dt 0.1), then 1 s standing at the goal.
RunLog StraightRun() {
  RunLog log = RobotRun(61, 0.1, {0.0, 0.0, 0.0}, [](double t) {
    return RobotCommand{t < 5.0 - 1e-9 ? 1.0 : 0.0, 0.0};
  });
  log.robot_goal_in_map = {5.0, 0.0, 0.0};
  return log;
}

TEST(MetricsTest, StraightRunHasItsLengthRatioOneAndItsTime) {
  const Metrics m = ComputeMetrics(StraightRun());
  EXPECT_TRUE(m.success);
  EXPECT_FALSE(m.collision);
  EXPECT_FALSE(m.timeout);
  EXPECT_NEAR(m.time_to_goal_s, 5.0, 1e-9);
  EXPECT_NEAR(m.path_length_m, 5.0, 1e-9);
  EXPECT_NEAR(m.path_length_ratio, 1.0, 1e-9);
  EXPECT_NEAR(m.max_speed_mps, 1.0, 1e-12);
  // Samples 0..49 at 1 m/s and the arrival sample (t = 5) already at 0: the standing second
  // after the arrival is not counted, neither in the mean speed nor as stalled time.
  EXPECT_NEAR(m.mean_speed_mps, 50.0 / 51.0, 1e-12);
  EXPECT_NEAR(m.stalled_s, 0.0, 1e-12);
  EXPECT_NEAR(m.backward_distance_m, 0.0, 1e-12);
  EXPECT_NEAR(m.heading_change_rad, 0.0, 1e-12);
  // No humans: undefined distance, no collision course.
  EXPECT_TRUE(std::isnan(m.min_distance_m));
  EXPECT_EQ(m.min_ttc_s, kInf);
  EXPECT_EQ(m.intimate_pct + m.personal_pct + m.social_pct, 0.0);
  EXPECT_TRUE(std::isnan(m.human_delay_s));
  EXPECT_EQ(m.scenario, "synthetic");
  EXPECT_EQ(m.seed, 7u);
}

TEST(MetricsTest, GoalToleranceEndsTheRunAtTheFirstSampleWithinIt) {
  RunLog log = StraightRun();
  log.goal_tolerance_m = 0.25;  // x = 4.8 is the first sample within it
  const Metrics m = ComputeMetrics(log);
  EXPECT_TRUE(m.success);
  EXPECT_NEAR(m.time_to_goal_s, 4.8, 1e-9);
  EXPECT_NEAR(m.path_length_m, 4.8, 1e-9);
  EXPECT_NEAR(m.path_length_ratio, 0.96, 1e-9);
}

TEST(MetricsTest, ArrivalAfterTheTimeLimitIsATimeoutOverTheWholeLog) {
  RunLog log = StraightRun();
  log.time_limit_s = 3.0;
  const Metrics m = ComputeMetrics(log);
  EXPECT_FALSE(m.success);
  EXPECT_TRUE(m.timeout);
  EXPECT_FALSE(m.collision);
  EXPECT_NEAR(m.time_to_goal_s, 6.0, 1e-9);  // the run time
  EXPECT_NEAR(m.path_length_m, 5.0, 1e-9);
  EXPECT_NEAR(m.stalled_s, 1.0, 1e-9);  // now the standing second counts
}

// Robot along y = 0 at +1 m/s from x = -5, a human along y = 1.5 at -1 m/s from x = 5: centres
// 1.5 m apart when they pass at t = 5, surface distance 1.5 - 0.25 - 0.3 = 0.95 m.
RunLog PassingRun() {
  RunLog log = RobotRun(101, 0.1, {-5.0, 0.0, 0.0}, [](double) { return RobotCommand{1.0, 0.0}; });
  log.robot_goal_in_map = {5.0, 0.0, 0.0};
  AddHuman(&log, Human(1), [](double t) { return Vec2{5.0 - t, 1.5}; });
  return log;
}

TEST(MetricsTest, PassingHumanGivesMinimumDistanceAndProxemicShares) {
  const Metrics m = ComputeMetrics(PassingRun());
  EXPECT_TRUE(m.success);
  EXPECT_FALSE(m.collision);
  EXPECT_NEAR(m.min_distance_m, 0.95, 1e-6);
  // Surface distance d(u) = sqrt((2u)^2 + 1.5^2) - 0.55 with u = t - 5 on a 0.1 s grid:
  // personal (d < 1.2) for |u| < 0.4507 -> u = -0.4..0.4, 9 samples; social (d < 3.6) for
  // |u| < 1.9347 -> 39 samples, 30 of them not personal; 101 samples in all.
  EXPECT_NEAR(m.intimate_pct, 0.0, 1e-12);
  EXPECT_NEAR(m.personal_pct, 100.0 * 9.0 / 101.0, 1e-9);
  EXPECT_NEAR(m.social_pct, 100.0 * 30.0 / 101.0, 1e-9);
  // 1.5 m apart at the crossing > 0.55 m radius sum: never on a collision course.
  EXPECT_EQ(m.min_ttc_s, kInf);
}

TEST(MetricsTest, IntimateShareCountsSamplesCloserThan045) {
  RunLog log = PassingRun();
  // Lane at 0.9 m: d(u) = sqrt(4u^2 + 0.81) - 0.55 < 0.45 for |u| < 0.218 -> u = -0.2..0.2.
  log.humans.clear();
  for (Sample& s : log.samples) s.humans.clear();
  AddHuman(&log, Human(1), [](double t) { return Vec2{5.0 - t, 0.9}; });
  const Metrics m = ComputeMetrics(log);
  EXPECT_NEAR(m.intimate_pct, 100.0 * 5.0 / 101.0, 1e-9);
  EXPECT_NEAR(m.min_distance_m, 0.35, 1e-6);
}

// Coarse samples (1 s): robot x = -5 + t on y = 0, human x = 5.5 - t on y = 0.4. At t = 5 the
// centres are (0.5, 0.4) apart (0.64 m > 0.55 m), at t = 6 (1.5, 0.4); in between, at t = 5.25,
// they are 0.4 m apart: a collision only the continuous check sees.
RunLog CollisionBetweenSamplesRun() {
  RunLog log = RobotRun(11, 1.0, {-5.0, 0.0, 0.0}, [](double) { return RobotCommand{1.0, 0.0}; });
  log.robot_goal_in_map = {5.0, 0.0, 0.0};
  AddHuman(&log, Human(1), [](double t) { return Vec2{5.5 - t, 0.4}; });
  return log;
}

TEST(MetricsTest, CollisionBetweenSamplesIsDetected) {
  const RunLog log = CollisionBetweenSamplesRun();
  for (const Sample& s : log.samples) {
    ASSERT_GT(ClosestSurfaceDistance(log, s), 0.05) << "t = " << s.time_s;
  }
  const Metrics m = ComputeMetrics(log);
  EXPECT_TRUE(m.collision);
  EXPECT_FALSE(m.success);  // it arrived, but through the human
  EXPECT_FALSE(m.timeout);
  EXPECT_EQ(m.min_distance_m, 0.0);
  // At t = 5: C = (0.5, 0.4), V = (2, 0): C.V = 1, f = 1 - 4 (0.41 - 0.3025) = 0.57,
  // ttc = (1 - sqrt(0.57)) / 4, the smallest over the run (t = 4 gives (5 - sqrt(0.57)) / 4).
  EXPECT_NEAR(m.min_ttc_s, (1.0 - std::sqrt(0.57)) / 4.0, 1e-6);
}

TEST(MetricsTest, OutcomesAreExclusive) {
  // A collision that ends the log before the goal is a collision, not also a timeout.
  RunLog log = CollisionBetweenSamplesRun();
  log.samples.resize(7);  // up to t = 6, just after the contact
  const Metrics m = ComputeMetrics(log);
  EXPECT_TRUE(m.collision);
  EXPECT_FALSE(m.timeout);
  EXPECT_FALSE(m.success);
  EXPECT_NEAR(m.time_to_goal_s, 6.0, 1e-9);  // the run time
}

TEST(MetricsTest, LaneJustWideEnoughIsNoCollision) {
  RunLog log = CollisionBetweenSamplesRun();
  for (Sample& s : log.samples) s.humans[0].pose_in_map.y = 0.56;
  const Metrics m = ComputeMetrics(log);
  EXPECT_FALSE(m.collision);
  EXPECT_TRUE(m.success);
  EXPECT_NEAR(m.min_distance_m, 0.01, 1e-9);  // the continuous minimum, at t = 5.25
}

TEST(MetricsTest, MinDistanceAlongLinearMotion) {
  // Crossing paths: a from (0,0) to (2,0), b from (2,1) to (0,1): closest 1 m at s = 0.5.
  EXPECT_NEAR(MinDistanceAlongLinearMotion({0, 0}, {2, 0}, {2, 1}, {0, 1}), 1.0, 1e-12);
  // Diverging: the minimum is at the start.
  EXPECT_NEAR(MinDistanceAlongLinearMotion({0, 0}, {-1, 0}, {3, 0}, {4, 0}), 3.0, 1e-12);
  // Both still.
  EXPECT_NEAR(MinDistanceAlongLinearMotion({0, 0}, {0, 0}, {3, 4}, {3, 4}), 5.0, 1e-12);
}

TEST(MetricsTest, TimeToCollisionHeadOn) {
  // Centres 5 m apart closing at 2 m/s, radius sum 0.55: (5 - 0.55) / 2 = 2.225 s.
  EXPECT_NEAR(DiscTimeToCollision({0, 0}, {1, 0}, {5, 0}, {-1, 0}, 0.55), 2.225, 1e-12);
  // Overlapping discs: 0. Moving apart or parallel: none ahead.
  EXPECT_EQ(DiscTimeToCollision({0, 0}, {1, 0}, {0.5, 0}, {-1, 0}, 0.55), 0.0);
  EXPECT_EQ(DiscTimeToCollision({0, 0}, {-1, 0}, {5, 0}, {1, 0}, 0.55), kInf);
  EXPECT_EQ(DiscTimeToCollision({0, 0}, {1, 0}, {5, 0}, {1, 0}, 0.55), kInf);
  // Offset 1 m, radius sum 0.55: passes clear.
  EXPECT_EQ(DiscTimeToCollision({0, 0}, {1, 0}, {5, 1}, {-1, 0}, 0.55), kInf);
}

TEST(MetricsTest, TimeToCollisionFallsBackToSpeedAlongHeading) {
  // The same run as CollisionBetweenSamplesRun, but the log only carries scalar speeds: the
  // velocities along the headings give the same minimum.
  RunLog log = CollisionBetweenSamplesRun();
  for (Sample& s : log.samples) {
    s.robot.velocity_in_map = {};
    s.humans[0].velocity_in_map = {};
  }
  EXPECT_NEAR(ComputeMetrics(log).min_ttc_s, (1.0 - std::sqrt(0.57)) / 4.0, 1e-6);
}

TEST(MetricsTest, BackwardMotionDistance) {
  // 1 m forward at 0.5 m/s, 0.5 m backward at -0.25 m/s, 1.5 m forward to the goal at x = 2.
  RunLog log = RobotRun(71, 0.1, {0.0, 0.0, 0.0}, [](double t) {
    if (t < 2.0 - 1e-9) return RobotCommand{0.5, 0.0};
    if (t < 4.0 - 1e-9) return RobotCommand{-0.25, 0.0};
    return RobotCommand{0.5, 0.0};
  });
  log.robot_goal_in_map = {2.0, 0.0, 0.0};
  const Metrics m = ComputeMetrics(log);
  EXPECT_TRUE(m.success);
  EXPECT_NEAR(m.backward_distance_m, 0.5, 1e-9);
  EXPECT_NEAR(m.path_length_m, 3.0, 1e-9);
  EXPECT_NEAR(m.path_length_ratio, 1.5, 1e-9);
  EXPECT_NEAR(m.time_to_goal_s, 7.0, 1e-9);
}

TEST(MetricsTest, StalledTimeNeedsBothSpeedAndYawRateSmall) {
  RunLog log = RobotRun(56, 0.1, {0.0, 0.0, 0.0}, [](double t) {
    if (t < 1.0 - 1e-9) return RobotCommand{1.0, 0.0};       // driving
    if (t < 3.0 - 1e-9) return RobotCommand{0.0, 0.0};       // 2.0 s stalled
    if (t < 4.0 - 1e-9) return RobotCommand{0.005, -0.03};   // turning: not stalled
    if (t < 4.5 - 1e-9) return RobotCommand{-0.005, -0.01};  // |v|, |omega| small: stalled
    return RobotCommand{1.0, 0.0};
  });
  log.robot_goal_in_map = {100.0, 0.0, 0.0};  // never reached: all samples count
  const Metrics m = ComputeMetrics(log);
  EXPECT_NEAR(m.stalled_s, 2.5, 1e-9);
}

TEST(MetricsTest, JerkOfAConstantJerkProfileIsExact) {
  // v(t) = J t^2 / 2: speed differences / dt give J dt (2i + 1) / 2, their differences / dt
  // give J on every triple. One division less (HuNavSim) would give J dt; none (Arena) J dt^2.
  constexpr double kJerk = 0.6;
  RunLog log = RobotRun(21, 0.1, {0.0, 0.0, 0.0}, [](double t) {
    return RobotCommand{0.5 * kJerk * t * t, 0.0};
  });
  log.robot_goal_in_map = {100.0, 0.0, 0.0};
  EXPECT_NEAR(ComputeMetrics(log).jerk_mean, kJerk, 1e-9);
}

TEST(MetricsTest, JerkOfARampToCruiseIsOneStepOverTheTriples) {
  // Acceleration 1 m/s^2 for 1 s, then constant speed: one jump of the acceleration by 1 m/s^2,
  // |jerk| 1 / 0.1 = 10 m/s^3 on one triple of the 29 of 31 samples.
  RunLog log = RobotRun(31, 0.1, {0.0, 0.0, 0.0}, [](double t) {
    return RobotCommand{std::min(t, 1.0), 0.0};
  });
  log.robot_goal_in_map = {100.0, 0.0, 0.0};
  EXPECT_NEAR(ComputeMetrics(log).jerk_mean, 10.0 / 29.0, 1e-9);
}

TEST(MetricsTest, HeadingChangeWrapsAroundPi) {
  // Turning in place from 3.0 rad through pi by +0.1 rad per step (6 steps), then back by
  // -0.1 rad (2 steps): 0.8 rad in all, not the ~2 pi the raw differences across pi would add.
  RunLog log = RobotRun(9, 0.1, {0.0, 0.0, 3.0}, [](double t) {
    return RobotCommand{0.0, t < 0.6 - 1e-9 ? 1.0 : -1.0};
  });
  log.robot_goal_in_map = {100.0, 0.0, 0.0};
  ASSERT_LT(log.samples[4].robot.pose_in_map.theta, 0.0);  // the log really wraps
  EXPECT_NEAR(ComputeMetrics(log).heading_change_rad, 0.8, 1e-9);
}

TEST(MetricsTest, HumanDetourAndDelayAverageOverHumansWithANominalRun) {
  RunLog log = RobotRun(121, 0.1, {-20.0, 0.0, 0.0}, [](double) { return RobotCommand{1.0, 0.0}; });
  log.robot_goal_in_map = {-8.0, 0.0, 0.0};
  // A: waits 1 s, walks 3 m east then 2 m north (5 m; 4 m without the robot, in 4 s), reaches
  // its goal at t = 6 and then walks on (not counted): detour 1 m, delay 5 - 4 = 1 s.
  HumanInfo a = Human(1);
  a.nominal_path_length_m = 4.0;
  a.nominal_time_s = 4.0;
  a.reaches_goal = true;
  a.goal_reached_time_s = 6.0;
  a.start_time_s = 1.0;
  AddHuman(&log, a, [](double t) {
    if (t < 1.0) return Vec2{0.0, 10.0};
    if (t < 4.0) return Vec2{t - 1.0, 10.0};
    return Vec2{3.0, 10.0 + (t - 4.0)};
  });
  // B: 3 m in 3 s exactly as without the robot: 0 and 0.
  HumanInfo b = Human(2);
  b.nominal_path_length_m = 3.0;
  b.nominal_time_s = 3.0;
  b.reaches_goal = true;
  b.goal_reached_time_s = 3.0;
  AddHuman(&log, b, [](double t) { return Vec2{std::min(t, 3.0), 20.0}; });
  // C: a replayed pedestrian (no nominal run): left out of the mean.
  HumanInfo c = Human(3);
  c.model = "replay";
  AddHuman(&log, c, [](double t) { return Vec2{10.0 * t, 30.0}; });
  const Metrics m = ComputeMetrics(log);
  EXPECT_NEAR(m.human_detour_m, 0.5, 1e-6);
  EXPECT_NEAR(m.human_delay_s, 0.5, 1e-6);
}

TEST(MetricsTest, HumanThatNeverArrivesCountsItsWholeLoggedTime) {
  RunLog log = RobotRun(101, 0.1, {-20.0, 0.0, 0.0}, [](double) { return RobotCommand{1.0, 0.0}; });
  HumanInfo h = Human(1);
  h.nominal_path_length_m = 2.0;
  h.nominal_time_s = 2.0;
  h.reaches_goal = false;  // blocked: walked 1 m in the 10 s logged
  AddHuman(&log, h, [](double t) { return Vec2{0.1 * t, 10.0}; });
  const Metrics m = ComputeMetrics(log);
  EXPECT_NEAR(m.human_delay_s, 10.0 - 2.0, 1e-6);
  EXPECT_NEAR(m.human_detour_m, 1.0 - 2.0, 1e-6);
}

TEST(MetricsTest, InactiveHumansAreIgnored) {
  RunLog log = PassingRun();
  log.humans.clear();
  for (Sample& s : log.samples) s.humans.clear();
  // The same human, but only present for t >= 6 (after the crossing).
  AddHuman(
      &log, Human(1),
      [](double t) {
        return Vec2{5.0 - t, 1.5};
      },
      [](double t) { return t >= 6.0 - 1e-9; });
  const Metrics m = ComputeMetrics(log);
  // First active at t = 6: centres (2, 1.5) apart -> 2.5 - 0.55.
  EXPECT_NEAR(m.min_distance_m, 1.95, 1e-6);
  EXPECT_TRUE(std::isnan(ClosestSurfaceDistance(log, log.samples[10])));
}

TEST(MetricsDeathTest, MalformedLogAborts) {
  RunLog log = PassingRun();
  log.samples[3].humans.clear();
  EXPECT_DEATH(ComputeMetrics(log), "sample 3 has 0 humans");
  RunLog backwards = StraightRun();
  backwards.samples[5].time_s = 0.1;
  EXPECT_DEATH(ComputeMetrics(backwards), "goes back in time");
}

TEST(MetricsTest, PercentilesInterpolateBetweenOrderStatistics) {
  const std::vector<double> v = {4.0, 1.0, 3.0, 2.0, std::nan(""), kInf};
  EXPECT_DOUBLE_EQ(Percentile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Percentile(v, 50.0), 2.5);
  EXPECT_DOUBLE_EQ(Percentile(v, 90.0), 3.7);
  EXPECT_DOUBLE_EQ(Percentile(v, 100.0), 4.0);
  EXPECT_TRUE(std::isnan(Percentile(std::vector<double>{}, 50.0)));
  RunLog log = StraightRun();
  for (int i = 1; i <= 100; ++i) log.timing.plan_ms.push_back(101 - i);
  log.timing.cycles = 100;
  log.timing.overruns = 3;
  const Metrics m = ComputeMetrics(log);
  EXPECT_DOUBLE_EQ(m.plan_ms_p50, 50.5);
  EXPECT_NEAR(m.plan_ms_p99, 99.01, 1e-9);
  EXPECT_DOUBLE_EQ(m.plan_ms_max, 100.0);
  EXPECT_EQ(m.cycles, 100u);
  EXPECT_EQ(m.overruns, 3u);
}

// A minimal parser for a flat JSON object of strings, numbers, booleans and null: enough to
// check that metrics.json is well formed and holds what the metrics hold.
class FlatJson {
 public:
  explicit FlatJson(const std::string& text) : s_(text) {}

  // Returns false on any syntax error; values keep their JSON spelling (strings unquoted).
  bool Parse(std::map<std::string, std::string>* out) {
    Skip();
    if (!Eat('{')) return false;
    Skip();
    if (Eat('}')) return AtEnd();
    while (true) {
      std::string key;
      std::string value;
      Skip();
      if (!String(&key)) return false;
      Skip();
      if (!Eat(':')) return false;
      Skip();
      if (Peek() == '"') {
        if (!String(&value)) return false;
      } else if (!Literal(&value)) {
        return false;
      }
      if (!out->emplace(key, value).second) return false;  // duplicate key
      Skip();
      if (Eat(',')) continue;
      if (Eat('}')) return AtEnd();
      return false;
    }
  }

 private:
  char Peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  bool Eat(char c) {
    if (Peek() != c) return false;
    ++i_;
    return true;
  }
  void Skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool AtEnd() {
    Skip();
    return i_ == s_.size();
  }
  bool String(std::string* out) {
    if (!Eat('"')) return false;
    while (i_ < s_.size() && s_[i_] != '"') {
      if (s_[i_] == '\\') ++i_;
      if (i_ < s_.size()) out->push_back(s_[i_++]);
    }
    return Eat('"');
  }
  bool Literal(std::string* out) {
    for (const char* word : {"true", "false", "null"}) {
      if (s_.compare(i_, std::string(word).size(), word) == 0) {
        *out = word;
        i_ += std::string(word).size();
        return true;
      }
    }
    // A JSON number: -? digits (. digits)? ([eE] [+-]? digits)?
    const size_t start = i_;
    Eat('-');
    auto digits = [&] {
      const size_t d = i_;
      while (std::isdigit(static_cast<unsigned char>(Peek()))) ++i_;
      return i_ > d;
    };
    if (!digits()) return false;
    if (Eat('.') && !digits()) return false;
    if (Peek() == 'e' || Peek() == 'E') {
      ++i_;
      if (!Eat('+')) Eat('-');
      if (!digits()) return false;
    }
    *out = s_.substr(start, i_ - start);
    return true;
  }

  const std::string& s_;
  size_t i_ = 0;
};

TEST(MetricsTest, JsonHasEveryKeyAndParses) {
  Metrics m = ComputeMetrics(CollisionBetweenSamplesRun());
  m.scenario = "door \"wide\"";
  m.cycles = 1234;
  const std::string json = MetricsToJson(m);
  std::map<std::string, std::string> values;
  ASSERT_TRUE(FlatJson(json).Parse(&values)) << json;
  const std::set<std::string> expected = {"scenario",
                                          "planner",
                                          "seed",
                                          "success",
                                          "collision",
                                          "timeout",
                                          "time_to_goal_s",
                                          "path_length_m",
                                          "path_length_ratio",
                                          "min_distance_m",
                                          "intimate_pct",
                                          "personal_pct",
                                          "social_pct",
                                          "min_ttc_s",
                                          "backward_distance_m",
                                          "stalled_s",
                                          "max_speed_mps",
                                          "mean_speed_mps",
                                          "jerk_mean",
                                          "heading_change_rad",
                                          "human_detour_m",
                                          "human_delay_s",
                                          "plan_ms_p50",
                                          "plan_ms_p99",
                                          "plan_ms_max",
                                          "cycles",
                                          "overruns",
                                          "sample_dt_s"};
  std::set<std::string> keys;
  for (const auto& [key, value] : values) keys.insert(key);
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(values["scenario"], "door \"wide\"");
  EXPECT_EQ(values["planner"], "cooperative");
  EXPECT_EQ(values["seed"], "7");
  EXPECT_EQ(values["success"], "false");
  EXPECT_EQ(values["collision"], "true");
  EXPECT_EQ(values["timeout"], "false");
  EXPECT_EQ(values["cycles"], "1234");
  EXPECT_NEAR(std::stod(values["path_length_m"]), m.path_length_m, 1e-9);
  EXPECT_NEAR(std::stod(values["min_ttc_s"]), m.min_ttc_s, 1e-9);
  EXPECT_NEAR(std::stod(values["sample_dt_s"]), 1.0, 1e-12);
  // Undefined values (no plan timings, no nominal human runs) are null, never nan or inf.
  EXPECT_EQ(values["plan_ms_p50"], "null");
  EXPECT_EQ(values["human_delay_s"], "null");
  const Metrics none = ComputeMetrics(StraightRun());
  std::map<std::string, std::string> none_values;
  ASSERT_TRUE(FlatJson(MetricsToJson(none)).Parse(&none_values));
  EXPECT_EQ(none_values["min_ttc_s"], "null");
  EXPECT_EQ(none_values["min_distance_m"], "null");
}

TEST(MetricsTest, TableListsTheMetricsWithUnits) {
  const std::string table = FormatMetricsTable(ComputeMetrics(PassingRun()));
  EXPECT_NE(table.find("synthetic / cooperative / seed 7"), std::string::npos) << table;
  EXPECT_NE(table.find("success"), std::string::npos);
  EXPECT_NE(table.find("0.950 m"), std::string::npos) << table;   // min distance
  EXPECT_NE(table.find("10.000 s"), std::string::npos) << table;  // time to goal
}

}  // namespace
}  // namespace coopnav::report
