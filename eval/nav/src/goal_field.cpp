#include <crowdsight/nav/goal_field.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace crowdsight::nav {

void GoalField::build(const std::vector<std::uint8_t>& blocked, int width, int height, double resolution,
                      const Eigen::Vector2d& origin, const Eigen::Vector2d& goal) {
  w_ = width, h_ = height, res_ = resolution, origin_ = origin;
  const double inf = std::numeric_limits<double>::infinity();
  const std::size_t n = static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_);
  d_.assign(n, inf);
  if (n == 0 || blocked.size() != n) return;
  const int gc = std::clamp(static_cast<int>(std::floor((goal.x() - origin.x()) / res_)), 0, w_ - 1);
  const int gr = std::clamp(static_cast<int>(std::floor((goal.y() - origin.y()) / res_)), 0, h_ - 1);
  const std::size_t g = static_cast<std::size_t>(gr) * w_ + gc;
  const Eigen::Vector2d gcentre = origin + Eigen::Vector2d(gc + 0.5, gr + 0.5) * res_;
  const double diag = std::sqrt(2.0) * res_;
  // Calls f(j, step) for the 8 neighbours j of cell i inside the grid, step their centre distance (m).
  auto neighbours = [&](std::size_t i, auto&& f) {
    const int dc[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dr[8] = {0, 0, 1, -1, 1, -1, 1, -1};
    const int c = static_cast<int>(i % w_), r = static_cast<int>(i / w_);
    for (int k = 0; k < 8; ++k) {
      const int nc = c + dc[k], nr = r + dr[k];
      if (nc < 0 || nr < 0 || nc >= w_ || nr >= h_) continue;
      f(static_cast<std::size_t>(nr) * w_ + nc, k < 4 ? res_ : diag);
    }
  };
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  // Dijkstra from the queued cells over the cells that are blocked (into_blocked) or free.
  auto spread = [&](bool into_blocked) {
    while (!q.empty()) {
      const double dist = q.top().first;  // not a structured binding: clang 14 cannot capture those
      const std::size_t i = q.top().second;
      q.pop();
      if (dist > d_[i]) continue;
      neighbours(i, [&](std::size_t j, double step) {
        if ((blocked[j] != 0) != into_blocked) return;
        if (const double nd = dist + step; nd < d_[j]) d_[j] = nd, q.push({nd, j});
      });
    }
  };
  // Free cells from the goal (the goal's own cell is a source even when blocked).
  d_[g] = (gcentre - goal).norm();
  q.push({d_[g], g});
  spread(false);
  // Blocked cells: from their reached neighbours, outwards into the obstacles.
  for (std::size_t i = 0; i < n; ++i)
    if (blocked[i] && d_[i] < inf) q.push({d_[i], i});
  for (std::size_t i = 0; i < n; ++i) {
    if (!blocked[i] || d_[i] < inf) continue;
    neighbours(i, [&](std::size_t j, double step) {
      if (!blocked[j] && d_[j] < inf) d_[i] = std::min(d_[i], d_[j] + step);
    });
    if (d_[i] < inf) q.push({d_[i], i});
  }
  spread(true);
}

double GoalField::at(int c, int r) const {
  c = std::clamp(c, 0, w_ - 1), r = std::clamp(r, 0, h_ - 1);
  return d_[static_cast<std::size_t>(r) * w_ + c];
}

double GoalField::distance(const Eigen::Vector2d& p) const {
  if (d_.empty()) return 0.0;
  const double fx = (p.x() - origin_.x()) / res_ - 0.5, fy = (p.y() - origin_.y()) / res_ - 0.5;
  const double cx = std::clamp(fx, 0.0, w_ - 1.0), cy = std::clamp(fy, 0.0, h_ - 1.0);
  const int c0 = static_cast<int>(std::floor(cx)), r0 = static_cast<int>(std::floor(cy));
  const double tx = cx - c0, ty = cy - r0;
  const double a = at(c0, r0), b = at(c0 + 1, r0), c = at(c0, r0 + 1), d = at(c0 + 1, r0 + 1);
  double v;
  if (std::isfinite(a) && std::isfinite(b) && std::isfinite(c) && std::isfinite(d))
    v = (1 - ty) * ((1 - tx) * a + tx * b) + ty * ((1 - tx) * c + tx * d);
  else
    v = std::min({a, b, c, d});
  return v + std::hypot((fx - cx) * res_, (fy - cy) * res_);
}

}  // namespace crowdsight::nav
