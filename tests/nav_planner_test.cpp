// The local planner of the closed-loop benchmark (eval/nav, issue 12) on hand-made cases: a wall
// straight ahead, a person crossing, a goal behind the robot, a costmap layer, the goal reached.
#include <crowdsight/nav/planner.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace crowdsight;
using nav::Vec2;

namespace {

/// Points every 2 cm on the segment a-b.
std::vector<Vec2> segment(Vec2 a, Vec2 b) {
  std::vector<Vec2> out;
  const int n = static_cast<int>(std::ceil((b - a).norm() / 0.02));
  for (int i = 0; i <= n; ++i) out.push_back(a + (b - a) * (static_cast<double>(i) / n));
  return out;
}

/// The sim's unicycle (sim/world.hpp) at dt = 0.05, a command held for one control period (0.1 s).
struct Body {
  predictor::Pose2 pose;
  double v = 0, w = 0;
  void apply(const nav::Command& c, const nav::PlannerDef& d) {
    for (int s = 0; s < 2; ++s) {
      const double dt = 0.05;
      v += std::clamp(std::clamp(c.v, 0.0, d.v_max) - v, -d.accel_max * dt, d.accel_max * dt);
      w +=
          std::clamp(std::clamp(c.omega, -d.omega_max, d.omega_max) - w, -d.alpha_max * dt, d.alpha_max * dt);
      const double mid = pose.yaw + 0.5 * w * dt;
      pose.x += v * std::cos(mid) * dt;
      pose.y += v * std::sin(mid) * dt;
      pose.yaw += w * dt;
    }
  }
  Vec2 xy() const { return {pose.x, pose.y}; }
};

double min_distance(const Vec2& p, const std::vector<Vec2>& pts) {
  double best = 1e9;
  for (const auto& q : pts) best = std::min(best, (p - q).norm());
  return best;
}

nav::PlannerInput input(const Body& b, Vec2 goal, const std::vector<Vec2>& returns,
                        const std::vector<predictor::Track>& people = {}) {
  nav::PlannerInput in;
  in.pose = b.pose;
  in.v = b.v;
  in.omega = b.w;
  in.goal = goal;
  in.returns = returns;
  in.people = people;
  return in;
}

}  // namespace

TEST(NavPlanner, WallStraightAheadIsNotDrivenInto) {
  const nav::PlannerDef def;
  nav::Planner planner(def);
  const auto wall = segment({1.0, -1.5}, {1.0, 1.5});
  Body b;
  b.v = 1.0;  // already at full speed, 0.75 m from the wall's face
  const auto cmd = planner.plan(input(b, {4.0, 0.0}, wall));
  // Driving straight on at 1 m/s hits the wall at ~0.7 s, before the robot could stop: inadmissible.
  for (const auto& r : planner.rollouts()) {
    if (std::fabs(r.omega) < 1e-9 && r.v > 0.8) {
      EXPECT_FALSE(r.admissible) << r.v;
    }
  }
  // Whatever it picks (an admissible rollout, or the brake-hard fallback), it brakes.
  if (cmd.chosen >= 0) {
    EXPECT_TRUE(planner.rollouts()[static_cast<std::size_t>(cmd.chosen)].admissible);
  }
  EXPECT_LT(cmd.v, 1.0);
  // Closed loop for 15 s along the route round the wall (a straight-line goal distance would leave the
  // robot in the wall's dead end): never touches the wall, ends up past it.
  nav::GoalField route;
  std::vector<std::uint8_t> blocked(100 * 100, 0);
  for (int r = 0; r < 100; ++r)
    for (int c = 0; c < 100; ++c)
      blocked[static_cast<std::size_t>(r * 100 + c)] =
          min_distance({-5.0 + (c + 0.5) * 0.1, -5.0 + (r + 0.5) * 0.1}, wall) < def.robot_radius + 0.05;
  route.build(blocked, 100, 100, 0.1, {-5.0, -5.0}, {4.0, 0.0});
  double closest = 1e9;
  for (int k = 0; k < 150; ++k) {
    auto in = input(b, {4.0, 0.0}, wall);
    in.route = &route;
    b.apply(planner.plan(in), def);
    closest = std::min(closest, min_distance(b.xy(), wall) - def.robot_radius);
  }
  EXPECT_GT(closest, 0.0);
  EXPECT_GT(b.pose.x, 1.0) << "went round the wall";
}

