#include "perception_bridge/track_filter.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace coopnav::perception {
namespace {

bool IsFiniteHuman(const HumanTrack& h) {
  return IsFinite(h.pose) && IsFinite(h.velocity) && std::isfinite(h.radius_m);
}

}  // namespace

TrackFilter::TrackFilter(const TrackFilterOptions& options)
    : options_(options), output_period_(Duration::FromSeconds(1.0 / options.output_rate_hz)) {
  assert(options_.output_rate_hz > 0.0 && options_.window_s > 0.0);
  assert(options_.max_humans > 0 && options_.max_samples_per_track >= 2);
  // Lost tracks keep their slot until reported, so twice the live capacity never runs out.
  slots_.resize(2 * options_.max_humans);
  for (Slot& s : slots_) s.ring.resize(options_.max_samples_per_track);
  output_.reserve(slots_.size());
  order_.reserve(4 * options_.max_humans);
  dist2_.reserve(4 * options_.max_humans);
  seen_ids_.reserve(4 * options_.max_humans);
  perm_.reserve(4 * options_.max_humans);
  cap_.reserve(slots_.size() + 4 * options_.max_humans);
}

void TrackFilter::CapLiveTracks(const TrackedHumansMsg& msg, std::optional<Pose2D> robot) {
  auto in_message = [&](uint64_t id) {
    for (size_t i : order_) {
      if (msg.humans[i].id == id) return true;
    }
    return false;
  };
  size_t live_elsewhere = 0;
  for (const Slot& s : slots_) live_elsewhere += s.live && !in_message(s.id);
  if (live_elsewhere + order_.size() <= options_.max_humans) return;
  // Everyone who would be live after this message. Without a robot pose, the people already
  // tracked come first (key -1), then newcomers in message order: no one is displaced blindly.
  cap_.clear();
  for (size_t k = 0; k < slots_.size(); ++k) {
    const Slot& s = slots_[k];
    if (!s.live || in_message(s.id)) continue;
    const double d2 = robot ? (s.last_raw.Position() - robot->Position()).SquaredNorm() : -1.0;
    cap_.push_back({d2, /*slot=*/true, k});
  }
  for (size_t k = 0; k < order_.size(); ++k) {
    const HumanTrack& h = msg.humans[order_[k]];
    double d2 = 0.0;
    if (robot) {
      d2 = (h.pose.Position() - robot->Position()).SquaredNorm();
    } else if (FindLive(h.id) != nullptr) {
      d2 = -1.0;
    }
    cap_.push_back({d2, /*slot=*/false, k});
  }
  std::stable_sort(cap_.begin(), cap_.end(),
                   [](const CapEntry& a, const CapEntry& b) { return a.d2 < b.d2; });
  // The farthest beyond the cap: tracked ones are lost (reported once), newcomers not admitted.
  for (size_t k = options_.max_humans; k < cap_.size(); ++k) {
    ++counters_.over_capacity;
    const CapEntry& e = cap_[k];
    if (e.slot) {
      MarkLost(slots_[e.index]);
      continue;
    }
    if (Slot* live = FindLive(msg.humans[order_[e.index]].id)) MarkLost(*live);
    order_[e.index] = kDropped;
  }
  order_.erase(std::remove(order_.begin(), order_.end(), kDropped), order_.end());
}

TrackFilter::Slot* TrackFilter::FindLive(uint64_t id) {
  for (Slot& s : slots_) {
    if (s.live && s.id == id) return &s;
  }
  return nullptr;
}

TrackFilter::Slot* TrackFilter::Allocate(uint64_t id, Time stamp, const HumanTrack& h) {
  for (Slot& s : slots_) {
    if (s.live || s.lost_pending) continue;
    s.live = true;
    s.emitted = false;
    s.id = id;
    s.uid = next_uid_++;
    s.epoch = stamp;
    s.ring_start = 0;
    s.ring_size = 0;
    s.consecutive_jumps = 0;
    s.has_heading = false;
    s.ever_moved = false;
    s.slow = false;
    s.walking = false;
    s.out = FilteredTrack{};
    s.out.id = id;
    s.out.uid = s.uid;
    ++counters_.tracks_created;
    AddSample(s, stamp, h);
    return &s;
  }
  ++counters_.over_capacity;
  return nullptr;
}

