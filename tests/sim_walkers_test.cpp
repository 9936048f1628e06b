// Issue 13: global routes, stuck detection and the social force / ORCA walker models.
#include "sim_test_util.hpp"

#include <crowdsight/sim/diagnostics.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

// The models are private to sim/: tested directly, without Box2D, through their headers.
#include "navigation_grid.hpp"
#include "orca.hpp"
#include "social_force.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace crowdsight::sim {
namespace {

using test::empty_room;
using test::walker;

ObstacleDef wall(Vec2 from, Vec2 to, double thickness = 0.2) {
  ObstacleDef o;
  o.type = ShapeType::Box;
  o.center = 0.5 * (from + to);
  o.half_extents = {0.5 * (to - from).norm(), 0.5 * thickness};
  o.angle = std::atan2(to.y() - from.y(), to.x() - from.x());
  return o;
}

const WalkerModelKind kModels[] = {WalkerModelKind::Reactive, WalkerModelKind::SocialForce,
                                   WalkerModelKind::Orca};
const char* name_of(WalkerModelKind m) {
  return m == WalkerModelKind::Reactive      ? "reactive"
         : m == WalkerModelKind::SocialForce ? "social_force"
                                             : "orca";
}

/// Steps until person 0 is within 0.3 m of `goal` or `seconds` pass; returns the time (or +inf).
double time_to_reach(World& w, const Vec2& goal, double seconds) {
  while (w.time() < seconds) {
    w.step();
    if ((w.people()[0].position - goal).norm() < 0.35) return w.time();
  }
  return INFINITY;
}

// A wall from the bottom nearly to the top: the goal is straight behind it.
TEST(WalkerRoutes, PersonReachesAGoalBehindAWall) {
  for (const WalkerModelKind m : kModels) {
    Scenario s = empty_room();
    s.bounds.walls = true;
    s.obstacles.push_back(wall({0.0, -5.0}, {0.0, 3.0}));
    s.people.push_back(walker({-3.0, 0.0}, {{3.0, 0.0}}));
    s.walker.model = m;
    s.walker.route = RouteMode::AStar;
    s.duration = 40.0;
    World w(s, 1);
    EXPECT_LT(time_to_reach(w, {3.0, 0.0}, 40.0), 25.0) << name_of(m);
    // Today's straight-line reactive walker does not find its way round (why routes exist).
    if (m == WalkerModelKind::Reactive) {
      s.walker.route = RouteMode::Straight;
      World straight(s, 1);
      EXPECT_EQ(time_to_reach(straight, {3.0, 0.0}, 40.0), INFINITY);
    }
  }
}

// NavigationGrid::plan keeps its A* scratch between searches (per-cell records marked open/closed per
// search): a route planned after other searches on the same grid is the one a fresh grid plans, and it
// goes round the wall (a corner point above the wall's end at y = 3, then the goal).
TEST(WalkerRoutes, ReusedRouteGridPlansLikeAFreshOne) {
  Scenario s = empty_room();
  s.bounds.walls = true;
  s.obstacles.push_back(wall({0.0, -5.0}, {0.0, 3.0}));
  const World w(s, 1);
  detail::NavigationGrid used, fresh;
  used.build(s.bounds, w.obstacles(), 0.3, 0.1);
  fresh.build(s.bounds, w.obstacles(), 0.3, 0.1);
  std::vector<Vec2> route, expected;
  for (int k = 0; k < 5; ++k) {  // other searches first, both directions
    ASSERT_TRUE(used.plan({-3.0, -4.0 + k}, {3.0, -3.0 + k}, route));
    ASSERT_TRUE(used.plan({4.0, 1.0 - k}, {-4.0, -k}, route));
  }
  ASSERT_TRUE(used.plan({-3.0, 0.0}, {3.0, 0.0}, route));
  ASSERT_TRUE(fresh.plan({-3.0, 0.0}, {3.0, 0.0}, expected));
  ASSERT_EQ(route.size(), expected.size());
  for (std::size_t i = 0; i < route.size(); ++i) EXPECT_EQ(route[i], expected[i]) << i;
  ASSERT_GE(route.size(), 2u);
  EXPECT_EQ(route.back(), Vec2(3.0, 0.0));
  EXPECT_GT(route.front().y(), 3.0);  // round the wall's end, 0.3 m inflated
  EXPECT_LT(route.front().y(), 3.8);
}

// A wall across the room with a 1 m door near the top; start and goal low on either side.
TEST(WalkerRoutes, PersonWalksThroughADoor) {
  for (const WalkerModelKind m : kModels) {
    Scenario s = empty_room();
    s.bounds.walls = true;
    s.obstacles.push_back(wall({0.0, -5.0}, {0.0, 2.5}));
    s.obstacles.push_back(wall({0.0, 3.5}, {0.0, 5.0}));
    s.people.push_back(walker({-3.0, -3.0}, {{3.0, -3.0}}));
    s.walker.model = m;  // route auto: astar for the velocity models
    s.walker.route = RouteMode::AStar;
    World w(s, 1);
    double max_y = -1e9;
    bool reached = false;
    while (w.time() < 40.0 && !reached) {
      w.step();
      max_y = std::max(max_y, w.people()[0].position.y());
      reached = (w.people()[0].position - Vec2(3.0, -3.0)).norm() < 0.35;
    }
    EXPECT_TRUE(reached) << name_of(m);
    EXPECT_GT(max_y, 2.5) << name_of(m) << ": went through the door";
  }
}

// A closed 3 x 3 m box in the room: random goals are never drawn inside it (unreachable).
TEST(WalkerRoutes, RandomGoalsAreReachable) {
  Scenario s = empty_room();
  s.bounds.walls = true;
  s.obstacles.push_back(wall({1.0, 1.0}, {4.0, 1.0}));
  s.obstacles.push_back(wall({4.0, 1.0}, {4.0, 4.0}));
  s.obstacles.push_back(wall({4.0, 4.0}, {1.0, 4.0}));
  s.obstacles.push_back(wall({1.0, 4.0}, {1.0, 1.0}));
  s.robot.x = -4.5;
  s.robot.y = -4.5;
  CrowdGeneratorDef g;
  g.count = 6;
  s.crowd_generators.push_back(g);
  s.walker.goal_min_distance = 1.0;
  for (const RouteMode r : {RouteMode::Straight, RouteMode::AStar}) {
    s.walker.route = r;
    World w(s, 3);
    auto in_box = [](const Vec2& q) { return q.x() > 1.0 && q.x() < 4.0 && q.y() > 1.0 && q.y() < 4.0; };
    std::vector<bool> outside;  // people who start outside the box (random starts may be inside)
    for (const auto& p : w.people()) outside.push_back(!in_box(p.position));
    int inside = 0;
    for (int k = 0; k < 1200; ++k) {
      w.step();
      for (const auto& p : w.people())
        if (outside[static_cast<std::size_t>(p.id)] && in_box(p.goal)) ++inside;
    }
    if (r == RouteMode::AStar)
      EXPECT_EQ(inside, 0);
    else
      EXPECT_GT(inside, 0)
          << "the straight mode draws goals anywhere free (the test would not fail otherwise)";
  }
}

// A waypoint inside a closed box cannot be reached: the stuck detector fires at the box, the walker
// takes an escape detour (its end is no goal reached), comes back, is stuck again, ...
TEST(WalkerRoutes, StuckWalkersAreCounted) {
  Scenario s = empty_room();
  s.bounds.walls = true;
  s.obstacles.push_back(wall({1.0, 1.0}, {4.0, 1.0}));
  s.obstacles.push_back(wall({4.0, 1.0}, {4.0, 4.0}));
  s.obstacles.push_back(wall({4.0, 4.0}, {1.0, 4.0}));
  s.obstacles.push_back(wall({1.0, 4.0}, {1.0, 1.0}));
  s.people.push_back(walker({-3.0, -3.0}, {{2.5, 2.5}}));
  s.walker.stuck_time = 2.0;
  World w(s, 1);
  for (int k = 0; k < 400; ++k) w.step();  // 20 s
  EXPECT_GE(w.walker_stats().stuck_events, 2);
  EXPECT_LE(w.walker_stats().stuck_events, 10);
  EXPECT_EQ(w.walker_stats().goals_reached, 0);
  EXPECT_LE(w.walker_stats().max_stuck_s, s.walker.stuck_time + 0.1);
}

/// Longest time (s) any walker of `w` stays within 0.5 m of one spot over `seconds`, measured here
/// (independently of WalkerStats::max_stuck_s, which must agree).
double longest_immobile(World& w, double seconds) {
  std::vector<Vec2> anchor;
  for (const auto& p : w.people()) anchor.push_back(p.position);
  std::vector<double> still(anchor.size(), 0.0);
  double worst = 0.0;
  while (w.time() < seconds - 1e-9) {
    w.step();
    for (const auto& p : w.people()) {
      const auto i = static_cast<std::size_t>(p.id);
      if (p.stationary) continue;
      if ((p.position - anchor[i]).norm() >= 0.5)
        anchor[i] = p.position, still[i] = 0.0;
      else
        worst = std::max(worst, still[i] += w.scenario().dt);
    }
  }
  EXPECT_NEAR(w.walker_stats().max_stuck_s, worst, 1e-6);
  return worst;
}

// A wall from the room's left side to its right wall at y = 1 closes the corner (5, 1): a walker
// below it whose goal is straight behind it walks into the corner. The reactive model then holds
// still there, turning alternately left and right of its heading into the corner; the old stuck rule
// (new random goal, or keep the waypoint) never freed it (60 s immobile). Now: an escape goal with a
// clear straight path, on the far side from the goal it was stuck on, and the walker turns to it.
TEST(WalkerStuck, WalkerWithAGoalBehindAWallIsNotStuckLong) {
  for (const WalkerModelKind m : kModels)
    for (const bool waypoint : {true, false}) {
      Scenario s = empty_room();
      s.bounds.walls = true;
      s.robot.x = -4.5, s.robot.y = -4.5;
      s.obstacles.push_back(wall({-3.0, 1.0}, {5.0, 1.0}));
      PersonDef p = walker({4.0, -1.0}, {{4.6, 4.0}});
      if (!waypoint) p.goal_policy = GoalPolicy::RandomGoals, p.waypoints.clear();
      s.people.push_back(p);
      s.walker.model = m;
      s.walker.route = RouteMode::Straight;  // no routes: the case routes would hide
      s.duration = 60.0;
      for (std::uint64_t seed = 0; seed < 4; ++seed) {
        World w(s, seed);
        EXPECT_LE(longest_immobile(w, 60.0), 10.0)
            << name_of(m) << (waypoint ? " waypoint" : " random") << seed;
      }
    }
}

// A wall across the room with a 0.9 m door: room for one at a time. Two walkers meet in it from
// opposite sides (each walking to the other's side and back); the jam resolves (one backs off to an
// escape detour) and both get through.
TEST(WalkerStuck, JamOfTwoWalkersInADoorwayResolves) {
  for (const WalkerModelKind m : kModels) {
    Scenario s = empty_room();
    s.bounds.walls = true;
    s.robot.x = -4.5, s.robot.y = -4.5;
    s.obstacles.push_back(wall({0.0, -5.0}, {0.0, -0.45}));
    s.obstacles.push_back(wall({0.0, 0.45}, {0.0, 5.0}));
    PersonDef a = walker({-3.0, 0.0}, {{3.0, 0.0}, {-3.0, 0.0}}),
              b = walker({3.0, 0.02}, {{-3.0, 0.02}, {3.0, 0.02}});
    a.loop = b.loop = true;
    s.people = {a, b};
    s.walker.model = m;
    s.walker.route = RouteMode::AStar;
    s.duration = 60.0;
    World w(s, 1);
    EXPECT_LE(longest_immobile(w, 60.0), 10.0) << name_of(m);
    EXPECT_GE(w.walker_stats().goals_reached, 4) << name_of(m) << ": both got through the door and back";
  }
}

/// A 4 x 4 m walled room round the robot at the origin, `count` random walkers of `model` (`standing`
/// of them standing), 20 s: the jam cases below.
struct JamRun {
  double longest_immobile = 0.0;  // s
  int stuck_events = 0;
};
JamRun jam_in_small_room(const char* model, int count, int standing, std::uint64_t seed) {
  const std::string yaml =
      "dt: 0.05\nduration: 20\nworld: {min: [-2, -2], max: [2, 2], walls: true}\n"
      "people:\n  - random: {count: " +
      std::to_string(count) + ", stationary: " + std::to_string(standing) +
      ", radius: 0.2, speed: [0.8, 1.2], keepout: 0.7}\nwalker: {model: " + model +
      "}\nrobot: {pose: [0, 0, 0], radius: 0.25}\n";
  World w(parse_scenario(yaml, "jam.yaml"), seed);
  JamRun r;
  r.longest_immobile = longest_immobile(w, 20.0);
  r.stuck_events = w.walker_stats().stuck_events;
  return r;
}

// 7 social-force walkers and 2 standing people: the walkers' repulsions (A = 3 m/s^2 over B = 1.5 m,
// from up to 10 people) balance their driving terms v0/tau, so groups freeze; before the jammed-walker
// rule (scenarios/README.md) an escape goal did not free them (immobile for the whole 20 s episode).
// Now a jammed walker drops the social repulsion between people until it has moved 0.5 m and squeezes
// out.
TEST(WalkerStuck, SocialForceJamInASmallRoomResolves) {
  const JamRun r = jam_in_small_room("social_force", 9, 2, 3);
  EXPECT_LE(r.longest_immobile, 10.0);
  EXPECT_GE(r.stuck_events, 1);
}

// The same for ORCA with 9 walkers, 5 standing people and the robot: walkers wedged between standing
// people, the robot and other walkers have (almost) no velocity outside their neighbours' 2 s velocity
// obstacles and stop; before the jammed-walker rule one stayed immobile for the whole 20 s episode. Now
// a jammed walker takes a 0.5 s horizon and no personal space for people.
TEST(WalkerStuck, OrcaJamInASmallRoomResolves) {
  const JamRun r = jam_in_small_room("orca", 14, 5, 5);
  EXPECT_LE(r.longest_immobile, 10.0);
  EXPECT_GE(r.stuck_events, 1);
}

/// Largest distance (m) of person 0 from the line y = 0 over `steps` steps.
double max_lateral(World& w, int steps) {
  double worst = 0.0;
  for (int k = 0; k < steps; ++k) {
    w.step();
    worst = std::max(worst, std::fabs(w.people()[0].position.y()));
  }
  return worst;
}

// walker.orca.sway_deg: a free ORCA walker walks dead straight without it and sways with it (an
// Ornstein-Uhlenbeck angle of sd 4 deg, correlation 1 s, turns its preferred direction), the same
// way for the same seed.
TEST(Orca, SwayTurnsTheFreeWalkerReproducibly) {
  Scenario s = empty_room();
  s.people.push_back(walker({-4.0, 0.0}, {{4.0, 0.0}}, 1.2));
  s.walker.model = WalkerModelKind::Orca;
  s.walker.route = RouteMode::Straight;
  World straight(s, 1);
  EXPECT_LT(max_lateral(straight, 100), 1e-6);
  s.walker.orca.sway_deg = 4.0;
  World a(s, 1), b(s, 1);
  const double sway = max_lateral(a, 100);
  EXPECT_GT(sway, 0.01);  // 4 deg over ~2 m walked is ~0.1 m
  EXPECT_LT(sway, 0.6);
  EXPECT_DOUBLE_EQ(max_lateral(b, 100), sway);
}

double min_distance_head_on(WalkerModelKind m, double offset) {
  Scenario s = empty_room();
  s.people.push_back(walker({-4.0, 0.0}, {{4.0, 0.0}}, 1.2));
  s.people.push_back(walker({4.0, offset}, {{-4.0, offset}}, 1.2));
  s.walker.model = m;
  World w(s, 1);
  double best = 1e9;
  for (int k = 0; k < 300; ++k) {
    w.step();
    best = std::min(best, (w.people()[0].position - w.people()[1].position).norm());
  }
  EXPECT_LT(w.people()[0].position.x(), 4.5);
  EXPECT_GT(w.people()[0].position.x(), 3.0) << name_of(m) << ": got past the other";
  EXPECT_LT(w.people()[1].position.x(), -3.0) << name_of(m) << ": got past the other";
  return best;
}

TEST(WalkerModels, HeadOnPeoplePassWithoutContact) {
  for (const WalkerModelKind m : {WalkerModelKind::SocialForce, WalkerModelKind::Orca})
    for (const double offset : {0.0, 0.1}) {
      if (m == WalkerModelKind::SocialForce && offset == 0.0) continue;  // exact symmetry: no lateral force
      EXPECT_GT(min_distance_head_on(m, offset), 0.4 + 0.02) << name_of(m) << " offset " << offset;
    }
}

// Mirror image about y = 0: person 1 starts and walks where person 0 does, mirrored; a disc on
// the axis in between. Straight routes: the A* grid's tie-breaking (by cell index) is not mirror
// symmetric, so routes around the disc differ by up to a cell. The local models are exactly
// symmetric (IEEE negation is exact); 1e-6 m leaves room for the order of Box2D's contacts.
TEST(WalkerModels, SymmetricStartGivesMirrorSymmetricPaths) {
  for (const WalkerModelKind m : kModels) {
    Scenario s = empty_room();
    s.walker.route = RouteMode::Straight;
    s.robot.y = 0.0;  // on the axis too
    s.obstacles.push_back(test::circle({0.0, 0.0}, 0.5));
    s.people.push_back(walker({-4.0, 0.6}, {{4.0, 0.6}}));
    s.people.push_back(walker({-4.0, -0.6}, {{4.0, -0.6}}));
    s.walker.model = m;
    World w(s, 1);
    double worst = 0.0, max_y = 0.0;
    for (int k = 0; k < 200; ++k) {
      w.step();
      const Vec2 a = w.people()[0].position, b = w.people()[1].position;
      worst = std::max(worst, (a - Vec2(b.x(), -b.y())).norm());
      max_y = std::max(max_y, a.y());
    }
    EXPECT_LT(worst, 1e-6) << name_of(m);
    EXPECT_GT(max_y, 0.7) << name_of(m) << ": they interact (else the test proves nothing)";
  }
}

// --- the models' formulas on hand-computed cases ----------------------------------------------

TEST(SocialForce, FreeWalkerRelaxesTowardsTheDesiredVelocity) {
  SocialForceDef d;
  detail::AgentInput in;
  in.position = {0, 0};
  in.velocity = {0, 0};
  in.target = {10, 0};
  in.preferred_speed = 1.0;
  in.dt = 0.05;
  // a = (v0 e - v)/tau = (1/0.5, 0) = (2, 0) m/s^2; v' = 0.05 * 2 = 0.1 m/s
  const Vec2 v = detail::social_force_step(d, in, {}, {});
  EXPECT_NEAR(v.x(), 0.1, 1e-12);
  EXPECT_NEAR(v.y(), 0.0, 1e-12);
}

TEST(SocialForce, RepulsionFromOnePersonAheadAndBehind) {
  SocialForceDef d;
  d.lambda = 0.2;
  detail::AgentInput in;
  in.position = {0, 0};
  in.velocity = {1, 0};
  in.target = {10, 0};
  in.preferred_speed = 1.0;
  in.dt = 0.1;
  detail::Neighbor ahead{{1.4, 0.0}, {0, 0}, 0.2, 1};
  // Ahead: w = lambda + (1 - lambda) (1 + 1)/2 = 1; f = A exp((0.4 - 1.4)/B) in -x.
  const double f = d.a_people * std::exp((0.4 - 1.4) / d.b_people);
  Vec2 v = detail::social_force_step(d, in, {ahead}, {});
  EXPECT_NEAR(v.x(), 1.0 + 0.1 * (0.0 - f), 1e-12);  // driving term 0 at v = v0 e
  // Behind: w = lambda = 0.2.
  detail::Neighbor behind{{-1.4, 0.0}, {0, 0}, 0.2, 1};
  v = detail::social_force_step(d, in, {behind}, {});
  EXPECT_NEAR(v.x(), std::min(1.0 + 0.1 * 0.2 * f, d.max_speed_factor), 1e-12);
  // Overlap 0.1 m with a wall point: A_w exp(0.1/B_w) + k * 0.1 outwards (+y).
  detail::ObstaclePoint wall_pt{{0.0, -0.1}, 0};
  in.velocity = {0, 0};
  in.target = {0, 0};
  v = detail::social_force_step(d, in, {}, {wall_pt});
  const double fw = d.a_obstacle * std::exp(0.1 / d.b_obstacle) + d.body_k * 0.1;
  EXPECT_NEAR(v.y(), std::min(0.1 * fw, d.max_speed_factor * 1.0), 1e-9);
}

TEST(Orca, HalfPlaneOfAHeadOnPairSplitsTheAvoidance) {
  // B 2 m ahead on +x, both at 1 m/s towards each other, radii 0.2 + 0.2, tau 2 s.
  const detail::OrcaLine L = detail::orca_line({2.0, 0.0}, {1.0, 0.0}, {-1.0, 0.0}, 0.4, 2.0, 0.05);
  // Relative velocity (2, 0) points at B: inside the cone; the nearest boundary is a leg at
  // asin(0.4/2) from +x; u = projection of (2,0) on the leg minus (2,0).
  const double alpha = std::asin(0.2);
  const Vec2 leg(std::cos(alpha), std::sin(alpha));  // det(p, w) = 0 -> right leg (reversed)
  const Vec2 rel(2.0, 0.0);
  const Vec2 dir_r = -Vec2(std::cos(-alpha), std::sin(-alpha));
  const Vec2 u = rel.dot(dir_r) * dir_r - rel;
  EXPECT_NEAR(L.direction.x(), dir_r.x(), 1e-12);
  EXPECT_NEAR(L.direction.y(), dir_r.y(), 1e-12);
  EXPECT_NEAR(L.point.x(), 1.0 + 0.5 * u.x(), 1e-12);
  EXPECT_NEAR(L.point.y(), 0.5 * u.y(), 1e-12);
  (void)leg;
  // Far apart and moving apart: the current velocity is permitted.
  const detail::OrcaLine far = detail::orca_line({5.0, 0.0}, {-1.0, 0.0}, {1.0, 0.0}, 0.4, 2.0, 0.05);
  const Vec2 v(-1.0, 0.0);
  EXPECT_GE(far.direction.x() * (v - far.point).y() - far.direction.y() * (v - far.point).x(), 0.0);
}

TEST(Orca, LinearProgramProjectsOntoTheViolatedLine) {
  // Permitted: y >= 0.5 (left of direction (1, 0) through (0, 0.5)); preferred (1, 0), |v| <= 2.
  std::vector<detail::OrcaLine> lines{{{0.0, 0.5}, {1.0, 0.0}}};
  Vec2 v;
  EXPECT_EQ(detail::orca_solve(lines, 0, 2.0, {1.0, 0.0}, v), 1u);
  EXPECT_NEAR(v.x(), 1.0, 1e-12);
  EXPECT_NEAR(v.y(), 0.5, 1e-12);
  // Add x <= 0.25 (left of direction (0, 1) through (0.25, 0)... i.e. det((0,1), v - p) >= 0 <=> x <= 0.25).
  lines.push_back({{0.25, 0.0}, {0.0, 1.0}});
  EXPECT_EQ(detail::orca_solve(lines, 0, 2.0, {1.0, 0.0}, v), 2u);
  EXPECT_NEAR(v.x(), 0.25, 1e-12);
  EXPECT_NEAR(v.y(), 0.5, 1e-12);
  // Infeasible with the speed disc: y >= 3 while |v| <= 2: the least violation is (0, 2).
  std::vector<detail::OrcaLine> bad{{{0.0, 3.0}, {1.0, 0.0}}};
  EXPECT_EQ(detail::orca_solve(bad, 0, 2.0, {1.0, 0.0}, v), 0u);
  EXPECT_NEAR(v.x(), 0.0, 1e-9);
  EXPECT_NEAR(v.y(), 2.0, 1e-9);
}

TEST(Orca, StaticObstacleStopsTheWalkerAtItsTangent) {
  OrcaDef d;
  detail::AgentInput in;
  in.position = {0, 0};
  in.velocity = {1, 0};
  in.target = {10, 0};
  in.preferred_speed = 1.0;
  in.radius = 0.2;
  in.dt = 0.05;
  d.accel_max = 100.0;
  std::vector<detail::OrcaLine> scratch;
  // A wall 0.7 m ahead: v.x <= (0.7 - 0.2) / tau_obs = 0.5 m/s.
  const Vec2 v = detail::orca_step(d, in, {}, {{{0.7, 0.0}, 0}}, scratch);
  EXPECT_NEAR(v.x(), 0.5 / d.time_horizon_obstacle, 1e-12);
  EXPECT_NEAR(v.y(), 0.0, 1e-12);
}

TEST(WalkerLoader, ModelAndRouteKeys) {
  const char* yaml = R"(
world: {min: [-5, -5], max: [5, 5]}
walker:
  model: orca
  route: astar
  stuck_time: 6
  orca: {time_horizon: 3, max_neighbors: 5, jammed_time_horizon: 1, jammed_personal_space: 0.05}
  social_force: {tau: 0.6, a_people: 1.5, jammed_a_people: 0.5}
)";
  const Scenario s = parse_scenario(yaml, "t.yaml");
  EXPECT_EQ(s.walker.model, WalkerModelKind::Orca);
  EXPECT_EQ(s.walker.route, RouteMode::AStar);
  EXPECT_DOUBLE_EQ(s.walker.stuck_time, 6.0);
  EXPECT_DOUBLE_EQ(s.walker.orca.time_horizon, 3.0);
  EXPECT_EQ(s.walker.orca.max_neighbors, 5);
  EXPECT_DOUBLE_EQ(s.walker.social_force.tau, 0.6);
  EXPECT_DOUBLE_EQ(s.walker.social_force.a_people, 1.5);
  EXPECT_DOUBLE_EQ(s.walker.orca.jammed_time_horizon, 1.0);
  EXPECT_DOUBLE_EQ(s.walker.orca.jammed_personal_space, 0.05);
  EXPECT_DOUBLE_EQ(s.walker.social_force.jammed_a_people, 0.5);
  try {
    parse_scenario("world: {min: [-5, -5], max: [5, 5]}\nwalker: {model: sfm, orca: {tau: 1}}\n", "t.yaml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("t.yaml:2: walker.model: expected reactive, social_force or orca, got 'sfm'"),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find("walker.orca.tau: unknown key"), std::string::npos) << msg;
  }
}

// people.random.speed_normal: [mean, sd]: Gaussian preferred speeds, truncated at +-3 sd.
TEST(WalkerLoader, SpeedNormalDrawsTheGaussian) {
  const Scenario s = parse_scenario(R"(
world: {min: [-30, -30], max: [30, 30]}
people:
  - random: {count: 2000, radius: 0.2, speed_normal: [1.34, 0.26]}
)",
                                    "t.yaml");
  EXPECT_DOUBLE_EQ(s.crowd_generators.at(0).speed_mean, 1.34);
  EXPECT_DOUBLE_EQ(s.crowd_generators.at(0).speed_sd, 0.26);
  World w(s, 5);
  double sum = 0, sum2 = 0, lo = 1e9, hi = 0;
  for (const auto& p : w.people()) {
    sum += p.preferred_speed, sum2 += p.preferred_speed * p.preferred_speed;
    lo = std::min(lo, p.preferred_speed), hi = std::max(hi, p.preferred_speed);
  }
  const double n = static_cast<double>(w.people().size());
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 1.34, 0.02);  // standard error 0.26 / sqrt(2000) = 0.006
  EXPECT_NEAR(sd, 0.26, 0.02);
  EXPECT_GE(lo, 1.34 - 3 * 0.26);
  EXPECT_LE(hi, 1.34 + 3 * 0.26);
  EXPECT_LT(lo, 0.8) << "not the uniform default [0.8, 1.3]";
  EXPECT_GT(hi, 1.3);
  try {
    parse_scenario(
        "world: {min: [-5, -5], max: [5, 5]}\npeople:\n  - random: {count: 1, speed_normal: [1.3, -1]}\n",
        "t.yaml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.yaml:3: people[0].random.speed_normal: expected [mean, sd]"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace crowdsight::sim
