// bench_perception: per-scan map update, track filtering and obstacle lookup costs, and the
// measurement behind the choice of a 2-D distance transform over DynamicEDT3D.
//
//   BM_ScanUpdate/720        720-beam scan in a 20 x 20 m map at 0.05 m: people removed,
//                            OctoMap insert, local 8 x 8 m obstacle field rebuilt (target <= 5 ms)
//   BM_ScanUpdateFirstLap/720  the same while the map is new (every cell seen the first time)
//   BM_ScanInsertOnly/720    the OctoMap part alone
//   BM_LocalField_EDT2D      rasterise the 8 x 8 m window (octree + static map) + exact 2-D EDT
//   BM_LocalField_DynamicEDT3D_Window   DynamicEDT3D built on the same window (octree only)
//   BM_DynamicEDT3D_IncrementalWholeMap scan insert with change detection + DynamicEDT3D update
//                            over the whole 20 x 20 m map (the alternative to rebuilding a window)
//   BM_InsertPlus{EDT2D,DynamicEDT3D}_FirstLap  the two field choices while the map is new
//   BM_TrackFilter50Humans   one 100 Hz tracker message with 50 people
//   BM_ObstacleLookupPerPose nearest-obstacle distance and direction for one band pose
#include <benchmark/benchmark.h>
#include <dynamicEDT3D/dynamicEDTOctomap.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "perception_bridge/perception_bridge.h"
#include "tests/perception_bridge/scan_sim.h"

namespace coopnav::perception {
namespace {

using testing::World;

// 20 x 20 m room with walls, mapped furniture, unmapped boxes and five standing people.
struct Scenario {
  World world;
  OccupancyGridMsg grid;
  std::vector<Pose2D> poses;
  std::vector<LaserScanMsg> scans;
  TrackedHumansMsg humans;

