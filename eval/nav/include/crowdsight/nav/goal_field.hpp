// Navigation function over a prior map (the global route): grid Dijkstra distance to the goal around
// the static obstacles the robot knows from its map. The local planner's progress term uses it instead
// of the straight-line distance, so that walls between the robot and its goal are no dead end.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace crowdsight::nav {

class GoalField {
 public:
  /// `blocked` is row-major (row 0 = lowest y), width x height cells of `resolution` m whose lower-left
  /// corner is `origin`; a blocked cell is one the robot's centre cannot occupy (obstacles inflated by the
  /// robot's radius). 8-connected Dijkstra from the goal's cell over free cells; blocked cells then get
  /// their nearest free neighbour's value plus the distance into the obstacle, so the field is finite
  /// wherever the robot may stand (unreachable free cells keep +infinity).
  void build(const std::vector<std::uint8_t>& blocked, int width, int height, double resolution,
             const Eigen::Vector2d& origin, const Eigen::Vector2d& goal);
  /// Bilinear interpolation of the cell-centre values (m); outside the grid: the border value plus the
  /// distance to the grid.
  double distance(const Eigen::Vector2d& p) const;
  bool empty() const { return d_.empty(); }

 private:
  double at(int c, int r) const;
  std::vector<double> d_;
  int w_ = 0, h_ = 0;
  double res_ = 0.1;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
};

}  // namespace crowdsight::nav
