// Human track filter: turns raw tracker samples (motion capture publishes ~100 Hz) into smoothed,
// resampled tracks with velocity and heading, and keeps bad input away from the planner.
//
// Why a least-squares line over a window rather than differencing averaged positions: with
// sigma = 1 cm at 100 Hz, the slope of a line fitted to 0.5 s of samples has sigma ~1 cm/s,
// while differencing two 0.1 s-apart averages has ~2-3 cm/s. The position reported is the
// window's moving average advanced by the fitted velocity to the newest sample time, so it
// does not lag by half a window (paper §4: moving average, resampled at 10 Hz).
//
// Lifecycle: a track is kNew on its first output, kUpdated afterwards, and kLost (reported
// once, then dropped) when no sample arrived for `lost_timeout_s`. An input id seen again after
// its track was lost is a new person: it gets a new `uid` and an empty history.
//
// Bad input is dropped and counted (TrackFilterCounters), never propagated and never a crash.
// Everything is driven by message stamps: deterministic for a given input sequence.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "common/geometry.h"
#include "common/messages.h"
#include "common/status.h"
#include "common/time.h"

namespace coopnav::perception {

struct TrackFilterOptions {
  double output_rate_hz = 10.0;         // resampled output rate (paper: 10 Hz)
  double window_s = 0.5;                // moving-average / velocity-fit window
  size_t max_samples_per_track = 128;   // ring capacity; older samples fall out of the window
  size_t min_samples_for_velocity = 3;  // fewer: velocity reported as zero
  double min_velocity_span_s = 0.25;    // shorter history: velocity zero (noise would dominate)
  double lost_timeout_s = 1.0;          // no sample for this long: the track is lost
  size_t max_humans = 32;               // live tracks at most: beyond, the farthest from the robot dropped
  double max_human_speed_mps = 3.0;     // faster apparent motion between samples is a jump
  double jump_tolerance_m = 0.15;       // slack on the jump test (tracker noise, stamp jitter)
  size_t jumps_before_reset = 5;        // consecutive jumps: the tracker re-assigned the id
  double robot_radius_m = 0.35;         // a human centre closer than this to the robot is bogus
  double static_speed_mps = 0.1;        // slower than this ...
  double static_min_duration_s = 1.0;   // ... for this long: the human is static
  double min_radius_m = 0.1;            // human radius clamped to [min, max]
  double max_radius_m = 1.0;
  double turn_rate_smoothing = 0.5;  // exponential smoothing factor of the turn rate (0..1]
};

enum class TrackState : uint8_t { kNew = 0, kUpdated = 1, kLost = 2 };

struct FilteredTrack {
  uint64_t id = 0;   // the tracker's id
  uint64_t uid = 0;  // our person id: unique for the lifetime of the filter
  TrackState state = TrackState::kNew;
  Time stamp;         // newest sample used
  Pose2D pose;        // map frame; theta = heading (direction of motion, or last known)
  Vec2 velocity_mps;  // map frame
  double speed_mps = 0.0;
  double turn_rate_radps = 0.0;
  double radius_m = 0.3;
  bool is_static = false;
  // The person's own walking pace [m/s]: the fastest velocity fit over a window they spent
  // walking throughout (window_s after they last started to move); 0 until such a window has
  // been seen. A person who then slows down or stops (for the robot, at our proposal) keeps it:
  // the planner proposes their pace, not the one our own proposal made them walk at.
  double pace_mps = 0.0;
};

struct TrackFilterCounters {
  uint64_t messages = 0;
  uint64_t samples_accepted = 0;
  uint64_t non_finite = 0;       // NaN/Inf in a human's pose, velocity or radius
  uint64_t out_of_order = 0;     // message stamp older than the previous one (message dropped)
  uint64_t duplicate_stamp = 0;  // message stamp equal to the previous one (message dropped)
  uint64_t stamp_resets = 0;     // stamp older than the previous by > lost_timeout_s: restarted
  uint64_t duplicate_id = 0;     // the same id twice in one message (second dropped)
  uint64_t inside_robot = 0;     // human centre inside the robot footprint
  uint64_t impossible_jump = 0;  // displacement faster than max_human_speed_mps
  uint64_t jump_resets = 0;      // tracks restarted after jumps_before_reset jumps
  uint64_t over_capacity = 0;    // humans beyond max_humans
  uint64_t radius_clamped = 0;   // radius outside [min_radius_m, max_radius_m]
  uint64_t tracks_created = 0;
  uint64_t tracks_lost = 0;
  friend bool operator==(const TrackFilterCounters&, const TrackFilterCounters&) = default;
};

class TrackFilter {
 public:
  // Options are checked by ReadPerceptionOptions; programmer errors (zero rate) abort.
  explicit TrackFilter(const TrackFilterOptions& options);