void TrackFilter::AddSample(Slot& s, Time stamp, const HumanTrack& h) {
  const size_t cap = s.ring.size();
  const size_t idx = (s.ring_start + s.ring_size) % cap;
  s.ring[idx] = Sample{(stamp - s.epoch).Seconds(), h.pose.x, h.pose.y};
  if (s.ring_size < cap) {
    ++s.ring_size;
  } else {
    s.ring_start = (s.ring_start + 1) % cap;
  }
  s.last_stamp = stamp;
  s.last_raw = h.pose;
  s.input_yaw = h.pose.theta;
  double r = h.radius_m;
  if (r < options_.min_radius_m || r > options_.max_radius_m) {
    ++counters_.radius_clamped;
    r = std::clamp(r, options_.min_radius_m, options_.max_radius_m);
  }
  s.radius_m = r;
  ++counters_.samples_accepted;
}

void TrackFilter::ComputeOutput(Slot& s) {
  const size_t cap = s.ring.size();
  const Sample& newest = s.ring[(s.ring_start + s.ring_size - 1) % cap];
  const double t_min = newest.t_s - options_.window_s - 1e-9;
  // Two passes over the window: means, then centred sums (numerically stable).
  size_t n = 0;
  double mt = 0.0, mx = 0.0, my = 0.0, t_oldest = newest.t_s;
  for (size_t k = 0; k < s.ring_size; ++k) {
    const Sample& p = s.ring[(s.ring_start + s.ring_size - 1 - k) % cap];
    if (p.t_s < t_min) break;
    ++n;
    t_oldest = p.t_s;
    mt += p.t_s;
    mx += p.x;
    my += p.y;
  }
  mt /= static_cast<double>(n);
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double stt = 0.0, stx = 0.0, sty = 0.0;
  for (size_t k = 0; k < n; ++k) {
    const Sample& p = s.ring[(s.ring_start + s.ring_size - 1 - k) % cap];
    const double dt = p.t_s - mt;
    stt += dt * dt;
    stx += dt * (p.x - mx);
    sty += dt * (p.y - my);
  }
  Vec2 v{0.0, 0.0};
  if (n >= options_.min_samples_for_velocity && stt > 1e-12 &&
      newest.t_s - t_oldest >= options_.min_velocity_span_s - 1e-9) {
    v = {stx / stt, sty / stt};
  }

  FilteredTrack& o = s.out;
  o.id = s.id;
  o.uid = s.uid;
  o.state = s.emitted ? TrackState::kUpdated : TrackState::kNew;
  o.stamp = s.last_stamp;
  o.velocity_mps = v;
  o.speed_mps = v.Norm();
  o.radius_m = s.radius_m;
  o.pose.x = mx + v.x * (newest.t_s - mt);
  o.pose.y = my + v.y * (newest.t_s - mt);

  const bool moving = o.speed_mps >= options_.static_speed_mps;
  if (moving) {
    const double heading = std::atan2(v.y, v.x);
    const double dt = (s.last_stamp - s.prev_heading_stamp).Seconds();
    if (s.has_heading && dt > 1e-6) {
      const double raw = NormalizeAngle(heading - s.prev_heading) / dt;
      const double a = options_.turn_rate_smoothing;
      o.turn_rate_radps = a * raw + (1.0 - a) * o.turn_rate_radps;
    }
    s.has_heading = true;
    s.ever_moved = true;
    s.prev_heading = heading;
    s.prev_heading_stamp = s.last_stamp;
    o.pose.theta = heading;
    s.slow = false;
    o.is_static = false;
    if (!s.walking) {
      s.walking = true;
      s.walking_since = s.last_stamp;
    }
    // From one window after the start, the fit no longer averages the standing samples in.
    if ((s.last_stamp - s.walking_since).Seconds() >= options_.window_s - 1e-9) {
      o.pace_mps = std::max(o.pace_mps, o.speed_mps);
    }
  } else {
    s.walking = false;
    // Standing people keep the heading they walked with; the tracker's yaw until then.
    o.pose.theta = s.ever_moved ? s.prev_heading : NormalizeAngle(s.input_yaw);
    o.turn_rate_radps = 0.0;
    s.has_heading = false;  // a turn rate across a stop would be meaningless
    if (!s.slow) {
      s.slow = true;
      s.slow_since = s.last_stamp;
    }
    o.is_static = (s.last_stamp - s.slow_since).Seconds() >= options_.static_min_duration_s;
  }
}

void TrackFilter::MarkLost(Slot& s) {
  s.live = false;
  s.lost_pending = true;
  s.out.state = TrackState::kLost;
  ++counters_.tracks_lost;
}

void TrackFilter::EmitOutput() {
  output_.clear();
  for (Slot& s : slots_) {
    if (s.live) {
      ComputeOutput(s);
      output_.push_back(s.out);
      s.emitted = true;
    } else if (s.lost_pending) {
      s.out.state = TrackState::kLost;
      output_.push_back(s.out);
      s.lost_pending = false;
    }
  }
  output_updated_ = true;
}

