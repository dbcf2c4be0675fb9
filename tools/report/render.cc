// The run picture (see render.h). One drawing routine paints onto a Cairo context; it is called
// once for the SVG surface and once for the PNG image surface, so both show the same thing.
//
// Layout, top to bottom: a title and legend strip; the map panel (world bounds scaled to the
// page width with the aspect ratio kept, y up), with a scale bar and the time colour bar under
// it; then two time plots sharing the time axis: the robot's signed speed and the closest
// human's surface distance.
#include "tools/report/render.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "tools/report/metrics.h"

namespace coopnav::report {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kPageWidthPx = 1200.0;
constexpr double kSideMarginPx = 40.0;
constexpr double kHeaderPx = 100.0;
constexpr double kMaxMapHeightPx = 900.0;
constexpr double kUnderMapPx = 60.0;  // scale bar and time colour bar
constexpr double kPlotHeightPx = 170.0;
constexpr double kPlotGapPx = 70.0;
constexpr double kPlotLeftPx = 80.0;
constexpr double kPlotRightPx = 30.0;
constexpr double kFooterPx = 50.0;

struct Rgb {
  double r, g, b;
};
constexpr Rgb kRobotColour{0.85, 0.10, 0.10};
constexpr Rgb kHumanColour{0.10, 0.30, 0.85};
constexpr Rgb kProposalColour{0.35, 0.55, 1.00};
constexpr Rgb kObstacleFill{0.62, 0.62, 0.62};
constexpr Rgb kObstacleStroke{0.35, 0.35, 0.35};
constexpr Rgb kText{0.10, 0.10, 0.10};
constexpr Rgb kGrid{0.88, 0.88, 0.88};

// A perceptual colour map over time, dark violet (start) to yellow (end): anchors at 0, 1/4, 1/2,
// 3/4 and 1 of viridis' range, linearly interpolated. It has no pure red or blue, so a marker's
// time colour never reads as the robot's or the humans' path colour.
Rgb TimeColour(double fraction) {
  static constexpr std::array<Rgb, 5> kAnchors = {{{0.267, 0.005, 0.329},
                                                   {0.229, 0.322, 0.546},
                                                   {0.128, 0.567, 0.551},
                                                   {0.369, 0.789, 0.383},
                                                   {0.993, 0.906, 0.144}}};
  const double f = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0) * 4.0;
  const size_t i = std::min<size_t>(static_cast<size_t>(f), 3);
  const double u = f - static_cast<double>(i);
  const Rgb& a = kAnchors[i];
  const Rgb& b = kAnchors[i + 1];
  return {a.r + u * (b.r - a.r), a.g + u * (b.g - a.g), a.b + u * (b.b - a.b)};
}

void SetColour(cairo_t* cr, Rgb c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

// A "nice" step (1, 2 or 5 times a power of ten) near range / target_count.
double NiceStep(double range, int target_count) {
  if (!(range > 0.0) || !std::isfinite(range)) return 1.0;
  const double raw = range / target_count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / power;
  const double nice = f < 1.5 ? 1.0 : (f < 3.5 ? 2.0 : (f < 7.5 ? 5.0 : 10.0));
  return nice * power;
}

void Text(cairo_t* cr, double x, double y, const char* text, double size, double align_x = 0.0,
          bool bold = false) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text, &extents);
  cairo_move_to(cr, x - align_x * extents.x_advance, y);
  cairo_show_text(cr, text);
}

// Maps the world (metres, y up) onto the map panel (pixels, y down).
struct MapTransform {
  double min_x = 0.0;
  double max_y = 0.0;
  double scale = 1.0;  // px per metre
  double origin_x_px = 0.0;
  double origin_y_px = 0.0;

  double X(double x) const { return origin_x_px + (x - min_x) * scale; }
  double Y(double y) const { return origin_y_px + (max_y - y) * scale; }
};

struct Layout {
  double height_px = 0.0;
  Vec2 world_min, world_max;
  MapTransform map;
  double map_width_px = 0.0;
  double map_height_px = 0.0;
  double under_map_y_px = 0.0;
  double plot_x_px = 0.0;
  double plot_width_px = 0.0;
  double speed_plot_y_px = 0.0;
  double distance_plot_y_px = 0.0;
};