TEST(NavPlanner, PersonCrossingIsLetPastOrAvoided) {
  const nav::PlannerDef def;
  nav::Planner planner(def);
  // The robot drives +x at 1 m/s; a person walks up from (2, -2) at 1 m/s: both reach (2, 0) at t = 2 s.
  Body b;
  b.v = 1.0;
  predictor::Track person{1, Vec2(2.0, -2.0), Vec2(0.0, 1.0)};
  const auto free_cmd = planner.plan(input(b, {6.0, 0.0}, {}));
  EXPECT_NEAR(free_cmd.v, 1.0, 1e-9);  // nothing around: full speed straight on
  EXPECT_NEAR(free_cmd.omega, 0.0, 1e-9);
  const auto cmd = planner.plan(input(b, {6.0, 0.0}, {}, {person}));
  ASSERT_GE(cmd.chosen, 0);
  EXPECT_GT(planner.rollouts()[static_cast<std::size_t>(cmd.chosen)].min_people_gap, 0.0);
  EXPECT_TRUE(cmd.v < free_cmd.v || std::fabs(cmd.omega) > 1e-9);
  // Closed loop with the person walking on: no contact.
  double min_gap = 1e9;
  for (int k = 0; k < 80; ++k) {
    const double t = 0.1 * k;
    person.position = Vec2(2.0, -2.0 + t);
    b.apply(planner.plan(input(b, {6.0, 0.0}, {}, {person})), def);
    min_gap = std::min(min_gap, (b.xy() - Vec2(2.0, -2.0 + t + 0.1)).norm() - def.robot_radius - 0.2);
  }
  EXPECT_GT(min_gap, 0.0);
  EXPECT_GT(b.pose.x, 4.0) << "still reached past the crossing";
}

TEST(NavPlanner, GoalBehindTheRobotTurnsFirst) {
  const nav::PlannerDef def;
  nav::Planner planner(def);
  Body b;  // at rest facing +x
  const Vec2 goal(-3.0, 0.0);
  const auto cmd = planner.plan(input(b, goal, {}));
  EXPECT_LE(cmd.v, def.accel_max * def.control_period + 1e-9);  // the slowest speed of the window
  EXPECT_GT(std::fabs(cmd.omega), 0.1);
  int k = 0;
  for (; k < 150 && (b.xy() - goal).norm() > def.goal_tolerance; ++k)
    b.apply(planner.plan(input(b, goal, {})), def);
  EXPECT_LE((b.xy() - goal).norm(), def.goal_tolerance) << "reached within 15 s";
  const auto stop = planner.plan(input(b, goal, {}));
  EXPECT_EQ(stop.v, 0.0);
  EXPECT_EQ(stop.omega, 0.0);
  EXPECT_EQ(stop.chosen, -1);
}

TEST(NavPlanner, CostmapLayerSteersAroundALethalBlob) {
  const nav::PlannerDef def;
  nav::Planner planner(def);
  predictor::Costmap layer;
  layer.def.resolution = 0.1;
  layer.def.width = layer.def.height = 60;
  layer.def.origin_x = layer.def.origin_y = -3.0;
  layer.cells.assign(3600, predictor::kCostFree);
  for (int r = 0; r < 60; ++r)
    for (int c = 0; c < 60; ++c) {
      const Vec2 q(-3.0 + (c + 0.5) * 0.1, -3.0 + (r + 0.5) * 0.1);
      if ((q - Vec2(1.2, 0.0)).norm() < 0.4)
        layer.cells[static_cast<std::size_t>(r * 60 + c)] = predictor::kCostLethal;
    }
  EXPECT_EQ(nav::layer_cost(layer, {1.2, 0.0}), predictor::kCostLethal);
  EXPECT_EQ(nav::layer_cost(layer, {10.0, 0.0}), 0);  // outside the layer
  Body b;
  b.v = 0.5;
  auto in = input(b, {4.0, 0.0}, {});
  const auto off = planner.plan(in);
  EXPECT_NEAR(off.omega, 0.0, 1e-9);  // no layer: straight at the goal
  in.layer = &layer;
  const auto on = planner.plan(in);
  ASSERT_GE(on.chosen, 0);
  const auto& r = planner.rollouts()[static_cast<std::size_t>(on.chosen)];
  for (const auto& p : r.poses) EXPECT_LT(nav::layer_cost(layer, {p.x, p.y}), predictor::kCostInscribed);
}

