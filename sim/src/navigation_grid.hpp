// Global routes for walkers (private to sim/): an occupancy grid over the static obstacles, inflated
// by the walker's radius plus a clearance, with 8-connected A* (octile heuristic, no corner
// cutting) and string-pulling so that a route is a short list of corner points ending at the goal.
// Built once per world; a route is planned once per goal (World re-plans on a new goal, or when a
// walker pushed off its route loses sight of the next route point).
#pragma once

#include <crowdsight/sim/world.hpp>

#include <cstdint>
#include <utility>
#include <vector>

namespace crowdsight::sim::detail {

class NavigationGrid {
 public:
  /// Cells of `cell` m over `bounds`; a cell is blocked when its centre lies closer than
  /// `inflate` m to an obstacle's surface (or inside it) or to the bounds.
  void build(const Bounds& bounds, const std::vector<Obstacle>& obstacles, double inflate, double cell);

  bool empty() const { return nx_ == 0; }
  /// The point's cell is free.
  bool free(const Vec2& p) const;
  /// Connected-component label of the free cell nearest to p (within 1 m), or -1.
  int component(const Vec2& p) const;
  /// Every sample along the segment (one per cell length) is free, ignoring blocked samples at the
  /// very start (a walker brushing a wall stands inside the inflated zone).
  bool line_of_sight(const Vec2& a, const Vec2& b) const;
  /// Route from start to goal: corner points after string-pulling, the last one = goal. False when
  /// the goal is not reachable (then `route` is left empty).
  bool plan(const Vec2& start, const Vec2& goal, std::vector<Vec2>& route);

  double cell() const { return cell_; }

 private:
  int index_of(const Vec2& p) const;  // -1 outside
  Vec2 centre(int idx) const;
  int nearest_free(const Vec2& p) const;

  Vec2 origin_ = Vec2::Zero();
  double cell_ = 0.1;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint8_t> blocked_;
  std::vector<std::uint8_t> padded_;  // blocked_ with a blocked border one cell wide
  std::vector<int> label_;
  // A* scratch (stamped so that nothing is cleared between searches), one record per cell so that an
  // expansion touches one cache line per neighbour instead of one per array.
  struct SearchNode {
    float g = 0.0f;          // cost from the start
    int parent = -1;         // cell, -1 = the start
    std::uint32_t mark = 0;  // 2 stamp_: open in this search, 2 stamp_ + 1: closed; else unseen
  };
  std::vector<SearchNode> node_;
  std::uint32_t stamp_ = 0;
  std::vector<int> cells_;
  std::vector<std::uint64_t> open_;  // (f bits << 32 | cell), see plan()
};

}  // namespace crowdsight::sim::detail
