#include "navigation_grid.hpp"

#include "geometry.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <utility>

namespace crowdsight::sim::detail {

namespace {
constexpr double kHeuristicWeight = 1.5;  // routes within 1.5x of the shortest (before string-pulling)
}  // namespace

void NavigationGrid::build(const Bounds& bounds, const std::vector<Obstacle>& obstacles, double inflate,
                           double cell) {
  cell_ = cell;
  origin_ = bounds.min;
  nx_ = std::max(1, static_cast<int>(std::ceil((bounds.max.x() - bounds.min.x()) / cell)));
  ny_ = std::max(1, static_cast<int>(std::ceil((bounds.max.y() - bounds.min.y()) / cell)));
  const std::size_t n = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  blocked_.assign(n, 0);
  for (int y = 0; y < ny_; ++y)
    for (int x = 0; x < nx_; ++x) {
      const Vec2 c = centre(y * nx_ + x);
      if (c.x() < bounds.min.x() + inflate || c.x() > bounds.max.x() - inflate ||
          c.y() < bounds.min.y() + inflate || c.y() > bounds.max.y() - inflate)
        blocked_[static_cast<std::size_t>(y * nx_ + x)] = 1;
    }
  // Each obstacle marks the cells of its inflated bounding box whose centre is too close.
  for (const Obstacle& o : obstacles) {
    const double r = o.bound_radius + inflate;
    const int x0 = std::max(0, static_cast<int>(std::floor((o.bound_center.x() - r - origin_.x()) / cell)));
    const int x1 =
        std::min(nx_ - 1, static_cast<int>(std::floor((o.bound_center.x() + r - origin_.x()) / cell)));
    const int y0 = std::max(0, static_cast<int>(std::floor((o.bound_center.y() - r - origin_.y()) / cell)));
    const int y1 =
        std::min(ny_ - 1, static_cast<int>(std::floor((o.bound_center.y() + r - origin_.y()) / cell)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const std::size_t i = static_cast<std::size_t>(y * nx_ + x);
        if (blocked_[i]) continue;
        if (surface_distance(o.shape, o.outline, centre(y * nx_ + x)) < inflate) blocked_[i] = 1;
      }
  }
  // A copy with a blocked border one cell wide, for line_of_sight().
  padded_.assign(static_cast<std::size_t>(nx_ + 2) * static_cast<std::size_t>(ny_ + 2), 1);
  for (int y = 0; y < ny_; ++y)
    for (int x = 0; x < nx_; ++x)
      padded_[static_cast<std::size_t>((y + 1) * (nx_ + 2) + x + 1)] =
          blocked_[static_cast<std::size_t>(y * nx_ + x)];
  // Connected components of the free cells (8-connected like A*, same corner rule).
  label_.assign(n, -1);
  int next = 0;
  std::vector<int> stack;
  for (std::size_t s = 0; s < n; ++s) {
    if (blocked_[s] || label_[s] >= 0) continue;
    label_[s] = next;
    stack.assign(1, static_cast<int>(s));
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      const int cx = c % nx_, cy = c / nx_;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (!dx && !dy) continue;
          const int x = cx + dx, y = cy + dy;
          if (x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
          const int j = y * nx_ + x;
          if (blocked_[static_cast<std::size_t>(j)] || label_[static_cast<std::size_t>(j)] >= 0) continue;
          if (dx && dy &&
              (blocked_[static_cast<std::size_t>(cy * nx_ + x)] ||
               blocked_[static_cast<std::size_t>(y * nx_ + cx)]))
            continue;
          label_[static_cast<std::size_t>(j)] = next;
          stack.push_back(j);
        }
    }
    ++next;
  }
  node_.assign(n, SearchNode{});
  stamp_ = 0;
}

int NavigationGrid::index_of(const Vec2& p) const {
  const int x = static_cast<int>(std::floor((p.x() - origin_.x()) / cell_));
  const int y = static_cast<int>(std::floor((p.y() - origin_.y()) / cell_));
  if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return -1;
  return y * nx_ + x;
}

Vec2 NavigationGrid::centre(int idx) const {
  return {origin_.x() + (idx % nx_ + 0.5) * cell_, origin_.y() + (idx / nx_ + 0.5) * cell_};
}

bool NavigationGrid::free(const Vec2& p) const {
  const int i = index_of(p);
  return i >= 0 && !blocked_[static_cast<std::size_t>(i)];
}

int NavigationGrid::nearest_free(const Vec2& p) const {
  const int i = index_of(p);
  if (i >= 0 && !blocked_[static_cast<std::size_t>(i)]) return i;
  // Rings of growing radius up to 1 m; the nearest centre wins (ties: lowest index, deterministic).
  const int px = static_cast<int>(std::floor((p.x() - origin_.x()) / cell_));
  const int py = static_cast<int>(std::floor((p.y() - origin_.y()) / cell_));
  const int max_ring = std::max(1, static_cast<int>(std::ceil(1.0 / cell_)));
  for (int ring = 1; ring <= max_ring; ++ring) {
    int best = -1;
    double best_d = 1e300;
    for (int y = py - ring; y <= py + ring; ++y)
      for (int x = px - ring; x <= px + ring; ++x) {
        if (std::max(std::abs(x - px), std::abs(y - py)) != ring) continue;
        if (x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
        const int j = y * nx_ + x;
        if (blocked_[static_cast<std::size_t>(j)]) continue;
        const double d = (centre(j) - p).squaredNorm();
        if (d < best_d) best_d = d, best = j;
      }
    if (best >= 0) return best;
  }
  return -1;
}

int NavigationGrid::component(const Vec2& p) const {
  const int i = nearest_free(p);
  return i < 0 ? -1 : label_[static_cast<std::size_t>(i)];
}

bool NavigationGrid::line_of_sight(const Vec2& a, const Vec2& b) const {
  // Grid traversal (Amanatides & Woo): every cell the segment passes through, in order.
  const double fx = (a.x() - origin_.x()) / cell_, fy = (a.y() - origin_.y()) / cell_;
  const double gx = (b.x() - origin_.x()) / cell_, gy = (b.y() - origin_.y()) / cell_;
  int x = static_cast<int>(std::floor(fx)), y = static_cast<int>(std::floor(fy));
  const int tx = static_cast<int>(std::floor(gx)), ty = static_cast<int>(std::floor(gy));
  const double dx = gx - fx, dy = gy - fy;
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  const double inf = 1e300;
  const double ddx = dx != 0 ? std::fabs(1.0 / dx) : inf, ddy = dy != 0 ? std::fabs(1.0 / dy) : inf;
  double nx = dx != 0 ? (dx > 0 ? (x + 1 - fx) : (fx - x)) * ddx : inf;
  double ny = dy != 0 ? (dy > 0 ? (y + 1 - fy) : (fy - y)) * ddy : inf;
  bool leaving = true;  // still inside the blocked zone around the start
  const int max_cells = std::abs(tx - x) + std::abs(ty - y) + 1;
  if (std::min(x, tx) >= 0 && std::max(x, tx) < nx_ && std::min(y, ty) >= 0 && std::max(y, ty) < ny_) {
    // Both ends in the grid: every cell visited is in the padded copy (the traversal moves
    // monotonically towards the end and overshoots it by at most one cell per axis), so no bounds
    // tests; the index follows the steps.
    const int w = nx_ + 2;
    std::size_t i = static_cast<std::size_t>((y + 1) * w + (x + 1));
    const std::size_t target = static_cast<std::size_t>((ty + 1) * w + (tx + 1));
    const std::ptrdiff_t step_x = sx, step_y = static_cast<std::ptrdiff_t>(sy) * w;
    // The same step as below, by selects (the axis alternates unpredictably along a slanted line).
    auto advance = [&] {
      const bool along_x = nx < ny;
      const double nx1 = nx + ddx, ny1 = ny + ddy;
      nx = along_x ? nx1 : nx;
      ny = along_x ? ny : ny1;
      i += static_cast<std::size_t>(along_x ? step_x : step_y);
    };
    // The loop below in two phases (the same cells, the same answer): the blocked cells at the
    // start, then the rest, which must all be free.
    int c = 0;
    for (; c < max_cells && padded_[i]; ++c) {
      if (i == target) return false;  // never left the blocked zone
      advance();
    }
    if (c == max_cells) return false;  // every cell visited blocked
    for (; c < max_cells; ++c) {
      if (padded_[i]) return false;
      if (i == target) return true;
      advance();
    }
    return true;
  }
  for (int c = 0; c < max_cells; ++c) {
    const bool blocked =
        x < 0 || y < 0 || x >= nx_ || y >= ny_ || blocked_[static_cast<std::size_t>(y * nx_ + x)];
    if (!blocked)
      leaving = false;
    else if (!leaving)
      return false;
    if (x == tx && y == ty) break;
    if (nx < ny) {
      nx += ddx;
      x += sx;
    } else {
      ny += ddy;
      y += sy;
    }
  }
  return !leaving;
}

bool NavigationGrid::plan(const Vec2& start, const Vec2& goal, std::vector<Vec2>& route) {
  route.clear();
  const int s = nearest_free(start), t = nearest_free(goal);
  if (s < 0 || t < 0 || label_[static_cast<std::size_t>(s)] != label_[static_cast<std::size_t>(t)])
    return false;
  if (line_of_sight(start, goal)) {
    route.push_back(goal);
    return true;
  }
  // A node is open in this search when its mark is 2 stamp_, closed when 2 stamp_ + 1 (older marks:
  // not seen yet).
  if (++stamp_ >= 0x7fffffffu) {  // about to wrap: clear the marks once
    for (SearchNode& nd : node_) nd.mark = 0;
    stamp_ = 1;
  }
  const std::uint32_t open_mark = 2 * stamp_, closed_mark = open_mark + 1;
  SearchNode* const node = node_.data();
  const int tx = t % nx_, ty = t / nx_;
  auto h = [&](int x, int y) {
    const int dx = std::abs(x - tx), dy = std::abs(y - ty);
    // Weighted A* (x kHeuristicWeight): far fewer expansions; string-pulling removes the detours.
    return static_cast<float>(kHeuristicWeight *
                              (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy)));
  };
  // Open list: a binary min-heap on (f, cell), ties broken by cell index (deterministic); the same
  // std::push_heap / std::pop_heap a std::priority_queue does, on a buffer kept between searches.
  // An entry is one integer, f's bits above the cell's: f >= +0 is finite, and such floats order
  // like their bit patterns, so the integers order exactly like the (f, cell) pairs (cheaper compares).
  std::vector<std::uint64_t>& open = open_;
  open.clear();
  const std::greater<std::uint64_t> later;
  auto push = [&](float f, int cell) {
    open.push_back(static_cast<std::uint64_t>(std::bit_cast<std::uint32_t>(f)) << 32 |
                   static_cast<std::uint32_t>(cell));
    std::push_heap(open.begin(), open.end(), later);
  };
  node[s] = {0.0f, -1, open_mark};
  push(h(s % nx_, s / nx_), s);
  constexpr float kDiag = 1.41421356f;
  bool found = false;
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), later);
    const int c = static_cast<int>(open.back() & 0xffffffffu);
    open.pop_back();
    if (node[c].mark == closed_mark) continue;
    node[c].mark = closed_mark;
    if (c == t) {
      found = true;
      break;
    }
    const int cx = c % nx_, cy = c / nx_;
    const float gc = node[c].g;
    // Blocked tests on the padded copy (its border is blocked): no bounds tests per neighbour.
    const std::ptrdiff_t pw = nx_ + 2;
    const std::uint8_t* pc = padded_.data() + (cy + 1) * pw + (cx + 1);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        if (pc[dy * pw + dx]) continue;  // blocked or outside the grid
        const int x = cx + dx, y = cy + dy;
        const int j = y * nx_ + x;
        SearchNode& nj = node[j];
        if (nj.mark == closed_mark) continue;
        if (dx && dy && (pc[dx] || pc[dy * pw])) continue;  // no corner cutting
        const float g = gc + (dx && dy ? kDiag : 1.0f);
        if (nj.mark == open_mark && g >= nj.g) continue;
        nj = {g, c, open_mark};
        push(g + h(x, y), j);
      }
  }
  if (!found) return false;
  cells_.clear();
  for (int c = t; c >= 0; c = node[c].parent) cells_.push_back(c);
  std::reverse(cells_.begin(), cells_.end());
  // String-pulling: from the anchor, keep the furthest cell centre still in sight.
  Vec2 anchor = start;
  std::size_t k = 1;
  while (k < cells_.size()) {
    // The goal in sight ends the route (tested before the scan below, whose result it would discard).
    if (line_of_sight(anchor, goal)) break;
    std::size_t last = k;
    while (last + 1 < cells_.size() && line_of_sight(anchor, centre(cells_[last + 1]))) ++last;
    anchor = centre(cells_[last]);
    route.push_back(anchor);
    k = last + 1;
  }
  route.push_back(goal);
  return true;
}

}  // namespace crowdsight::sim::detail