TEST(NavPlanner, ScanPointsAreInTheWorldFrame) {
  predictor::Scan s;
  s.angle_min = -std::numbers::pi / 2;
  s.angle_increment = std::numbers::pi / 2;
  s.range_max = 3.0;
  s.ranges = {1.0f, 2.0f, 3.0f};  // bearings -90, 0, +90 deg; the last hits nothing
  std::vector<Vec2> pts;
  nav::scan_points({1.0, 1.0, std::numbers::pi / 2}, s, pts);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_NEAR(pts[0].x(), 2.0, 1e-9);  // robot faces +y: bearing -90 deg points to +x
  EXPECT_NEAR(pts[0].y(), 1.0, 1e-9);
  EXPECT_NEAR(pts[1].x(), 1.0, 1e-9);
  EXPECT_NEAR(pts[1].y(), 3.0, 1e-9);
}

TEST(NavPlanner, DistanceGridIsWithinTwoCellsOfTheTruth) {
  const auto pts = segment({-1.0, 0.5}, {1.0, 0.5});
  nav::DistanceGrid g;
  g.build({0.0, 0.0}, 2.0, 0.05, pts, 1.0);
  for (double y : {-0.5, 0.0, 0.3, 0.45})
    for (double x : {-0.7, 0.0, 0.33}) {
      const double truth = min_distance({x, y}, pts);
      // Quantisation of both ends (half a cell diagonal each) is subtracted: at most a chamfer excess over.
      EXPECT_LE(g.distance({x, y}), truth + 0.02) << x << "," << y;
      EXPECT_GE(g.distance({x, y}), std::min(truth, 1.0) - 0.1) << x << "," << y;
    }
  EXPECT_EQ(g.distance({5.0, 5.0}), 1.0);  // outside: saturated
}

TEST(NavGoalField, DistancesAlongTheGridAndAroundAWall) {
  nav::GoalField f;
  std::vector<std::uint8_t> blocked(100 * 100, 0);
  f.build(blocked, 100, 100, 0.1, {-5.0, -5.0}, {0.05, 0.05});        // goal at a cell centre
  EXPECT_NEAR(f.distance({3.05, 0.05}), 3.0, 1e-9);                   // straight along a row
  EXPECT_NEAR(f.distance({3.05, 3.05}), 3.0 * std::sqrt(2.0), 1e-9);  // along the diagonal
  EXPECT_NEAR(f.distance({6.05, 0.05}), 4.9 + 1.1, 1e-9);  // outside the grid: border value + the rest
  // A wall x in [1, 1.2], y in [-3, 3] between (2, 0) and the goal: the route goes round its end.
  for (int r = 0; r < 100; ++r)
    for (int c = 0; c < 100; ++c) {
      const double x = -5.0 + (c + 0.5) * 0.1, y = -5.0 + (r + 0.5) * 0.1;
      blocked[static_cast<std::size_t>(r * 100 + c)] = x > 1.0 && x < 1.2 && std::fabs(y) < 3.0;
    }
  f.build(blocked, 100, 100, 0.1, {-5.0, -5.0}, {0.05, 0.05});
  const double round = std::hypot(1.1, 3.0) + std::hypot(1.0, 3.0);  // via the wall's end (1.1, 3)
  EXPECT_GT(f.distance({2.05, 0.05}), round - 0.05);
  EXPECT_LT(f.distance({2.05, 0.05}), round * 1.09);     // 8-connected: at most ~8 % longer than Euclidean
  EXPECT_TRUE(std::isfinite(f.distance({1.15, 0.05})));  // inside the wall: still finite
}