  // Ingests one tracker message. `robot_pose_in_map` (at the message stamp) enables the
  // inside-robot test and the nearest-first choice when over capacity. Returns kOk, or
  // kInvalidInput when the whole message was rejected (stamp out of order or duplicate).
  // Returns with `output_updated()` true when a resampled output was produced.
  CycleStatus Update(const TrackedHumansMsg& msg, std::optional<Pose2D> robot_pose_in_map);

  // Marks tracks lost when `now` (stamp clock) is past their timeout, without new input.
  void Expire(Time now);

  // The latest resampled output: every live track plus tracks lost since the previous output.
  const std::vector<FilteredTrack>& tracks() const { return output_; }
  bool output_updated() const { return output_updated_; }
  const TrackFilterCounters& counters() const { return counters_; }
  const TrackFilterOptions& options() const { return options_; }

 private:
  struct Sample {
    double t_s;  // seconds relative to the track's epoch (keeps the fit well conditioned)
    double x;
    double y;
  };
  struct Slot {
    bool live = false;
    bool lost_pending = false;  // lost, to be reported in the next output
    bool emitted = false;       // has appeared in an output (kNew already reported)
    uint64_t id = 0;
    uint64_t uid = 0;
    Time epoch;
    Time last_stamp;
    Pose2D last_raw;
    double radius_m = 0.3;
    double input_yaw = 0.0;
    size_t consecutive_jumps = 0;
    std::vector<Sample> ring;  // capacity max_samples_per_track, allocated once
    size_t ring_start = 0;
    size_t ring_size = 0;
    FilteredTrack out;
    bool has_heading = false;  // prev_heading valid for a turn rate
    bool ever_moved = false;   // prev_heading is the last heading of motion
    double prev_heading = 0.0;
    Time prev_heading_stamp;
    Time slow_since;
    bool slow = false;
    bool walking = false;  // moving since walking_since (the pace's window)
    Time walking_since;
  };

  Slot* FindLive(uint64_t id);
  Slot* Allocate(uint64_t id, Time stamp, const HumanTrack& h);
  void AddSample(Slot& s, Time stamp, const HumanTrack& h);
  void ComputeOutput(Slot& s);
  void MarkLost(Slot& s);
  void EmitOutput();
  // Keeps at most max_humans live tracks across messages (several trackers, or one cycling
  // through subsets, can each stay under the cap and together exceed it): of the tracks live
  // elsewhere and this message's candidates (order_), the nearest to the robot are kept; the
  // others are lost (tracked) or not admitted (new), and removed from order_.
  void CapLiveTracks(const TrackedHumansMsg& msg, std::optional<Pose2D> robot);
  struct CapEntry {
    double d2;     // squared distance to the robot (-1: already tracked, when no robot pose)
    bool slot;     // true: slots_[index] (live, not in this message); false: order_[index]
    size_t index;
  };
  static constexpr size_t kDropped = static_cast<size_t>(-1);

  TrackFilterOptions options_;
  Duration output_period_;
  std::vector<Slot> slots_;
  std::vector<FilteredTrack> output_;
  std::vector<size_t> order_;       // scratch: candidate indices of one message
  std::vector<double> dist2_;       // scratch: their squared distances to the robot
  std::vector<uint64_t> seen_ids_;  // scratch: ids seen in one message
  std::vector<size_t> perm_;        // scratch: nearest-first permutation
  std::vector<CapEntry> cap_;       // scratch: CapLiveTracks
  TrackFilterCounters counters_;
  bool have_stamp_ = false;
  Time last_msg_stamp_;
  Time next_output_;
  bool output_updated_ = false;
  uint64_t next_uid_ = 1;
};

}  // namespace coopnav::perception