  explicit Scenario(int beams, int n_scans = 100) {
    const double L = 20.0;
    world.segments = {{{0, 0}, {L, 0}}, {{L, 0}, {L, L}}, {{L, L}, {0, L}}, {{0, L}, {0, 0}}};
    world.AddBox(4, 4, 6, 5);        // mapped
    world.AddBox(14, 12, 15, 16);    // mapped
    world.AddBox(9, 14, 9.5, 14.5);  // unmapped
    world.AddBox(12, 6, 12.6, 6.4);  // unmapped
    grid.resolution_m = 0.05f;
    grid.width = grid.height = 400;
    grid.data.assign(400 * 400, 0);
    for (uint32_t iy = 0; iy < 400; ++iy) {
      for (uint32_t ix = 0; ix < 400; ++ix) {
        const double x = (ix + 0.5) * 0.05, y = (iy + 0.5) * 0.05;
        const bool wall = x < 0.05 || y < 0.05 || x > L - 0.05 || y > L - 0.05 ||
                          (x > 4 && x < 6 && y > 4 && y < 5) ||
                          (x > 14 && x < 15 && y > 12 && y < 16);
        grid.data[iy * 400 + ix] = wall ? 100 : 0;
      }
    }
    humans.header.stamp = Time::FromSeconds(1.0);
    const Vec2 people[] = {{8, 8}, {10, 11}, {6, 13}, {13, 9}, {16, 5}};
    for (uint64_t i = 0; i < 5; ++i) {
      world.circles.push_back({people[i], 0.3});
      HumanTrack h;
      h.id = i + 1;
      h.pose = {people[i].x, people[i].y, 0.0};
      humans.humans.push_back(h);
    }
    // The robot drives a 4 m circle round the middle at 0.5 m/s, scans at 10 Hz.
    for (int k = 0; k < n_scans; ++k) {
      const double a = 0.0125 * k * 2 * std::numbers::pi;
      poses.push_back({10 + 4 * std::cos(a), 10 + 4 * std::sin(a), a + std::numbers::pi / 2});
      scans.push_back(
          testing::SimulateScan(poses.back(), world, beams, Time::FromSeconds(1.0 + 0.1 * k)));
    }
  }
};

OdometryMsg Odom(Time t, Pose2D p) {
  OdometryMsg o;
  o.header.stamp = t;
  o.pose = p;
  return o;
}

void BM_ScanUpdate(benchmark::State& state) {
  Scenario sc(static_cast<int>(state.range(0)));
  PerceptionBridge bridge(PerceptionOptions{});
  bridge.OnStaticMap(sc.grid);
  for (size_t k = 0; k < sc.poses.size(); ++k)
    bridge.OnOdometry(Odom(sc.scans[k].header.stamp, sc.poses[k]));
  bridge.OnTrackedHumans(sc.humans);
  // One lap first: the steady state of a robot in a known room (first sightings cost more).
  for (const auto& scan : sc.scans) bridge.OnScan(scan);
  size_t k = 0;
  for (auto _ : state) {
    const ScanInsertResult r = bridge.OnScan(sc.scans[k++ % sc.scans.size()]);
    benchmark::DoNotOptimize(r);
  }
  state.counters["obstacle_points"] =
      static_cast<double>(bridge.local_obstacles().points_in_map().size());
}
BENCHMARK(BM_ScanUpdate)
    ->Arg(720)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// The same scans into a fresh map, lap after lap: every cell is seen for the first time once
// per lap (a robot entering unknown space).
void BM_ScanUpdateFirstLap(benchmark::State& state) {
  Scenario sc(static_cast<int>(state.range(0)));
  std::unique_ptr<PerceptionBridge> bridge;
  size_t k = 0;
  for (auto _ : state) {
    if (k % sc.scans.size() == 0) {
      state.PauseTiming();
      bridge = std::make_unique<PerceptionBridge>(PerceptionOptions{});
      bridge->OnStaticMap(sc.grid);
      for (size_t i = 0; i < sc.poses.size(); ++i) {
        bridge->OnOdometry(Odom(sc.scans[i].header.stamp, sc.poses[i]));
      }
      bridge->OnTrackedHumans(sc.humans);
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(bridge->OnScan(sc.scans[k++ % sc.scans.size()]));
  }
}
BENCHMARK(BM_ScanUpdateFirstLap)
    ->Arg(720)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

void BM_ScanInsertOnly(benchmark::State& state) {
  Scenario sc(static_cast<int>(state.range(0)));
  ObstacleMap map(ObstacleMapOptions{});
  map.SetStaticMap(sc.grid);
  TrackFilter filter(TrackFilterOptions{});
  filter.Update(sc.humans, std::nullopt);
  for (size_t w = 0; w < sc.scans.size(); ++w)
    map.InsertScan(sc.scans[w], sc.poses[w], filter.tracks());
  size_t k = 0;
  for (auto _ : state) {
    const size_t i = k++ % sc.scans.size();
    benchmark::DoNotOptimize(map.InsertScan(sc.scans[i], sc.poses[i], filter.tracks()));
  }
}
BENCHMARK(BM_ScanInsertOnly)
    ->Arg(720)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

struct FilledMap {
  Scenario sc{720};
  ObstacleMap map{ObstacleMapOptions{}};
  FilledMap() {
    map.SetStaticMap(sc.grid);
    for (size_t k = 0; k < sc.scans.size(); ++k) map.InsertScan(sc.scans[k], sc.poses[k], {});
  }
};

void BM_LocalField_EDT2D(benchmark::State& state) {
  FilledMap f;
  LocalObstacles local;
  size_t k = 0;
  for (auto _ : state) {
    local.Build(f.map, f.sc.poses[k++ % f.sc.poses.size()].Position(), 4.0, Time{});
    benchmark::DoNotOptimize(local.points_in_map().data());
  }
}
BENCHMARK(BM_LocalField_EDT2D)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

void BM_LocalField_DynamicEDT3D_Window(benchmark::State& state) {
  FilledMap f;
  const double z = f.map.plane_z_m();
  size_t k = 0;
  for (auto _ : state) {
    const Vec2 c = f.sc.poses[k++ % f.sc.poses.size()].Position();
    DynamicEDTOctomap edt(2.0f, &f.map.mutable_octree(),
                          octomap::point3d(static_cast<float>(c.x - 4), static_cast<float>(c.y - 4),
                                           static_cast<float>(z)),
                          octomap::point3d(static_cast<float>(c.x + 4), static_cast<float>(c.y + 4),
                                           static_cast<float>(z)),
                          false);
    edt.update();
    benchmark::DoNotOptimize(edt.getDistance(
        octomap::point3d(static_cast<float>(c.x), static_cast<float>(c.y), static_cast<float>(z))));
  }
}
BENCHMARK(BM_LocalField_DynamicEDT3D_Window)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

void BM_DynamicEDT3D_IncrementalWholeMap(benchmark::State& state) {
  FilledMap f;
  const float z = static_cast<float>(f.map.plane_z_m());
  DynamicEDTOctomap edt(2.0f, &f.map.mutable_octree(), octomap::point3d(0.0f, 0.0f, z),
                        octomap::point3d(20.0f, 20.0f, z), false);  // enables change detection
  edt.update();
  size_t k = 0;
  for (auto _ : state) {
    const size_t i = k++ % f.sc.scans.size();
    f.map.InsertScan(f.sc.scans[i], f.sc.poses[i], {});
    edt.update();
    benchmark::DoNotOptimize(edt.getDistance(octomap::point3d(10.0f, 10.0f, z)));
  }
}
BENCHMARK(BM_DynamicEDT3D_IncrementalWholeMap)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// Scan insert + 2-D window field vs scan insert (with change detection) + DynamicEDT3D
// incremental update, both while the map is new (lap after lap into a fresh map).
void BM_InsertPlusEDT2D_FirstLap(benchmark::State& state) {
  Scenario sc(720);
  std::unique_ptr<ObstacleMap> map;
  LocalObstacles local;
  size_t k = 0;
  for (auto _ : state) {
    const size_t i = k++ % sc.scans.size();
    if (i == 0) {
      state.PauseTiming();
      map = std::make_unique<ObstacleMap>(ObstacleMapOptions{});
      map->SetStaticMap(sc.grid);
      state.ResumeTiming();
    }
    map->InsertScan(sc.scans[i], sc.poses[i], {});
    local.Build(*map, sc.poses[i].Position(), 4.0, Time{});
    benchmark::DoNotOptimize(local.points_in_map().data());
  }
}
BENCHMARK(BM_InsertPlusEDT2D_FirstLap)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

void BM_InsertPlusDynamicEDT3D_FirstLap(benchmark::State& state) {
  Scenario sc(720);
  std::unique_ptr<ObstacleMap> map;
  std::unique_ptr<DynamicEDTOctomap> edt;
  size_t k = 0;
  for (auto _ : state) {
    const size_t i = k++ % sc.scans.size();
    const float z = 0.025f;
    if (i == 0) {
      state.PauseTiming();
      edt.reset();
      map = std::make_unique<ObstacleMap>(ObstacleMapOptions{});
      map->SetStaticMap(sc.grid);
      edt = std::make_unique<DynamicEDTOctomap>(2.0f, &map->mutable_octree(),
                                                octomap::point3d(0.0f, 0.0f, z),
                                                octomap::point3d(20.0f, 20.0f, z), false);
      state.ResumeTiming();
    }
    map->InsertScan(sc.scans[i], sc.poses[i], {});
    edt->update();
    benchmark::DoNotOptimize(edt->getDistance(octomap::point3d(10.0f, 10.0f, z)));
  }
}
BENCHMARK(BM_InsertPlusDynamicEDT3D_FirstLap)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

void BM_TrackFilter50Humans(benchmark::State& state) {
  TrackFilterOptions o;
  o.max_humans = 64;
  TrackFilter filter(o);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.01);
  TrackedHumansMsg m;
  m.humans.resize(50);
  int64_t step = 0;
  for (auto _ : state) {
    const double t = 1.0 + 0.01 * static_cast<double>(step++);  // 100 Hz
    state.PauseTiming();
    m.header.stamp = Time::FromSeconds(t);
    for (uint64_t i = 0; i < 50; ++i) {
      HumanTrack& h = m.humans[i];
      h.id = i;
      const double a = 0.3 * t + 0.1 * static_cast<double>(i);
      h.pose = {10 + (1 + 0.1 * static_cast<double>(i)) * std::cos(a) + noise(rng),
                10 + (1 + 0.1 * static_cast<double>(i)) * std::sin(a) + noise(rng), a};
    }
    state.ResumeTiming();
    benchmark::DoNotOptimize(filter.Update(m, Pose2D{0, 0, 0}));
  }
  state.SetItemsProcessed(state.iterations() * 50);
}
BENCHMARK(BM_TrackFilter50Humans)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

void BM_ObstacleLookupPerPose(benchmark::State& state) {
  FilledMap f;
  LocalObstacles local;
  local.Build(f.map, {10.0, 6.0}, 4.0, Time{});
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  std::vector<Vec2> poses(4096);
  for (auto& p : poses) p = {10.0 + u(rng), 6.0 + u(rng)};
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(local.Nearest(poses[k++ & 4095]));
  }
}
BENCHMARK(BM_ObstacleLookupPerPose)
    ->Unit(benchmark::kNanosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace coopnav::perception

BENCHMARK_MAIN();
