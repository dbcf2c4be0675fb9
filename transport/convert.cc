#include "transport/convert.h"

namespace coopnav::transport {
namespace {

constexpr int64_t kNsPerSec = 1'000'000'000;

// Floor division so that negative times keep nanosec in [0, 1e9) as ROS 2 requires.
void SplitNs(int64_t ns, int32_t* sec, uint32_t* nanosec) {
  int64_t s = ns / kNsPerSec;
  int64_t rem = ns % kNsPerSec;
  if (rem < 0) {
    rem += kNsPerSec;
    --s;
  }
  *sec = static_cast<int32_t>(s);
  *nanosec = static_cast<uint32_t>(rem);
}

// Resizes a vector without giving back capacity, so a reused sample buffer stops allocating.
template <typename T, typename U, typename F>
void ConvertSequence(const std::vector<T>& in, std::vector<U>* out, F&& convert) {
  out->resize(in.size());
  for (size_t i = 0; i < in.size(); ++i) convert(in[i], &(*out)[i]);
}

}  // namespace

void ToIdl(Time t, builtin_interfaces::msg::Time* out) {
  int32_t sec = 0;
  uint32_t nanosec = 0;
  SplitNs(t.ns, &sec, &nanosec);
  out->sec(sec);
  out->nanosec(nanosec);
}

Time FromIdl(const builtin_interfaces::msg::Time& in) {
  return Time{static_cast<int64_t>(in.sec()) * kNsPerSec + static_cast<int64_t>(in.nanosec())};
}

void ToIdl(Duration d, builtin_interfaces::msg::Duration* out) {
  int32_t sec = 0;
  uint32_t nanosec = 0;
  SplitNs(d.ns, &sec, &nanosec);
  out->sec(sec);
  out->nanosec(nanosec);
}

Duration FromIdl(const builtin_interfaces::msg::Duration& in) {
  return Duration{static_cast<int64_t>(in.sec()) * kNsPerSec + static_cast<int64_t>(in.nanosec())};
}

void ToIdl(const Header& in, std_msgs::msg::Header* out) {
  ToIdl(in.stamp, &out->stamp());
  out->frame_id(in.frame_id);
}

void FromIdl(const std_msgs::msg::Header& in, Header* out) {
  out->stamp = FromIdl(in.stamp());
  out->frame_id = in.frame_id();
}

void ToIdl(const Pose2D& in, geometry_msgs::msg::Pose* out) {
  out->position().x(in.x);
  out->position().y(in.y);
  out->position().z(0.0);
  const Quaternion q = QuaternionFromYaw(in.theta);
  out->orientation().x(q.x);
  out->orientation().y(q.y);
  out->orientation().z(q.z);
  out->orientation().w(q.w);
}

void FromIdl(const geometry_msgs::msg::Pose& in, Pose2D* out) {
  out->x = in.position().x();
  out->y = in.position().y();
  const auto& q = in.orientation();
  out->theta = YawFromQuaternion(q.x(), q.y(), q.z(), q.w());
}

void ToIdl(const Twist2D& in, geometry_msgs::msg::Twist* out) {
  out->linear().x(in.vx);
  out->linear().y(in.vy);
  out->linear().z(0.0);
  out->angular().x(0.0);
  out->angular().y(0.0);
  out->angular().z(in.omega);
}

void FromIdl(const geometry_msgs::msg::Twist& in, Twist2D* out) {
  out->vx = in.linear().x();
  out->vy = in.linear().y();
  out->omega = in.angular().z();
}

void ToIdl(const TrackedHumansMsg& in, coopnav_msgs::msg::TrackedHumans* out) {
  ToIdl(in.header, &out->header());
  ConvertSequence(in.humans, &out->humans(),
                  [](const HumanTrack& h, coopnav_msgs::msg::TrackedHuman* o) {
                    o->id(h.id);
                    ToIdl(h.pose, &o->pose());
                    ToIdl(h.velocity, &o->velocity());
                    o->radius(h.radius_m);
                    o->confidence(h.confidence);
                    o->covariance(h.covariance);
                  });
}

void FromIdl(const coopnav_msgs::msg::TrackedHumans& in, TrackedHumansMsg* out) {
  FromIdl(in.header(), &out->header);
  ConvertSequence(in.humans(), &out->humans,
                  [](const coopnav_msgs::msg::TrackedHuman& h, HumanTrack* o) {
                    o->id = h.id();
                    FromIdl(h.pose(), &o->pose);
                    FromIdl(h.velocity(), &o->velocity);
                    o->radius_m = h.radius();
                    o->confidence = h.confidence();
                    o->covariance = h.covariance();
                  });
}

void ToIdl(const LaserScanMsg& in, sensor_msgs::msg::LaserScan* out) {
  ToIdl(in.header, &out->header());
  out->angle_min(in.angle_min_rad);
  out->angle_max(in.angle_max_rad);
  out->angle_increment(in.angle_increment_rad);
  out->time_increment(in.time_increment_s);
  out->scan_time(in.scan_time_s);
  out->range_min(in.range_min_m);
  out->range_max(in.range_max_m);
  out->ranges().assign(in.ranges_m.begin(), in.ranges_m.end());
  out->intensities().assign(in.intensities.begin(), in.intensities.end());
}

void FromIdl(const sensor_msgs::msg::LaserScan& in, LaserScanMsg* out) {
  FromIdl(in.header(), &out->header);
  out->angle_min_rad = in.angle_min();
  out->angle_max_rad = in.angle_max();
  out->angle_increment_rad = in.angle_increment();
  out->time_increment_s = in.time_increment();
  out->scan_time_s = in.scan_time();
  out->range_min_m = in.range_min();
  out->range_max_m = in.range_max();
  out->ranges_m.assign(in.ranges().begin(), in.ranges().end());
  out->intensities.assign(in.intensities().begin(), in.intensities().end());
}

void ToIdl(const OdometryMsg& in, nav_msgs::msg::Odometry* out) {
  ToIdl(in.header, &out->header());
  out->child_frame_id(in.child_frame_id);
  ToIdl(in.pose, &out->pose().pose());
  out->pose().covariance(in.pose_covariance);
  ToIdl(in.twist, &out->twist().twist());
  out->twist().covariance(in.twist_covariance);
}

void FromIdl(const nav_msgs::msg::Odometry& in, OdometryMsg* out) {
  FromIdl(in.header(), &out->header);
  out->child_frame_id = in.child_frame_id();
  FromIdl(in.pose().pose(), &out->pose);
  out->pose_covariance = in.pose().covariance();
  FromIdl(in.twist().twist(), &out->twist);
  out->twist_covariance = in.twist().covariance();
}

void ToIdl(const PoseStampedMsg& in, geometry_msgs::msg::PoseStamped* out) {
  ToIdl(in.header, &out->header());
  ToIdl(in.pose, &out->pose());
}

void FromIdl(const geometry_msgs::msg::PoseStamped& in, PoseStampedMsg* out) {
  FromIdl(in.header(), &out->header);
  FromIdl(in.pose(), &out->pose);
}

void ToIdl(const PathMsg& in, nav_msgs::msg::Path* out) {
  ToIdl(in.header, &out->header());
  ConvertSequence(in.poses, &out->poses(),
                  [](const PoseStampedMsg& p, geometry_msgs::msg::PoseStamped* o) { ToIdl(p, o); });
}

void FromIdl(const nav_msgs::msg::Path& in, PathMsg* out) {
  FromIdl(in.header(), &out->header);
  ConvertSequence(in.poses(), &out->poses,
                  [](const geometry_msgs::msg::PoseStamped& p, PoseStampedMsg* o) {
                    FromIdl(p, o);
                  });
}

void ToIdl(const TwistMsg& in, geometry_msgs::msg::Twist* out) { ToIdl(in.twist, out); }
void FromIdl(const geometry_msgs::msg::Twist& in, TwistMsg* out) { FromIdl(in, &out->twist); }

void ToIdl(const TwistStampedMsg& in, geometry_msgs::msg::TwistStamped* out) {
  ToIdl(in.header, &out->header());
  ToIdl(in.twist, &out->twist());
}

void FromIdl(const geometry_msgs::msg::TwistStamped& in, TwistStampedMsg* out) {
  FromIdl(in.header(), &out->header);
  FromIdl(in.twist(), &out->twist);
}

void ToIdl(const OccupancyGridMsg& in, nav_msgs::msg::OccupancyGrid* out) {
  ToIdl(in.header, &out->header());
  ToIdl(in.map_load_time, &out->info().map_load_time());
  out->info().resolution(in.resolution_m);
  out->info().width(in.width);
  out->info().height(in.height);
  ToIdl(in.origin, &out->info().origin());
  out->data().assign(in.data.begin(), in.data.end());
}

void FromIdl(const nav_msgs::msg::OccupancyGrid& in, OccupancyGridMsg* out) {
  FromIdl(in.header(), &out->header);
  out->map_load_time = FromIdl(in.info().map_load_time());
  out->resolution_m = in.info().resolution();
  out->width = in.info().width();
  out->height = in.info().height();
  FromIdl(in.info().origin(), &out->origin);
  out->data.assign(in.data().begin(), in.data().end());
}

namespace {

void ToIdlPoint(const TrajectoryPointMsg& p, coopnav_msgs::msg::TrajectoryPoint* o) {
  o->pose().x(p.pose.x);
  o->pose().y(p.pose.y);
  o->pose().theta(p.pose.theta);
  ToIdl(p.velocity, &o->velocity());
  ToIdl(p.time_from_start, &o->time_from_start());
}

void FromIdlPoint(const coopnav_msgs::msg::TrajectoryPoint& p, TrajectoryPointMsg* o) {
  o->pose = {p.pose().x(), p.pose().y(), p.pose().theta()};
  FromIdl(p.velocity(), &o->velocity);
  o->time_from_start = FromIdl(p.time_from_start());
}

}  // namespace

void ToIdl(const CooperativePlanMsg& in, coopnav_msgs::msg::CooperativePlan* out) {
  ToIdl(in.header, &out->header());
  ConvertSequence(in.robot, &out->robot(), ToIdlPoint);
  ConvertSequence(in.humans, &out->humans(),
                  [](const HumanTrajectoryMsg& h, coopnav_msgs::msg::HumanTrajectory* o) {
                    o->human_id(h.human_id);
                    ConvertSequence(h.points, &o->points(), ToIdlPoint);
                  });
  ConvertSequence(in.costs, &out->costs(), [](const TermCostMsg& c, coopnav_msgs::msg::TermCost* o) {
    o->name(c.name);
    o->cost(c.cost);
  });
}

void FromIdl(const coopnav_msgs::msg::CooperativePlan& in, CooperativePlanMsg* out) {
  FromIdl(in.header(), &out->header);
  ConvertSequence(in.robot(), &out->robot, FromIdlPoint);
  ConvertSequence(in.humans(), &out->humans,
                  [](const coopnav_msgs::msg::HumanTrajectory& h, HumanTrajectoryMsg* o) {
                    o->human_id = h.human_id();
                    ConvertSequence(h.points(), &o->points, FromIdlPoint);
                  });
  ConvertSequence(in.costs(), &out->costs, [](const coopnav_msgs::msg::TermCost& c, TermCostMsg* o) {
    o->name = c.name();
    o->cost = c.cost();
  });
}

void ToIdl(const PlannerStatusMsg& in, coopnav_msgs::msg::PlannerStatus* out) {
  ToIdl(in.header, &out->header());
  out->state(static_cast<uint8_t>(in.state));
  out->reason(in.reason);
  out->cycle_status(in.cycle_status);
  out->cycle_time_ms(in.cycle_time_ms);
  out->iterations(in.iterations);
  out->overrun_count(in.overrun_count);
  out->cycle_count(in.cycle_count);
}

void FromIdl(const coopnav_msgs::msg::PlannerStatus& in, PlannerStatusMsg* out) {
  FromIdl(in.header(), &out->header);
  // An unknown state from a newer peer is reported as FAILED rather than trusted.
  out->state = in.state() <= static_cast<uint8_t>(NavState::kFailed)
                   ? static_cast<NavState>(in.state())
                   : NavState::kFailed;
  out->reason = in.reason();
  out->cycle_status = in.cycle_status();
  out->cycle_time_ms = in.cycle_time_ms();
  out->iterations = in.iterations();
  out->overrun_count = in.overrun_count();
  out->cycle_count = in.cycle_count();
}

}  // namespace coopnav::transport