// The scene's bounds: the world's if it states them, else everything drawn plus a margin.
void SceneBounds(const RunLog& log, Vec2* lo, Vec2* hi) {
  *lo = log.world.min_corner_in_map;
  *hi = log.world.max_corner_in_map;
  if (hi->x > lo->x && hi->y > lo->y) return;
  constexpr double kBig = std::numeric_limits<double>::max();
  *lo = {kBig, kBig};
  *hi = {-kBig, -kBig};
  auto grow = [&](Vec2 p) {
    if (!IsFinite(p)) return;
    lo->x = std::min(lo->x, p.x);
    lo->y = std::min(lo->y, p.y);
    hi->x = std::max(hi->x, p.x);
    hi->y = std::max(hi->y, p.y);
  };
  grow(log.robot_start_in_map.Position());
  grow(log.robot_goal_in_map.Position());
  for (const Polygon& polygon : log.world.obstacles) {
    for (const Vec2& v : polygon.vertices_in_map) grow(v);
  }
  for (const Sample& s : log.samples) {
    grow(s.robot.pose_in_map.Position());
    for (const AgentSample& h : s.humans) {
      if (h.active) grow(h.pose_in_map.Position());
    }
  }
  if (lo->x > hi->x) *lo = *hi = {0.0, 0.0};
  *lo = *lo - Vec2{1.0, 1.0};
  *hi = *hi + Vec2{1.0, 1.0};
}

Layout MakeLayout(const RunLog& log) {
  Layout l;
  SceneBounds(log, &l.world_min, &l.world_max);
  const double world_w = l.world_max.x - l.world_min.x;
  const double world_h = l.world_max.y - l.world_min.y;
  const double avail_w = kPageWidthPx - 2.0 * kSideMarginPx;
  l.map.scale = std::min(avail_w / world_w, kMaxMapHeightPx / world_h);
  l.map_width_px = world_w * l.map.scale;
  l.map_height_px = world_h * l.map.scale;
  l.map.min_x = l.world_min.x;
  l.map.max_y = l.world_max.y;
  l.map.origin_x_px = 0.5 * (kPageWidthPx - l.map_width_px);
  l.map.origin_y_px = kHeaderPx;
  l.under_map_y_px = kHeaderPx + l.map_height_px;
  l.plot_x_px = kPlotLeftPx;
  l.plot_width_px = kPageWidthPx - kPlotLeftPx - kPlotRightPx;
  l.speed_plot_y_px = l.under_map_y_px + kUnderMapPx + kPlotGapPx * 0.6;
  l.distance_plot_y_px = l.speed_plot_y_px + kPlotHeightPx + kPlotGapPx;
  l.height_px = std::ceil(l.distance_plot_y_px + kPlotHeightPx + kFooterPx);
  return l;
}

// The sample nearest to time t (samples are in time order); samples.size() if there are none.
size_t NearestSample(const std::vector<Sample>& samples, double t) {
  if (samples.empty()) return 0;
  auto it = std::lower_bound(samples.begin(), samples.end(), t,
                             [](const Sample& s, double time) { return s.time_s < time; });
  if (it == samples.end()) return samples.size() - 1;
  const size_t i = static_cast<size_t>(it - samples.begin());
  if (i > 0 && t - samples[i - 1].time_s < samples[i].time_s - t) return i - 1;
  return i;
}

void DrawObstacles(cairo_t* cr, const RunLog& log, const MapTransform& map) {
  for (const Polygon& polygon : log.world.obstacles) {
    if (polygon.vertices_in_map.size() < 3) continue;
    cairo_new_path(cr);
    for (const Vec2& v : polygon.vertices_in_map) cairo_line_to(cr, map.X(v.x), map.Y(v.y));
    cairo_close_path(cr);
    SetColour(cr, kObstacleFill);
    cairo_fill_preserve(cr);
    SetColour(cr, kObstacleStroke);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
  }
}

