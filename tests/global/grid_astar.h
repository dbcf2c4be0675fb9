// The oracle: a plain 8-connected grid A* on the costmap, written independently of OMPL. Edge
// cost = length * (1 + w * (mean normalised cost of the two cells)); diagonal moves only when both
// orthogonal neighbours are free (no corner cutting), so every A* edge is a valid segment.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

#include "global/costmap.h"

namespace coopnav::global::testing {

struct AStarResult {
  bool found = false;
  std::vector<Vec2> path;  // start, cell centres..., goal
  size_t expanded = 0;
};

inline AStarResult GridAStar(const Costmap& map, Vec2 start, Vec2 goal, double cost_weight) {
  AStarResult result;
  int sx, sy, gx, gy;
  if (!map.WorldToCell(start, sx, sy) || !map.WorldToCell(goal, gx, gy)) return result;
  const int w = map.width();
  const int h = map.height();
  const double res = map.resolution_m();
  auto free = [&](int x, int y) { return map.InBounds(x, y) && map.cost(x, y) < kInscribedCost; };
  if (!free(sx, sy) || !free(gx, gy)) return result;
  auto norm = [&](int x, int y) { return static_cast<double>(map.cost(x, y)) / kMaxNonLethalCost; };
  auto heuristic = [&](int x, int y) {
    const double dx = std::abs(x - gx), dy = std::abs(y - gy);
    return res * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
  };
  const size_t n = static_cast<size_t>(w) * h;
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  std::vector<bool> closed(n, false);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const int s = sy * w + sx;
  const int goal_index = gy * w + gx;
  g[s] = 0.0;
  open.push({heuristic(sx, sy), s});
  while (!open.empty()) {
    const int i = open.top().second;
    open.pop();
    if (closed[i]) continue;
    closed[i] = true;
    ++result.expanded;
    if (i == goal_index) break;
    const int x = i % w, y = i / w;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = x + dx, ny = y + dy;
        if (!free(nx, ny)) continue;
        if (dx != 0 && dy != 0 && (!free(x + dx, y) || !free(x, y + dy))) continue;
        const double len = res * ((dx != 0 && dy != 0) ? std::sqrt(2.0) : 1.0);
        const double step = len * (1.0 + cost_weight * 0.5 * (norm(x, y) + norm(nx, ny)));
        const int j = ny * w + nx;
        if (g[i] + step < g[j]) {
          g[j] = g[i] + step;
          parent[j] = i;
          open.push({g[j] + heuristic(nx, ny), j});
        }
      }
    }
  }
  if (!closed[goal_index]) return result;
  std::vector<Vec2> reversed{goal};
  for (int i = goal_index; i != -1; i = parent[i]) reversed.push_back(map.CellCenter(i % w, i / w));
  reversed.push_back(start);
  result.path.assign(reversed.rbegin(), reversed.rend());
  result.found = true;
  return result;
}

}  // namespace coopnav::global::testing
