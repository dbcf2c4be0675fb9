// Where a run's messages can be copied to as they happen (`coopnav sim --record` writes them to
// MCAP): everything the simulated robot publishes and everything it receives from the planner,
// with the topic names of coopnavd.yaml's `topics:` section and the message stamps' clock.
#pragma once

#include "common/messages.h"
#include "daemon/daemon_options.h"

namespace coopnav::sim {

class MessageSink {
 public:
  virtual ~MessageSink() = default;
  virtual void Begin(const daemon::TopicNames& topics) = 0;
  virtual void Odometry(const OdometryMsg& msg) = 0;
  virtual void Scan(const LaserScanMsg& msg) = 0;
  virtual void Tracks(const TrackedHumansMsg& msg) = 0;
  virtual void Map(const OccupancyGridMsg& msg, Time stamp) = 0;
  virtual void Goal(const PoseStampedMsg& msg) = 0;
  virtual void Command(const Twist2D& command, Time stamp) = 0;
  virtual void LocalPlan(const CooperativePlanMsg& msg) = 0;
};

}  // namespace coopnav::sim