void DrawProposals(cairo_t* cr, const RunLog& log, const MapTransform& map, double t0,
                   double duration) {
  const double dashes[] = {7.0, 5.0};
  for (const Proposal& proposal : log.proposals) {
    if (proposal.positions_in_map.size() < 2) continue;
    cairo_new_path(cr);
    for (const Vec2& p : proposal.positions_in_map) cairo_line_to(cr, map.X(p.x), map.Y(p.y));
    SetColour(cr, kProposalColour, 0.8);
    cairo_set_line_width(cr, 1.6);
    cairo_set_dash(cr, dashes, 2, 0.0);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    // Small dots at the whole seconds of the proposed timing, in the same time colours as the
    // markers of the actual paths: where the robot expected the human to be, and when.
    const size_t n = std::min(proposal.positions_in_map.size(), proposal.times_s.size());
    for (size_t i = 0; i + 1 < n; ++i) {
      const double ta = proposal.times_s[i];
      const double tb = proposal.times_s[i + 1];
      if (!(tb > ta)) continue;
      for (int64_t k = static_cast<int64_t>(std::ceil(ta - t0 - 1e-9));; ++k) {
        const double t = t0 + static_cast<double>(k);
        if (t >= tb || t - t0 > duration + 1e-9) break;
        const double u = (t - ta) / (tb - ta);
        const Vec2 p = proposal.positions_in_map[i] +
                       u * (proposal.positions_in_map[i + 1] - proposal.positions_in_map[i]);
        cairo_new_path(cr);
        cairo_arc(cr, map.X(p.x), map.Y(p.y), 3.0, 0.0, kTwoPi);
        SetColour(cr, TimeColour(duration > 0.0 ? (t - t0) / duration : 0.0));
        cairo_fill(cr);
      }
    }
  }
}

// One agent's path (broken where it is inactive) and its discs at every whole second.
template <typename Get>
void DrawAgent(cairo_t* cr, const RunLog& log, size_t end, const MapTransform& map, Get get,
               double radius_m, Rgb colour, double line_width) {
  const std::vector<Sample>& samples = log.samples;
  cairo_new_path(cr);
  bool drawing = false;
  for (size_t i = 0; i < end; ++i) {
    const AgentSample& a = get(samples[i]);
    if (!a.active) {
      drawing = false;
      continue;
    }
    const double x = map.X(a.pose_in_map.x);
    const double y = map.Y(a.pose_in_map.y);
    if (drawing) {
      cairo_line_to(cr, x, y);
    } else {
      cairo_move_to(cr, x, y);
      drawing = true;
    }
  }
  SetColour(cr, colour);
  cairo_set_line_width(cr, line_width);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke(cr);

  if (end == 0) return;
  const double t0 = samples.front().time_s;
  const double duration = samples.back().time_s - t0;
  const double t_end = samples[end - 1].time_s;
  for (int64_t second = 0; t0 + static_cast<double>(second) <= t_end + 1e-9; ++second) {
    const double k = static_cast<double>(second);
    const size_t i = NearestSample(samples, t0 + k);
    if (i >= end) break;
    const AgentSample& a = get(samples[i]);
    if (!a.active) continue;
    cairo_new_path(cr);
    cairo_arc(cr, map.X(a.pose_in_map.x), map.Y(a.pose_in_map.y),
              std::max(radius_m * map.scale, 2.5), 0.0, kTwoPi);
    SetColour(cr, TimeColour(duration > 0.0 ? k / duration : 0.0), 0.8);
    cairo_fill_preserve(cr);
    SetColour(cr, colour);
    cairo_set_line_width(cr, 1.3);
    cairo_stroke(cr);
  }
}