void TrackFilter::Expire(Time now) {
  bool any = false;
  for (Slot& s : slots_) {
    if (s.live && (now - s.last_stamp).Seconds() > options_.lost_timeout_s) {
      MarkLost(s);
      any = true;
    }
  }
  if (any) EmitOutput();
}

CycleStatus TrackFilter::Update(const TrackedHumansMsg& msg,
                                std::optional<Pose2D> robot_pose_in_map) {
  ++counters_.messages;
  output_updated_ = false;
  const Time stamp = msg.header.stamp;
  if (have_stamp_ && (last_msg_stamp_ - stamp).Seconds() > options_.lost_timeout_s) {
    // The stamp clock stepped back (NTP, a tracker restart) by more than a track lives without
    // news: every track would be lost by then anyway. Restart on the new time base instead of
    // dropping every message until the clock has caught up (the robot stood still that long).
    for (Slot& s : slots_) {
      if (s.live) MarkLost(s);
    }
    have_stamp_ = false;
    ++counters_.stamp_resets;
  }
  if (have_stamp_ && stamp < last_msg_stamp_) {
    ++counters_.out_of_order;
    return CycleStatus::kInvalidInput;
  }
  if (have_stamp_ && stamp == last_msg_stamp_) {
    ++counters_.duplicate_stamp;
    return CycleStatus::kInvalidInput;
  }
  if (robot_pose_in_map && !IsFinite(*robot_pose_in_map)) robot_pose_in_map.reset();
  if (!have_stamp_) next_output_ = stamp;
  have_stamp_ = true;
  last_msg_stamp_ = stamp;

  for (Slot& s : slots_) {
    if (s.live && (stamp - s.last_stamp).Seconds() > options_.lost_timeout_s) MarkLost(s);
  }

  order_.clear();
  dist2_.clear();
  seen_ids_.clear();
  for (size_t i = 0; i < msg.humans.size(); ++i) {
    const HumanTrack& h = msg.humans[i];
    if (!IsFiniteHuman(h)) {
      ++counters_.non_finite;
      continue;
    }
    if (std::find(seen_ids_.begin(), seen_ids_.end(), h.id) != seen_ids_.end()) {
      ++counters_.duplicate_id;
      continue;
    }
    seen_ids_.push_back(h.id);
    double d2 = 0.0;
    if (robot_pose_in_map) {
      d2 = (h.pose.Position() - robot_pose_in_map->Position()).SquaredNorm();
      if (d2 < options_.robot_radius_m * options_.robot_radius_m) {
        ++counters_.inside_robot;
        continue;
      }
    }
    order_.push_back(i);
    dist2_.push_back(d2);
  }
  if (order_.size() > options_.max_humans) {
    counters_.over_capacity += order_.size() - options_.max_humans;
    if (robot_pose_in_map) {
      // Keep the nearest: they matter to the planner. Ties broken by message order.
      std::vector<size_t>& idx = perm_;
      idx.clear();
      for (size_t k = 0; k < order_.size(); ++k) idx.push_back(k);
      std::stable_sort(idx.begin(), idx.end(),
                       [&](size_t a, size_t b) { return dist2_[a] < dist2_[b]; });
      idx.resize(options_.max_humans);
      std::sort(idx.begin(), idx.end());
      for (size_t k = 0; k < idx.size(); ++k) order_[k] = order_[idx[k]];
    }
    order_.resize(options_.max_humans);
  }

  CapLiveTracks(msg, robot_pose_in_map);

  for (size_t i : order_) {
    const HumanTrack& h = msg.humans[i];
    Slot* s = FindLive(h.id);
    if (s == nullptr) {
      Allocate(h.id, stamp, h);
      continue;
    }
    const double dt = (stamp - s->last_stamp).Seconds();
    const double jump = (h.pose.Position() - s->last_raw.Position()).Norm();
    if (jump > options_.max_human_speed_mps * dt + options_.jump_tolerance_m) {
      ++counters_.impossible_jump;
      if (++s->consecutive_jumps >= options_.jumps_before_reset) {
        // The tracker consistently puts this id elsewhere: it is someone else now.
        ++counters_.jump_resets;
        MarkLost(*s);
        Allocate(h.id, stamp, h);
      }
      continue;
    }
    s->consecutive_jumps = 0;
    AddSample(*s, stamp, h);
  }

  if (stamp >= next_output_) {
    EmitOutput();
    // Align ticks to multiples of the period so the output rate does not drift with jitter.
    const int64_t p = output_period_.ns;
    next_output_ = Time{(stamp.ns / p + 1) * p};
  }
  return CycleStatus::kOk;
}

}  // namespace coopnav::perception