void DrawStartGoal(cairo_t* cr, const RunLog& log, const MapTransform& map) {
  // Robot start: a triangle pointing along its heading.
  const Pose2D& s = log.robot_start_in_map;
  const double size = 9.0;
  const double c = std::cos(s.theta);
  const double sn = std::sin(s.theta);
  const double x = map.X(s.x);
  const double y = map.Y(s.y);
  cairo_new_path(cr);
  cairo_move_to(cr, x + 1.6 * size * c, y - 1.6 * size * sn);
  cairo_line_to(cr, x - size * c - size * sn, y + size * sn - size * c);
  cairo_line_to(cr, x - size * c + size * sn, y + size * sn + size * c);
  cairo_close_path(cr);
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_fill_preserve(cr);
  SetColour(cr, kRobotColour);
  cairo_set_line_width(cr, 2.0);
  cairo_stroke(cr);
  // Robot goal: its tolerance circle and a cross.
  const Pose2D& g = log.robot_goal_in_map;
  const double gx = map.X(g.x);
  const double gy = map.Y(g.y);
  const double r = std::max(log.goal_tolerance_m * map.scale, 6.0);
  cairo_new_path(cr);
  cairo_arc(cr, gx, gy, r, 0.0, kTwoPi);
  cairo_move_to(cr, gx - r * 0.7, gy - r * 0.7);
  cairo_line_to(cr, gx + r * 0.7, gy + r * 0.7);
  cairo_move_to(cr, gx - r * 0.7, gy + r * 0.7);
  cairo_line_to(cr, gx + r * 0.7, gy - r * 0.7);
  SetColour(cr, kRobotColour);
  cairo_set_line_width(cr, 2.0);
  cairo_stroke(cr);
  // Humans: a small square where each first appears, a cross where it was last seen.
  for (size_t k = 0; k < log.humans.size(); ++k) {
    const AgentSample* first = nullptr;
    const AgentSample* last = nullptr;
    for (const Sample& sample : log.samples) {
      if (k < sample.humans.size() && sample.humans[k].active) {
        if (first == nullptr) first = &sample.humans[k];
        last = &sample.humans[k];
      }
    }
    if (first == nullptr) continue;
    SetColour(cr, kHumanColour);
    cairo_set_line_width(cr, 1.8);
    cairo_new_path(cr);
    cairo_rectangle(cr, map.X(first->pose_in_map.x) - 5.0, map.Y(first->pose_in_map.y) - 5.0, 10.0,
                    10.0);
    cairo_stroke(cr);
    const double lx = map.X(last->pose_in_map.x);
    const double ly = map.Y(last->pose_in_map.y);
    cairo_new_path(cr);
    cairo_move_to(cr, lx - 5.0, ly - 5.0);
    cairo_line_to(cr, lx + 5.0, ly + 5.0);
    cairo_move_to(cr, lx - 5.0, ly + 5.0);
    cairo_line_to(cr, lx + 5.0, ly - 5.0);
    cairo_stroke(cr);
  }
}

void DrawLegend(cairo_t* cr, const RunLog& log, const Metrics& metrics) {
  char title[256];
  const char* outcome = metrics.success ? "success" : (metrics.collision ? "collision" : "timeout");
  const double time_s = std::isfinite(metrics.time_to_goal_s) ? metrics.time_to_goal_s : 0.0;
  std::snprintf(title, sizeof(title),
                "%s  |  planner: %s  |  seed %llu  |  %s after %.1f s  |  min distance %s",
                log.scenario.c_str(), log.planner.c_str(),
                static_cast<unsigned long long>(log.seed), outcome, time_s,
                std::isfinite(metrics.min_distance_m)
                    ? (std::to_string(std::lround(metrics.min_distance_m * 100.0)) + " cm").c_str()
                    : "-");
  SetColour(cr, kText);
  Text(cr, kSideMarginPx, 28.0, title, 17.0, 0.0, true);

  const double y = 58.0;
  double x = kSideMarginPx;
  auto line_item = [&](Rgb colour, bool dashed, const char* label) {
    const double dashes[] = {7.0, 5.0};
    cairo_new_path(cr);
    cairo_move_to(cr, x, y - 4.0);
    cairo_line_to(cr, x + 32.0, y - 4.0);
    SetColour(cr, colour);
    cairo_set_line_width(cr, dashed ? 1.6 : 2.5);
    if (dashed) cairo_set_dash(cr, dashes, 2, 0.0);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    SetColour(cr, kText);
    Text(cr, x + 38.0, y, label, 13.0);
    cairo_text_extents_t e;
    cairo_text_extents(cr, label, &e);
    x += 38.0 + e.x_advance + 24.0;
  };
  line_item(kRobotColour, false, "robot");
  line_item(kHumanColour, false, "humans");
  line_item(kProposalColour, true, "trajectory proposed to the human");
  SetColour(cr, kText);
  Text(cr, kSideMarginPx, y + 22.0,
       "discs: the agents (to scale) every second, same colour = same time  |  triangle: robot "
       "start  |  circled cross: robot goal  |  square / cross: a human's first / last position",
       12.0);
}

void DrawUnderMap(cairo_t* cr, const Layout& l, double duration) {
  // Scale bar of a round length near a fifth of the map width.
  const double world_w = l.world_max.x - l.world_min.x;
  const double bar_m = NiceStep(world_w, 5);
  const double x0 = l.map.origin_x_px;
  const double y0 = l.under_map_y_px + 22.0;
  const double bar_px = bar_m * l.map.scale;
  SetColour(cr, kText);
  cairo_set_line_width(cr, 2.0);
  cairo_new_path(cr);
  cairo_move_to(cr, x0, y0 - 5.0);
  cairo_line_to(cr, x0, y0);
  cairo_line_to(cr, x0 + bar_px, y0);
  cairo_line_to(cr, x0 + bar_px, y0 - 5.0);
  cairo_stroke(cr);
  char label[64];
  std::snprintf(label, sizeof(label), "%g m", bar_m);
  Text(cr, x0 + bar_px + 8.0, y0 + 4.0, label, 13.0);

  // Time colour bar.
  const double cb_w = 300.0;
  const double cb_x = l.map.origin_x_px + l.map_width_px - cb_w;
  const double cb_y = y0 - 10.0;
  for (int i = 0; i < 100; ++i) {
    SetColour(cr, TimeColour(i / 99.0));
    cairo_rectangle(cr, cb_x + cb_w * i / 100.0, cb_y, cb_w / 100.0 + 0.6, 12.0);
    cairo_fill(cr);
  }
  SetColour(cr, kText);
  Text(cr, cb_x - 8.0, cb_y + 11.0, "time", 13.0, 1.0);
  Text(cr, cb_x, cb_y + 28.0, "0 s", 12.0, 0.0);
  std::snprintf(label, sizeof(label), "%.1f s", duration);
  Text(cr, cb_x + cb_w, cb_y + 28.0, label, 12.0, 1.0);
}

struct Series {
  std::vector<double> t;
  std::vector<double> y;  // NaN breaks the line
};

struct ReferenceLine {
  double y;
  const char* label;
};

void DrawPlot(cairo_t* cr, double x, double y, double w, double h, double t_max, double y_min,
              double y_max, const Series& series, Rgb colour, const char* y_label,
              const std::vector<ReferenceLine>& references, double arrival_t) {
  // Frame, grid and ticks.
  const double t_step = NiceStep(t_max, 10);
  const double y_step = NiceStep(y_max - y_min, 4);
  auto px = [&](double t) { return x + w * t / t_max; };
  auto py = [&](double v) { return y + h - h * (v - y_min) / (y_max - y_min); };
  char label[32];
  cairo_set_line_width(cr, 1.0);
  for (int i = 0; i * t_step <= t_max + 1e-9; ++i) {
    const double t = i * t_step;
    SetColour(cr, kGrid);
    cairo_new_path(cr);
    cairo_move_to(cr, px(t), y);
    cairo_line_to(cr, px(t), y + h);
    cairo_stroke(cr);
    SetColour(cr, kText);
    std::snprintf(label, sizeof(label), "%g", t);
    Text(cr, px(t), y + h + 16.0, label, 12.0, 0.5);
  }
  const int first_tick = static_cast<int>(std::ceil(y_min / y_step - 1e-9));
  for (int i = first_tick; i * y_step <= y_max + 1e-9; ++i) {
    const double v = i * y_step;
    SetColour(cr, kGrid);
    cairo_new_path(cr);
    cairo_move_to(cr, x, py(v));
    cairo_line_to(cr, x + w, py(v));
    cairo_stroke(cr);
    SetColour(cr, kText);
    std::snprintf(label, sizeof(label), "%g", std::abs(v) < 1e-12 ? 0.0 : v);
    Text(cr, x - 8.0, py(v) + 4.0, label, 12.0, 1.0);
  }
  SetColour(cr, kText);
  cairo_new_path(cr);
  cairo_rectangle(cr, x, y, w, h);
  cairo_stroke(cr);
  Text(cr, x, y - 8.0, y_label, 13.0, 0.0, true);
  Text(cr, x + w, y + h + 36.0, "time (s)", 13.0, 1.0);

  cairo_save(cr);
  cairo_rectangle(cr, x, y, w, h);
  cairo_clip(cr);
  const double dashes[] = {5.0, 4.0};
  for (const ReferenceLine& ref : references) {
    if (ref.y < y_min || ref.y > y_max) continue;
    SetColour(cr, kText, 0.6);
    cairo_set_dash(cr, dashes, 2, 0.0);
    cairo_new_path(cr);
    cairo_move_to(cr, x, py(ref.y));
    cairo_line_to(cr, x + w, py(ref.y));
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    Text(cr, x + w - 6.0, py(ref.y) - 4.0, ref.label, 11.0, 1.0);
  }
  if (std::isfinite(arrival_t)) {
    SetColour(cr, kRobotColour, 0.6);
    cairo_set_dash(cr, dashes, 2, 0.0);
    cairo_new_path(cr);
    cairo_move_to(cr, px(arrival_t), y);
    cairo_line_to(cr, px(arrival_t), y + h);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    Text(cr, px(arrival_t) + 4.0, y + 14.0, "goal reached", 11.0);
  }
  cairo_new_path(cr);
  bool drawing = false;
  for (size_t i = 0; i < series.t.size(); ++i) {
    if (!std::isfinite(series.y[i])) {
      drawing = false;
      continue;
    }
    const double sx = px(series.t[i]);
    const double sy = py(std::clamp(series.y[i], y_min - 1.0, y_max + 1.0));
    if (drawing) {
      cairo_line_to(cr, sx, sy);
    } else {
      cairo_move_to(cr, sx, sy);
      drawing = true;
    }
  }
  SetColour(cr, colour);
  cairo_set_line_width(cr, 2.0);
  cairo_stroke(cr);
  cairo_restore(cr);
}

void Draw(cairo_t* cr, const RunLog& log, const Layout& l) {
  const Metrics metrics = ComputeMetrics(log);
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_paint(cr);
  DrawLegend(cr, log, metrics);

  const double t0 = log.samples.empty() ? 0.0 : log.samples.front().time_s;
  const double duration = log.samples.empty() ? 0.0 : log.samples.back().time_s - t0;
  const size_t arrival = ArrivalIndex(log);
  const size_t robot_end = arrival < log.samples.size() ? arrival + 1 : log.samples.size();

  // Map panel, clipped to the scene.
  cairo_save(cr);
  cairo_rectangle(cr, l.map.origin_x_px, l.map.origin_y_px, l.map_width_px, l.map_height_px);
  cairo_set_source_rgb(cr, 0.985, 0.985, 0.985);
  cairo_fill_preserve(cr);
  cairo_clip(cr);
  DrawObstacles(cr, log, l.map);
  DrawProposals(cr, log, l.map, t0, duration);
  for (size_t k = 0; k < log.humans.size(); ++k) {
    DrawAgent(
        cr, log, log.samples.size(), l.map,
        [k](const Sample& s) -> const AgentSample& { return s.humans[k]; }, log.humans[k].radius_m,
        kHumanColour, 2.0);
  }
  DrawAgent(
      cr, log, robot_end, l.map, [](const Sample& s) -> const AgentSample& { return s.robot; },
      log.robot_radius_m, kRobotColour, 2.5);
  DrawStartGoal(cr, log, l.map);
  cairo_restore(cr);
  SetColour(cr, kText);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, l.map.origin_x_px, l.map.origin_y_px, l.map_width_px, l.map_height_px);
  cairo_stroke(cr);
  DrawUnderMap(cr, l, duration);

  // Time plots.
  Series speed;
  Series distance;
  double v_min = 0.0;
  double v_max = 0.1;
  double d_max = 0.0;
  for (const Sample& s : log.samples) {
    speed.t.push_back(s.time_s - t0);
    speed.y.push_back(s.robot.forward_speed_mps);
    v_min = std::min(v_min, s.robot.forward_speed_mps);
    v_max = std::max(v_max, s.robot.forward_speed_mps);
    const double d = ClosestSurfaceDistance(log, s);
    distance.t.push_back(s.time_s - t0);
    distance.y.push_back(d);
    if (std::isfinite(d)) d_max = std::max(d_max, d);
  }
  const double t_max = std::max(duration, 1.0);
  const double arrival_t = arrival < log.samples.size() ? log.samples[arrival].time_s - t0
                                                        : std::numeric_limits<double>::quiet_NaN();
  const double v_step = NiceStep(v_max - v_min, 4);
  const double v_lo = v_min < 0.0 ? std::floor(v_min / v_step) * v_step : 0.0;
  DrawPlot(cr, l.plot_x_px, l.speed_plot_y_px, l.plot_width_px, kPlotHeightPx, t_max, v_lo,
           std::ceil(v_max * 1.05 / v_step) * v_step, speed, kRobotColour,
           "robot speed (m/s, negative = backward)", {{0.0, ""}}, arrival_t);
  // Far-away humans would flatten the interesting part; the plot shows up to 5 m.
  const double d_top = std::clamp(d_max * 1.05, 1.5, 5.0);
  const double d_step = NiceStep(d_top, 4);
  DrawPlot(cr, l.plot_x_px, l.distance_plot_y_px, l.plot_width_px, kPlotHeightPx, t_max, 0.0,
           std::ceil(d_top / d_step) * d_step, distance, kHumanColour,
           "closest human, surface distance (m)",
           {{0.45, "intimate < 0.45 m"}, {1.2, "personal < 1.2 m"}, {3.6, "social < 3.6 m"}},
           arrival_t);
}

}  // namespace

Vec2 MapPointToPixel(const RunLog& log, Vec2 point_in_map) {
  const Layout layout = MakeLayout(log);
  return {layout.map.X(point_in_map.x), layout.map.Y(point_in_map.y)};
}

bool RenderRun(const RunLog& log, const std::string& svg_path, const std::string& png_path,
               std::string* error) {
  CheckRunLog(log);
  const Layout layout = MakeLayout(log);
  const int width_px = static_cast<int>(kPageWidthPx);
  const int height_px = static_cast<int>(layout.height_px);

  cairo_surface_t* svg = cairo_svg_surface_create(svg_path.c_str(), width_px, height_px);
  // Pixels rather than Cairo's default points, so the SVG opens at the PNG's size.
  cairo_svg_surface_set_document_unit(svg, CAIRO_SVG_UNIT_PX);
  cairo_t* cr = cairo_create(svg);
  Draw(cr, log, layout);
  cairo_destroy(cr);
  cairo_surface_finish(svg);
  const cairo_status_t svg_status = cairo_surface_status(svg);
  cairo_surface_destroy(svg);
  if (svg_status != CAIRO_STATUS_SUCCESS) {
    *error = "cannot write " + svg_path + ": " + cairo_status_to_string(svg_status);
    return false;
  }

  cairo_surface_t* png = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_px, height_px);
  cr = cairo_create(png);
  Draw(cr, log, layout);
  cairo_destroy(cr);
  const cairo_status_t png_status = cairo_surface_write_to_png(png, png_path.c_str());
  cairo_surface_destroy(png);
  if (png_status != CAIRO_STATUS_SUCCESS) {
    *error = "cannot write " + png_path + ": " + cairo_status_to_string(png_status);
    return false;
  }
  return true;
}

}  // namespace coopnav::report
