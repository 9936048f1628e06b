// The Box2D world: static obstacles, dynamic walker discs, static standing people and robot.
#include <crowdsight/sim/diagnostics.hpp>
#include <crowdsight/sim/world.hpp>

#include "geometry.hpp"
#include "navigation_grid.hpp"
#include "orca.hpp"
#include "replay.hpp"
#include "social_force.hpp"
#include "walker.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace crowdsight::sim {

namespace {

using detail::Percept;
using detail::WalkerState;

// Fixture tags: kind in the high bits, id in the low 32 bits.
constexpr std::uintptr_t kTagObstacle = 1, kTagPerson = 2, kTagRobot = 3;
std::uintptr_t tag(std::uintptr_t kind, int id) {
  return (kind << 32) | static_cast<std::uint32_t>(id);
}
std::uintptr_t tag_kind(std::uintptr_t t) {
  return t >> 32;
}
int tag_id(std::uintptr_t t) {
  return static_cast<int>(t & 0xffffffffu);
}

constexpr int kVelocityIterations = 4;
constexpr int kPositionIterations = 1;
constexpr double kWallThickness = 0.5;     // m, boundary walls lie just outside the bounds
constexpr int kPlacementTries = 2000;      // rejection-sampling attempts per placed object
constexpr double kStartClearance = 0.05;   // m, free gap around a person's random start
constexpr double kGoalClearance = 0.25;    // m, free gap around a random goal
constexpr double kProgress = 0.3;          // m, what counts as progress towards the goal
constexpr double kRobotContactGap = 0.01;  // m, a moving robot this close to a body is in contact (Box2D's
                                           // contact solver leaves a few mm between touching bodies)
constexpr double kRobotMovingSpeed =
    0.05;                              // m/s, slower: a person bumping into a stopped robot, not a collision
constexpr double kImmobileMove = 0.5;  // m, a walker that moved less than this is "immobile" (stats,
                                       // and stuck after WalkerDef::stuck_time)
constexpr double kSweepStep = 0.1;     // m, spacing of the disc tests along a straight escape path
constexpr double kReplanInterval = 2.0;  // s, least time between re-plans of a walker that lost its route
constexpr int kRouteCheckSteps = 5;      // route points are advanced every this many steps (staggered)
constexpr double kReactAngle = 0.17;     // rad (~10 deg): velocity models "react" when turned this far off
                                         // the direction to their target by the interaction terms

b2Vec2 b2v(const Vec2& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y())};
}

struct Walker {
  WalkerState state;
  GoalPolicy policy = GoalPolicy::RandomGoals;
  std::vector<Vec2> waypoints;
  bool loop = true;
  std::size_t next_waypoint = 0;
  bool finished = false;  // stop-at-end waypoint list done
  double best_dist = 1e300;
  double stuck_time = 0.0;
  double still_time = 0.0;  // s within kImmobileMove of `anchor` since it was set or the last stuck event
  // A waypoint walker that got stuck walks to a detour goal first, then resumes its waypoint.
  bool detour = false;
  Vec2 resume = Vec2::Zero();
  // Since its last stuck event and until it next moves kImmobileMove: velocity models squeeze past
  // people (SocialForceDef::jammed_a_people, OrcaDef::jammed_time_horizon / jammed_personal_space;
  // scenarios/README.md, "Jammed walkers").
  bool jammed = false;
  // Global route (RouteMode::AStar): corner points, the last one is the goal.
  std::vector<Vec2> route;
  std::size_t route_index = 0;
  double replan_timer = 0.0;  // s since the last (re)plan
  // Statistics: where the walker was when it last moved kImmobileMove, and since when.
  Vec2 anchor = Vec2::Zero();
  double immobile = 0.0;  // s
};

/// Reorders a[0, n) so that a[0, k) are its k smallest elements in ascending order (as
/// std::partial_sort does: the elements are distinct); the rest is left in any order.
void keep_smallest(std::pair<double, int>* a, std::size_t n, std::size_t k) {
  if (k == 0) return;
  auto less = [](const std::pair<double, int>& u, const std::pair<double, int>& v) {
    return u.first < v.first || (u.first == v.first && u.second < v.second);
  };
  std::size_t m = 1;  // a[0, m) is sorted and holds the smallest of a[0, j)
  for (std::size_t j = 1; j < n; ++j) {
    const std::pair<double, int> x = a[j];
    std::size_t i;
    if (m < k) {
      a[j] = a[m];  // a[m] (not yet in the sorted prefix) takes x's place
      i = m++;
    } else {
      if (!less(x, a[k - 1])) continue;
      a[j] = a[k - 1];
      i = k - 1;
    }
    for (; i > 0 && less(x, a[i - 1]); --i) a[i] = a[i - 1];
    a[i] = x;
  }
}

/// Uniform grid for perception queries (faster than b2World::QueryAABB on the dynamic tree here:
/// people are re-binned by a counting sort each step, static obstacles are binned once by extent).
/// Results come out in a fixed order (cell by cell, then by id): deterministic.
class PerceptionGrid {
 public:
  void init(const Vec2& lo, const Vec2& hi, double cell) {
    origin_ = lo;
    cell_ = cell;
    nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell)));
    ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell)));
    static_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), {});
    start_.assign(static_.size() + 1, 0);
  }
  void add_static(int obstacle, const Vec2& lo, const Vec2& hi) {
    int x0, y0, x1, y1;
    range(lo, hi, x0, y0, x1, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) static_[index(x, y)].push_back(obstacle);
    if (static_cast<std::size_t>(obstacle) >= stamp_.size())
      stamp_.resize(static_cast<std::size_t>(obstacle) + 1, 0);
  }
  /// Bins the people; with `packed`, also copies them in cell order for the velocity models' scan.
  void set_people(const std::vector<PersonState>& people, bool packed = false) {
    std::fill(start_.begin(), start_.end(), 0);
    cell_of_.resize(people.size());
    for (std::size_t i = 0; i < people.size(); ++i) {
      const std::size_t c = cell_index(people[i].position);
      cell_of_[i] = c;
      ++start_[c + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    items_.resize(people.size());
    fill_ = start_;
    for (std::size_t i = 0; i < people.size(); ++i) items_[fill_[cell_of_[i]]++] = static_cast<int>(i);
    if (!packed) return;
    const std::size_t n = people.size();
    px_.resize(n), py_.resize(n), pr_.resize(n), standing_.resize(n), packed_of_.resize(n);
    any_standing_ = false;
    for (std::size_t k = 0; k < n; ++k) {
      const auto i = static_cast<std::size_t>(items_[k]);
      const PersonState& p = people[i];
      // An absent person is parked out of every disc (its squared distance overflows to inf).
      px_[k] = p.present ? p.position.x() : kFarAway;
      py_[k] = p.position.y();
      pr_[k] = p.radius;
      standing_[k] = p.stationary;
      any_standing_ = any_standing_ || (p.present && p.stationary);
      packed_of_[i] = k;
    }
  }
  /// Far enough that every squared distance to it is inf: never within a query disc.
  static constexpr double kFarAway = 1e300;

  // --- The velocity models' scan (gather()): the cells of a box row by row; a row's people are
  // contiguous in cell order, [row_begin, row_end), packed in px/py/pr/id/standing (set_people with
  // `packed`); static obstacles per cell, each reported once per query (first_visit).
  struct CellBox {
    int x0, y0, x1, y1;
  };
  CellBox cells(const Vec2& lo, const Vec2& hi, double pad) const {
    CellBox b;
    range(lo - Vec2(pad, pad), hi + Vec2(pad, pad), b.x0, b.y0, b.x1, b.y1);
    return b;
  }
  std::size_t cell_begin(int x, int y) const { return start_[index(x, y)]; }
  std::size_t cell_end(int x, int y) const { return start_[index(x, y) + 1]; }
  /// After the last add_static(): the obstacles of all cells in one array, cell by cell, so that a
  /// row's cells [x0, x1] are the contiguous range [statics_begin(x0, y), statics_end(x1, y)).
  void pack_statics() {
    static_start_.assign(static_.size() + 1, 0);
    static_items_.clear();
    for (std::size_t c = 0; c < static_.size(); ++c) {
      static_items_.insert(static_items_.end(), static_[c].begin(), static_[c].end());
      static_start_[c + 1] = static_items_.size();
    }
  }
  std::size_t statics_begin(int x, int y) const { return static_start_[index(x, y)]; }
  std::size_t statics_end(int x, int y) const { return static_start_[index(x, y) + 1]; }
  const int* statics() const { return static_items_.data(); }
  /// The columns [x0, x1] of row y whose people may lie within `radius` of (px, py): the cells the
  /// disc covers in the row's band (widened by a rounding margin; the border rows' bands extend to
  /// infinity, as people outside the grid are binned into its border cells).
  void row_span(int y, double px, double py, double radius, int& x0, int& x1) const {
    const double band_lo = y == 0 ? -1e300 : origin_.y() + y * cell_;
    const double band_hi = y == ny_ - 1 ? 1e300 : origin_.y() + (y + 1) * cell_;
    const double dy = py < band_lo ? band_lo - py : py > band_hi ? py - band_hi : 0.0;
    const double h = std::sqrt(std::max(radius * radius - dy * dy, 0.0)) * (1.0 + 1e-9) + 1e-9;
    x0 = cx(px - h), x1 = cx(px + h);
  }
  void new_query() { ++query_; }
  bool first_visit(int obstacle) {
    auto& st = stamp_[static_cast<std::size_t>(obstacle)];
    if (st == query_) return false;
    st = query_;
    return true;
  }
  double* px() { return px_.data(); }
  const double* py() const { return py_.data(); }
  const double* pr() const { return pr_.data(); }
  const int* id() const { return items_.data(); }
  const std::uint8_t* standing() const { return standing_.data(); }
  std::size_t packed_of(std::size_t person) const { return packed_of_[person]; }
  bool any_standing() const { return any_standing_; }

  /// Tags of the people whose centre lies in [lo - pad, hi + pad] cells and the obstacles binned
  /// into the cells of [lo, hi].
  void query(const Vec2& lo, const Vec2& hi, double pad, std::vector<std::uintptr_t>& out) {
    int x0, y0, x1, y1;
    range(lo - Vec2(pad, pad), hi + Vec2(pad, pad), x0, y0, x1, y1);
    ++query_;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const std::size_t c = index(x, y);
        for (std::size_t k = start_[c]; k < start_[c + 1]; ++k) out.push_back(tag(kTagPerson, items_[k]));
        for (const int o : static_[c]) {
          auto& st = stamp_[static_cast<std::size_t>(o)];
          if (st == query_) continue;
          st = query_;
          out.push_back(tag(kTagObstacle, o));
        }
      }
  }

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x);
  }
  int cx(double v) const {
    return std::clamp(static_cast<int>(std::floor((v - origin_.x()) / cell_)), 0, nx_ - 1);
  }
  int cy(double v) const {
    return std::clamp(static_cast<int>(std::floor((v - origin_.y()) / cell_)), 0, ny_ - 1);
  }
  std::size_t cell_index(const Vec2& p) const { return index(cx(p.x()), cy(p.y())); }
  void range(const Vec2& lo, const Vec2& hi, int& x0, int& y0, int& x1, int& y1) const {
    x0 = cx(lo.x()), y0 = cy(lo.y()), x1 = cx(hi.x()), y1 = cy(hi.y());
  }
  Vec2 origin_ = Vec2::Zero();
  double cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> static_;
  std::vector<std::size_t> static_start_;  // pack_statics(): static_ flattened
  std::vector<int> static_items_;
  std::vector<std::size_t> start_, fill_, cell_of_;
  std::vector<int> items_;
  std::vector<double> px_, py_, pr_;  // packed people (cell order): centre (absent: kFarAway), radius
  std::vector<std::uint8_t> standing_;
  std::vector<std::size_t> packed_of_;  // person index -> packed index
  bool any_standing_ = false;           // a present standing person among the packed
  std::vector<std::uint64_t> stamp_;
  std::uint64_t query_ = 0;
};

}  // namespace

struct World::Impl {
  Scenario scenario;
  std::uint64_t seed = 0;
  Rng rng;
  Rng sway_rng;              // OrcaDef::sway_deg draws (its own stream: goals and layout unchanged)
  std::vector<double> sway;  // rad, each walker's current fluctuation angle
  b2World world{b2Vec2(0.0f, 0.0f)};
  std::vector<Obstacle> obstacles;
  std::vector<PersonState> people;
  std::vector<b2Body*> bodies;
  std::vector<Walker> walkers;
  b2Body* robot = nullptr;
  std::int64_t step = 0;
  struct {
    std::vector<std::uintptr_t> tags;
  } query;
  std::vector<Percept> percepts;
  std::vector<PersonState> snapshot;
  detail::WalkerModel model;
  PerceptionGrid grid;
  RouteMode route_mode = RouteMode::Straight;  // walker.route with Auto resolved
  detail::NavigationGrid nav;
  WalkerStats stats;
  std::vector<detail::Neighbor> neighbors;   // velocity models' scratch
  std::vector<std::pair<double, int>> near;  // gather()'s people to rank: (squared distance, id)
  std::vector<double> kept_d2;               // gather()'s people in range: squared distance,
  std::vector<std::uint32_t> kept_at;        // and packed index in the grid
  std::vector<double> kth_hint;  // m, per person: its max_neighbors-th nearest at its last gather()
  struct BoxObstacles {          // gather(): the obstacles binned into a box of cells, in cell order
    bool valid = false;
    PerceptionGrid::CellBox box{};
    std::vector<int> ids;
  };
  // gather(), per person: its last box of cells; its nearest people at its last gather() (k each).
  std::vector<BoxObstacles> box_cache;
  std::vector<int> prev_nb;
  std::vector<std::size_t> prev_n;
  // gather(), per packed index: kept this query (== kept_query; + 1: kept and already taken), where.
  std::vector<std::uint64_t> kept_stamp;
  std::vector<std::uint32_t> kept_slot;
  std::uint64_t kept_query = 0;
  std::vector<std::pair<std::size_t, detail::ObstaclePoint>> standing_points;  // gather(), one row
  std::vector<detail::ObstaclePoint> obstacle_points;
  std::vector<detail::OrcaLine> orca_lines;
  double max_person_radius = 0.0;
  // --- replayed people (issue 5): ids [n_simulated, people.size()), kinematic, not walkers ---
  detail::Replay replay;
  std::size_t n_simulated = 0;
  std::vector<std::size_t> standing_ids;  // simulated people that stand (fixed once the world is built)
  // --- the robot: fixed, or a kinematic unicycle (issue 12) ---
  RobotState robot_state;
  double cmd_v = 0.0, cmd_omega = 0.0;
  std::optional<RobotContact> contact;
  std::int64_t touches = 0;  // steps in contact while (nearly) stopped

  Vec2 robot_pos() const { return {robot_state.pose.x, robot_state.pose.y}; }
  std::string file() const { return scenario.path.empty() ? "<scenario>" : scenario.path; }

  void add_obstacle(ObstacleDef def, bool generated, bool boundary) {
    Obstacle o;
    o.id = static_cast<int>(obstacles.size());
    o.entity = def.group >= 0 && !obstacles.empty() && obstacles.back().shape.group == def.group
                   ? obstacles.back().entity
                   : o.id;
    o.shape = std::move(def);
    o.generated = generated;
    o.boundary = boundary;
    o.outline = detail::outline_of(o.shape);
    detail::bounding_circle(o.shape, o.outline, o.bound_center, o.bound_radius);
    obstacles.push_back(std::move(o));
  }

  void create_obstacle_body(const Obstacle& o) {
    b2BodyDef bd;
    bd.type = b2_staticBody;
    b2Body* body = world.CreateBody(&bd);
    b2FixtureDef fd;
    fd.friction = 0.0f;
    fd.userData.pointer = tag(kTagObstacle, o.id);
    if (o.shape.type == ShapeType::Circle) {
      b2CircleShape c;
      c.m_p = b2v(o.shape.center);
      c.m_radius = static_cast<float>(o.shape.radius);
      fd.shape = &c;
      body->CreateFixture(&fd);
    } else {
      b2Vec2 v[b2_maxPolygonVertices];
      const int n = std::min<int>(static_cast<int>(o.outline.size()), b2_maxPolygonVertices);
      for (int i = 0; i < n; ++i) v[i] = b2v(o.outline[static_cast<std::size_t>(i)]);
      b2PolygonShape p;
      p.Set(v, n);
      fd.shape = &p;
      body->CreateFixture(&fd);
    }
  }

  /// Free for a disc of radius r at p: inside the bounds, clear of obstacles and placed people.
  bool free_point(const Vec2& p, double r, double clearance, std::size_t people_count) const {
    const Bounds& b = scenario.bounds;
    const double m = r + clearance;
    if (p.x() < b.min.x() + m || p.x() > b.max.x() - m || p.y() < b.min.y() + m || p.y() > b.max.y() - m)
      return false;
    if ((p - robot_pos()).norm() < scenario.robot.radius + m) return false;
    for (const auto& o : obstacles) {
      if ((p - o.bound_center).norm() > o.bound_radius + m) continue;
      if (detail::surface_distance(o.shape, o.outline, p) < m) return false;
    }
    for (std::size_t j = 0; j < people_count; ++j)
      if ((p - people[j].position).norm() < r + people[j].radius + clearance) return false;
    return true;
  }

  Vec2 random_point(double r) {
    const Bounds& b = scenario.bounds;
    return {rng.uniform(b.min.x() + r, b.max.x() - r), rng.uniform(b.min.y() + r, b.max.y() - r)};
  }

  void generate_obstacles() {
    const Bounds& b = scenario.bounds;
    for (const auto& g : scenario.obstacle_generators) {
      const auto count = rng.uniform_int(g.count_min, g.count_max);
      for (std::int64_t k = 0; k < count; ++k) {
        bool placed = false;
        for (int t = 0; t < kPlacementTries && !placed; ++t) {
          ObstacleDef d;
          d.line = g.line;
          double br;
          if (rng.uniform() < g.box_fraction) {
            d.type = ShapeType::Box;
            d.half_extents = {0.5 * rng.uniform(g.size_min, g.size_max),
                              0.5 * rng.uniform(g.size_min, g.size_max)};
            d.angle = rng.uniform(-std::numbers::pi, std::numbers::pi);
            br = d.half_extents.norm();
          } else {
            d.type = ShapeType::Circle;
            d.radius = 0.5 * rng.uniform(g.size_min, g.size_max);
            br = d.radius;
          }
          const double m = br + g.margin;
          if (b.max.x() - b.min.x() <= 2 * m || b.max.y() - b.min.y() <= 2 * m) break;
          d.center = {rng.uniform(b.min.x() + m, b.max.x() - m), rng.uniform(b.min.y() + m, b.max.y() - m)};
          if ((d.center - robot_pos()).norm() < g.keepout_radius + br) continue;
          if (scenario.robot.has_goal && (d.center - scenario.robot.goal).norm() < g.keepout_radius + br)
            continue;
          bool ok = true;
          for (const auto& o : obstacles)
            if ((d.center - o.bound_center).norm() < br + o.bound_radius + g.margin) {
              ok = false;
              break;
            }
          if (!ok) continue;
          add_obstacle(std::move(d), true, false);
          placed = true;
        }
        if (!placed)
          throw InputError(Diagnostic{file(), g.line, "obstacles.random",
                                      "could not place generated obstacle " + std::to_string(k + 1) + " of " +
                                          std::to_string(count) + " after " +
                                          std::to_string(kPlacementTries) +
                                          " tries (too many, too large, or margin/keep-out too big)"});
      }
    }
  }

  void add_walls() {
    const Bounds& b = scenario.bounds;
    const Vec2 c = 0.5 * (b.min + b.max);
    const Vec2 half = 0.5 * (b.max - b.min);
    const double t = 0.5 * kWallThickness;
    auto wall = [&](Vec2 center, Vec2 he) {
      ObstacleDef d;
      d.type = ShapeType::Box;
      d.center = center;
      d.half_extents = he;
      add_obstacle(std::move(d), false, true);
    };
    wall({c.x(), b.min.y() - t}, {half.x() + 2 * t, t});  // bottom
    wall({c.x(), b.max.y() + t}, {half.x() + 2 * t, t});  // top
    wall({b.min.x() - t, c.y()}, {t, half.y()});          // left
    wall({b.max.x() + t, c.y()}, {t, half.y()});          // right
  }

  void add_person(const Vec2& start, double radius, double speed, GoalPolicy policy,
                  std::vector<Vec2> waypoints, bool loop) {
    PersonState p;
    p.id = static_cast<int>(people.size());
    p.position = start;
    p.radius = radius;
    p.preferred_speed = speed;
    p.stationary = !(speed > 0.0);
    p.goal = start;
    people.push_back(p);
    Walker w;
    w.policy = policy;
    w.waypoints = std::move(waypoints);
    w.loop = loop;
    if (w.policy == GoalPolicy::Waypoints && w.waypoints.empty()) w.policy = GoalPolicy::RandomGoals;
    walkers.push_back(std::move(w));
  }

  /// A uniform point in the disc of radius r around c (rejection from the square).
  Vec2 in_disc(const Vec2& c, double r) {
    for (;;) {
      const double x = rng.uniform(-1.0, 1.0), y = rng.uniform(-1.0, 1.0);
      if (x * x + y * y <= 1.0) return c + r * Vec2(x, y);
    }
  }

  /// An authored person, randomised per seed by PersonDef::jitter and random_phase (no draws when
  /// neither is set, so authored-only scenarios keep their random stream). Jittered waypoints must
  /// be clear of obstacles, starts also of the robot and the people placed before; a draw that finds
  /// no free place keeps the authored value.
  void add_authored_person(const PersonDef& d) {
    std::vector<Vec2> wps = d.waypoints;
    if (d.jitter > 0)
      for (auto& w : wps)
        for (int t = 0; t < kPlacementTries; ++t) {
          const Vec2 q = in_disc(w, d.jitter);
          if (!free_point(q, d.radius, 0.0, 0)) continue;
          w = q;
          break;
        }
    Vec2 start = d.start;
    std::size_t next = 0;
    if (d.random_phase && d.goal_policy == GoalPolicy::Waypoints && !wps.empty()) {
      // The path walked: start, the waypoints, and back to the first one when looping.
      std::vector<Vec2> path{d.start};
      path.insert(path.end(), wps.begin(), wps.end());
      if (d.loop && wps.size() >= 2) path.push_back(wps.front());
      double total = 0.0;
      for (std::size_t k = 0; k + 1 < path.size(); ++k) total += (path[k + 1] - path[k]).norm();
      for (int t = 0; t < kPlacementTries && total > 0; ++t) {
        double at = rng.uniform(0.0, total);
        std::size_t k = 0;
        for (; k + 2 < path.size() && at > (path[k + 1] - path[k]).norm(); ++k)
          at -= (path[k + 1] - path[k]).norm();
        const double len = (path[k + 1] - path[k]).norm();
        const Vec2 q = path[k] + (len > 0 ? std::min(at / len, 1.0) : 0.0) * (path[k + 1] - path[k]);
        if (!free_point(q, d.radius, kStartClearance, people.size())) continue;
        start = q;
        next = k % wps.size();  // path[k + 1] is waypoint k (the closing segment's end is waypoint 0)
        break;
      }
    }
    if (d.jitter > 0)
      for (int t = 0; t < kPlacementTries; ++t) {
        const Vec2 q = in_disc(start, d.jitter);
        if (!free_point(q, d.radius, kStartClearance, people.size())) continue;
        start = q;
        break;
      }
    add_person(start, d.radius, d.speed, d.goal_policy, std::move(wps), d.loop);
    walkers.back().next_waypoint = next;
  }

  void generate_people() {
    for (const auto& d : scenario.people) add_authored_person(d);
    for (const auto& g : scenario.crowd_generators) {
      const int total = g.count + g.stationary_count;
      for (int k = 0; k < total; ++k) {
        const bool standing = k >= g.count;
        bool placed = false;
        for (int t = 0; t < kPlacementTries && !placed; ++t) {
          const Vec2 p = random_point(g.radius + kStartClearance);
          if ((p - robot_pos()).norm() < std::max(g.keepout_radius, scenario.robot.radius + g.radius))
            continue;
          if (!free_point(p, g.radius, kStartClearance, people.size())) continue;
          const double speed = standing           ? 0.0
                               : g.speed_mean > 0 ? normal_speed(g)
                                                  : rng.uniform(g.speed_min, g.speed_max);
          add_person(p, g.radius, speed, GoalPolicy::RandomGoals, {}, true);
          placed = true;
        }
        if (!placed)
          throw InputError(Diagnostic{file(), g.line, "people.random",
                                      "could not place person " + std::to_string(k + 1) + " of " +
                                          std::to_string(total) + " after " +
                                          std::to_string(kPlacementTries) + " tries (the room is too full)"});
      }
    }
  }

  /// A preferred speed ~ N(speed_mean, speed_sd), redrawn outside +-3 sd or below 0.1 m/s.
  double normal_speed(const CrowdGeneratorDef& g) {
    const double lo = std::max(0.1, g.speed_mean - 3 * g.speed_sd), hi = g.speed_mean + 3 * g.speed_sd;
    for (int t = 0; t < 100; ++t)
      if (const double v = rng.normal(g.speed_mean, g.speed_sd); v >= lo && v <= hi) return v;
    return g.speed_mean;
  }

  /// A free random goal at least goal_min_distance from the person (relaxed if none is found).
  /// `escape` (after a stuck event, `away` = the goal it was stuck on): the goal must also be reachable
  /// without the obstacle that held the walker — in the walker's connected free space with routes, on a
  /// clear straight path (body disc swept past obstacles and standing people) without — and lie on the
  /// far side from `away` (the walker turns back), each requirement dropped in turn if no draw meets it.
  Vec2 draw_goal(const PersonState& p, bool escape = false, const Vec2& away = Vec2::Zero()) {
    const double min_d = scenario.walker.goal_min_distance;
    const int component = route_mode == RouteMode::AStar ? nav.component(p.position) : -1;
    const Vec2 back = away - p.position;
    // Level 2: reachable + turn back, 1: reachable, 0: as without escape (200 draws each).
    for (int level = escape ? 2 : 0; level >= 0; --level) {
      Vec2 fallback = p.position;
      bool have_fallback = false;
      for (int t = 0; t < 200; ++t) {
        const Vec2 q = random_point(p.radius + kGoalClearance);
        if (!free_point(q, p.radius, kGoalClearance, 0)) continue;
        if (component >= 0 && (!nav.free(q) || nav.component(q) != component)) continue;  // reachable only
        if (level >= 2 && (q - p.position).dot(back) > 0) continue;
        if (level >= 1 && component < 0 && !clear_path(p.position, q, p.radius)) continue;
        if ((q - p.position).norm() >= min_d) return q;
        if (!have_fallback) fallback = q, have_fallback = true;
      }
      if (have_fallback || level == 0) return fallback;
    }
    return p.position;
  }

  /// Straight path a -> b clear for a disc of radius r: no obstacle, standing person or the robot (where
  /// it is now) within r of points kSweepStep apart along it (the endpoint itself is checked by the caller).
  bool clear_path(const Vec2& a, const Vec2& b, double r) const {
    const double len = (b - a).norm();
    const int n = static_cast<int>(std::ceil(len / kSweepStep));
    for (int k = 1; k < n; ++k) {
      const Vec2 q = a + (static_cast<double>(k) / n) * (b - a);
      if ((q - robot_pos()).norm() < r + scenario.robot.radius) return false;
      for (const auto& o : obstacles) {
        if ((q - o.bound_center).norm() > o.bound_radius + r) continue;
        if (detail::surface_distance(o.shape, o.outline, q) < r) return false;
      }
      for (const std::size_t j : standing_ids)
        if ((q - people[j].position).norm() < r + people[j].radius) return false;
    }
    return true;
  }

  /// No progress (or not out of a kImmobileMove disc) for stuck_time: a random-goal walker gets an
  /// escape goal, a waypoint walker an escape detour before its waypoint (a stuck detour ends it);
  /// either turns to face where it now walks (the reactive model can hold still in a corner,
  /// alternately turning left and right of its heading into the corner).
  void on_stuck(std::size_t i) {
    Walker& w = walkers[i];
    PersonState& p = people[i];
    ++stats.stuck_events;
    w.still_time = 0.0;
    w.jammed = true;
    if (w.policy == GoalPolicy::RandomGoals) {
      set_goal(i, draw_goal(p, true, p.goal));
    } else if (w.detour) {
      w.detour = false;
      set_goal(i, w.resume);
    } else {
      w.detour = true;
      w.resume = p.goal;
      set_goal(i, draw_goal(p, true, p.goal));
    }
    const Vec2 d = route_target(i, true) - p.position;
    if (d.squaredNorm() > 1e-12) w.state.heading = d.normalized(), w.state.side = 0;
  }

  void set_goal(std::size_t i, const Vec2& g) {
    people[i].goal = g;
    walkers[i].best_dist = (g - people[i].position).norm();
    walkers[i].stuck_time = 0.0;
    if (route_mode == RouteMode::AStar) plan_route(i);
  }

  /// Route to the current goal; unreachable goals (or a walker off the grid) walk straight.
  void plan_route(std::size_t i) {
    Walker& w = walkers[i];
    w.route_index = 0;
    w.replan_timer = 0.0;
    if (!nav.plan(people[i].position, people[i].goal, w.route)) w.route.assign(1, people[i].goal);
  }

  /// The point the local model walks to: the furthest route point in sight within the lookahead.
  Vec2 route_target(std::size_t i, bool peek = false) {
    Walker& w = walkers[i];
    const PersonState& p = people[i];
    if (route_mode != RouteMode::AStar || w.route.empty()) return p.goal;
    if (peek || (static_cast<std::int64_t>(i) + step) % kRouteCheckSteps != 0) return w.route[w.route_index];
    const double look2 = scenario.walker.route_lookahead * scenario.walker.route_lookahead;
    while (w.route_index + 1 < w.route.size()) {
      const Vec2& next = w.route[w.route_index + 1];
      const bool reached = (w.route[w.route_index] - p.position).norm() < scenario.walker.goal_tolerance;
      if (!reached && ((next - p.position).squaredNorm() > look2 || !nav.line_of_sight(p.position, next)))
        break;
      ++w.route_index;
    }
    const Vec2 target = w.route[w.route_index];
    if (w.replan_timer >= kReplanInterval && !nav.line_of_sight(p.position, target)) {
      plan_route(i);  // pushed off the route
      return w.route[w.route_index];
    }
    return target;
  }

  void next_goal(std::size_t i) {
    Walker& w = walkers[i];
    if (w.detour) {  // the detour's end: not a goal of the walker's own
      w.detour = false;
      set_goal(i, w.resume);
      return;
    }
    ++stats.goals_reached;
    if (w.policy == GoalPolicy::RandomGoals) {
      set_goal(i, draw_goal(people[i]));
      return;
    }
    if (w.next_waypoint >= w.waypoints.size()) {
      if (!w.loop) {
        w.finished = true;
        return;
      }
      w.next_waypoint = 0;
    }
    set_goal(i, w.waypoints[w.next_waypoint++]);
  }

  void create_people_bodies() {
    for (std::size_t i = 0; i < people.size(); ++i) {
      const PersonState& p = people[i];
      b2BodyDef bd;
      bd.type = i >= n_simulated ? b2_kinematicBody : p.stationary ? b2_staticBody : b2_dynamicBody;
      bd.position = b2v(p.position);
      bd.fixedRotation = true;
      bd.allowSleep = false;
      b2Body* body = world.CreateBody(&bd);
      b2CircleShape c;
      c.m_radius = static_cast<float>(p.radius);
      b2FixtureDef fd;
      fd.shape = &c;
      fd.density = 80.0f;  // kg/m^2: ~10 kg over a 0.2 m disc; only the mass ratios matter
      fd.friction = 0.0f;
      fd.restitution = 0.0f;
      fd.userData.pointer = tag(kTagPerson, p.id);
      body->CreateFixture(&fd);
      bodies.push_back(body);
    }
  }

  void create_robot() {
    b2BodyDef bd;
    // A moving robot is a kinematic body: people bump into it and are pushed by it like by any body, but
    // nothing pushes it back (and kinematic bodies pass through static ones): contacts are recorded.
    bd.type = scenario.robot.has_goal ? b2_kinematicBody : b2_staticBody;
    bd.position = b2v(robot_pos());
    robot = world.CreateBody(&bd);
    b2CircleShape c;
    c.m_radius = static_cast<float>(scenario.robot.radius);
    b2FixtureDef fd;
    fd.shape = &c;
    fd.userData.pointer = tag(kTagRobot, 0);
    robot->CreateFixture(&fd);
  }

  /// Unicycle step of the moving robot: the pose after this physics step (the body is given the
  /// velocity that gets it there, so Box2D pushes people out of its way).
  RobotState next_robot_state() const {
    const RobotDef& r = scenario.robot;
    const double dt = scenario.dt;
    RobotState st = robot_state;
    const double v_cmd = std::clamp(cmd_v, 0.0, r.v_max);
    const double w_cmd = std::clamp(cmd_omega, -r.omega_max, r.omega_max);
    st.v += std::clamp(v_cmd - st.v, -r.accel_max * dt, r.accel_max * dt);
    st.omega += std::clamp(w_cmd - st.omega, -r.alpha_max * dt, r.alpha_max * dt);
    const double mid = st.pose.yaw + 0.5 * st.omega * dt;
    st.pose.x += st.v * std::cos(mid) * dt;
    st.pose.y += st.v * std::sin(mid) * dt;
    st.pose.yaw = detail::wrap_angle(st.pose.yaw + st.omega * dt);
    return st;
  }

  /// After the physics step: the robot at its new pose, then the first-contact check (people, obstacles).
  void commit_robot(const RobotState& next) {
    robot_state = next;
    robot->SetTransform(b2v(robot_pos()), 0.0f);
    robot->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    const RobotDef& r = scenario.robot;
    const Vec2 c = robot_pos();
    const double t = static_cast<double>(step) * scenario.dt;
    std::optional<RobotContact> now;
    for (const PersonState& p : people) {
      if (!p.present) continue;
      if ((p.position - c).norm() < p.radius + r.radius + kRobotContactGap) {
        now = RobotContact{t, true, p.id, robot_state.v};
        break;
      }
    }
    if (!now)
      for (const Obstacle& o : obstacles) {
        if ((c - o.bound_center).norm() > o.bound_radius + r.radius + kRobotContactGap) continue;
        if (detail::surface_distance(o.shape, o.outline, c) < r.radius + kRobotContactGap) {
          now = RobotContact{t, false, o.id, robot_state.v};
          break;
        }
      }
    if (!now) return;
    if (now->speed >= kRobotMovingSpeed) {
      if (!contact) contact = now;
    } else {
      ++touches;
    }
  }

  void build() {
    robot_state.pose = {scenario.robot.x, scenario.robot.y, scenario.robot.yaw};
    // People move ~0.07 m per step against >= 0.2 m radii and thick walls: no tunnelling, so the
    // continuous-collision pass (SolveTOI) is wasted work.
    world.SetContinuousPhysics(false);
    model = detail::WalkerModel(scenario.walker, scenario.dt);
    for (const auto& d : scenario.obstacles) add_obstacle(d, false, false);
    generate_obstacles();
    if (scenario.bounds.walls) add_walls();
    for (const auto& o : obstacles) create_obstacle_body(o);
    generate_people();
    route_mode = scenario.walker.route;
    if (route_mode == RouteMode::Auto)
      route_mode =
          scenario.walker.model == WalkerModelKind::Reactive ? RouteMode::Straight : RouteMode::AStar;
    if (route_mode == RouteMode::AStar) {
      double r = 0.0;
      for (const auto& p : people) r = std::max(r, p.radius);
      // Standing people never move: routes go round them like round the obstacles.
      std::vector<Obstacle> blockers = obstacles;
      for (const auto& p : people) {
        if (!p.stationary) continue;
        Obstacle o;
        o.shape.type = ShapeType::Circle;
        o.shape.center = p.position;
        o.shape.radius = p.radius;
        o.bound_center = p.position;
        o.bound_radius = p.radius;
        blockers.push_back(std::move(o));
      }
      if (!scenario.robot.has_goal) {  // a fixed robot never moves either (a moving one is avoided locally)
        Obstacle o;
        o.shape.type = ShapeType::Circle;
        o.shape.center = o.bound_center = robot_pos();
        o.shape.radius = o.bound_radius = scenario.robot.radius;
        blockers.push_back(std::move(o));
      }
      nav.build(scenario.bounds, blockers, r + scenario.walker.route_clearance, scenario.walker.route_cell);
    }
    for (std::size_t i = 0; i < people.size(); ++i) {
      if (people[i].stationary) continue;
      walkers[i].anchor = people[i].position;
      next_goal(i);
      --stats.goals_reached;  // the first goal is not an arrival
      const Vec2 d = people[i].goal - people[i].position;
      walkers[i].state.heading = d.squaredNorm() > 0 ? Vec2(d.normalized()) : Vec2(1.0, 0.0);
    }
    n_simulated = people.size();  // replayed people come after the simulated ones
    standing_ids.clear();
    for (std::size_t j = 0; j < n_simulated; ++j)
      if (people[j].stationary) standing_ids.push_back(j);
    replay.init(scenario, n_simulated);
    for (const PersonState& p : replay.initial_states()) {
      people.push_back(p);
      walkers.emplace_back();  // unused: keeps walkers parallel to people
    }
    create_people_bodies();
    create_robot();
    sync_replay(0.0);
    // Perception grid over the bounds (+ the walls), cells of about the reaction distance.
    const Vec2 pad(kWallThickness + 0.1, kWallThickness + 0.1);
    grid.init(scenario.bounds.min - pad, scenario.bounds.max + pad,
              std::max(0.5, scenario.walker.reaction_distance));
    for (const auto& o : obstacles) {
      Vec2 lo = o.bound_center - Vec2(o.bound_radius, o.bound_radius),
           hi = o.bound_center + Vec2(o.bound_radius, o.bound_radius);
      if (!o.outline.empty()) {
        lo = hi = o.outline.front();
        for (const auto& v : o.outline) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
      }
      grid.add_static(o.id, lo, hi);
    }
    grid.pack_statics();
    for (const auto& p : people) max_person_radius = std::max(max_person_radius, p.radius);
  }

  void perceive(std::size_t i) {
    const PersonState& me = snapshot[i];
    // AABB of the perception sector (radius R, half-angle fov/2 around the heading): whatever has
    // its nearest surface point inside the sector overlaps it, so this query misses nothing.
    const double R = scenario.walker.reaction_distance;
    const double half = 0.5 * scenario.walker.reaction_fov;
    const Vec2 h = walkers[i].state.heading;
    Vec2 lo = me.position, hi = me.position;
    auto include = [&](const Vec2& u) {
      const Vec2 q = me.position + R * u;
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    };
    if (half >= 0.5 * std::numbers::pi) {
      lo -= Vec2(R, R);
      hi += Vec2(R, R);
    } else {
      const double c = model.cos_half_fov, s = model.sin_half_fov;
      include(Vec2(c * h.x() - s * h.y(), s * h.x() + c * h.y()));
      include(Vec2(c * h.x() + s * h.y(), -s * h.x() + c * h.y()));
      // An axis direction inside the cone extends the box to the full radius along it.
      if (h.x() >= c) include(Vec2(1, 0));
      if (-h.x() >= c) include(Vec2(-1, 0));
      if (h.y() >= c) include(Vec2(0, 1));
      if (-h.y() >= c) include(Vec2(0, -1));
    }
    // ... plus the walker's contact neighbourhood in every direction (see kContactMargin).
    const double m = me.radius + detail::kContactMargin;
    lo = lo.cwiseMin(me.position - Vec2(m, m));
    hi = hi.cwiseMax(me.position + Vec2(m, m));
    query.tags.clear();
    grid.query(lo, hi, max_person_radius, query.tags);
    if ((robot_pos() - me.position).norm() < R + scenario.robot.radius)
      query.tags.push_back(tag(kTagRobot, 0));
    percepts.clear();
    for (const std::uintptr_t t : query.tags) {
      const int id = tag_id(t);
      Percept pc;
      switch (tag_kind(t)) {
        case kTagPerson: {
          if (id == me.id) continue;
          const PersonState& o = snapshot[static_cast<std::size_t>(id)];
          const Vec2 d = me.position - o.position;
          const double n2 = d.squaredNorm();
          if (n2 < 1e-18 || n2 > (R + o.radius) * (R + o.radius)) continue;
          const double n = std::sqrt(n2);
          pc.surface = o.position + d * (o.radius / n);
          pc.person = id;
          break;
        }
        case kTagObstacle: {
          const Obstacle& o = obstacles[static_cast<std::size_t>(id)];
          if ((o.bound_center - me.position).squaredNorm() > (R + o.bound_radius) * (R + o.bound_radius))
            continue;
          detail::surface_distance(o.shape, o.outline, me.position, &pc.surface);
          pc.obstacle = id;
          break;
        }
        case kTagRobot: {
          const Vec2 d = me.position - robot_pos();
          const double n = d.norm();
          if (n < 1e-9) continue;
          pc.surface = robot_pos() + d * (scenario.robot.radius / n);
          break;
        }
        default:
          continue;
      }
      percepts.push_back(pc);
    }
  }

  /// People and obstacle surfaces within `range` of walker i (surface distance), for the velocity
  /// models: the `max_neighbors` nearest people by centre distance (ties by id), every obstacle.
  /// Obstacle points (standing people with `standing_as_obstacles`, then the static obstacles, cell
  /// by cell) come out in cell order. People are scanned row by row (a row's people are contiguous
  /// in the grid's packed arrays) and filtered without branches, first in an inner disc (sized from
  /// the walker's last query): when that holds max_neighbors people, they are the nearest; otherwise
  /// the whole reach is scanned. The result does not depend on the inner disc's size.
  void gather(std::size_t i, double range, int max_neighbors, bool standing_as_obstacles = false) {
    const PersonState& me = snapshot[i];
    const double reach = range + me.radius;
    const double mx = me.position.x(), my = me.position.y();
    const auto box =
        grid.cells(me.position - Vec2(reach, reach), me.position + Vec2(reach, reach), max_person_radius);
    grid.new_query();
    double* px = grid.px();
    const double* py = grid.py();
    const double* pr = grid.pr();
    const int* pid = grid.id();
    const std::uint8_t* standing = grid.standing();
    const int* statics = grid.statics();
    if (kept_d2.size() < snapshot.size()) kept_d2.resize(snapshot.size()), kept_at.resize(snapshot.size());
    double* kd2 = kept_d2.data();
    std::uint32_t* kat = kept_at.data();
    std::size_t n_kept = 0;
    const std::size_t k = static_cast<std::size_t>(std::max(max_neighbors, 0));
    auto add_obstacle = [&](int id) {  // obstacle id, if its surface is within reach
      const Obstacle& o = obstacles[static_cast<std::size_t>(id)];
      // |c - p| > reach + r_bound, with the square root only near the edge (exactly the same test:
      // the relative margins are far above sqrt's rounding).
      const double lim = reach + o.bound_radius, c2 = (o.bound_center - me.position).squaredNorm();
      if (c2 > lim * lim * (1.0 + 1e-9)) return;
      if (c2 >= lim * lim * (1.0 - 1e-9) && std::sqrt(c2) > lim) return;
      detail::ObstaclePoint op;
      if (detail::surface_distance(o.shape, o.outline, me.position, &op.surface) > reach) return;
      op.obstacle = id;
      obstacle_points.push_back(op);
    };
    auto add_obstacles = [&](std::size_t from, std::size_t to) {
      for (std::size_t j = from; j < to; ++j)
        if (grid.first_visit(statics[j])) add_obstacle(statics[j]);
    };
    // The people of row y within `radius` of the walker's centre (a cell span that covers them),
    // appended to kd2/kat; kept are those with d2 <= limit(pr) (the branch-free test).
    auto scan_row = [&](int y, int x0, int x1, double radius, auto&& within) {
      int px0, px1;
      grid.row_span(y, mx, my, radius, px0, px1);
      px0 = std::max(px0, x0), px1 = std::min(px1, x1);
      if (px1 < px0) return;
      for (std::size_t e = grid.cell_end(px1, y), j = grid.cell_begin(px0, y); j < e; ++j) {
        const double ex = px[j] - mx, ey = py[j] - my;
        const double d2 = ex * ex + ey * ey;
        kd2[n_kept] = d2;
        kat[n_kept] = static_cast<std::uint32_t>(j);
        n_kept += within(d2, pr[j]);
      }
    };
    // Kept overall: within reach of the walker's surface, !(d2 > (reach + r)^2).
    auto in_reach = [reach](double d2, double r) { return !(d2 > (reach + r) * (reach + r)); };
    // The walker itself is parked far away during its own scan (restored below).
    const std::size_t self = grid.packed_of(i);
    const double self_x = px[self];
    px[self] = PerceptionGrid::kFarAway;
    obstacle_points.clear();
    const double reach_people = reach + max_person_radius;  // no kept person is farther
    bool full = true;  // n_kept holds every person in reach (else only those of the inner disc)
    if (standing_as_obstacles && grid.any_standing()) {
      // Standing people are obstacle points, in cell order among the obstacles: one pass per row.
      for (int y = box.y0; y <= box.y1; ++y) {
        const std::size_t row_kept = n_kept;
        scan_row(y, box.x0, box.x1, reach_people, in_reach);
        standing_points.clear();
        std::size_t m = row_kept;
        for (std::size_t j = row_kept; j < n_kept; ++j) {
          const std::size_t at = kat[j];
          if (!standing[at]) {
            kd2[m] = kd2[j], kat[m] = kat[j], ++m;
            continue;
          }
          const double dn = std::sqrt(kd2[j]);  // > 0: the walker itself is not kept
          const Vec2 c(px[at], py[at]);
          standing_points.emplace_back(
              at, detail::ObstaclePoint{c + (me.position - c) * (pr[at] / std::max(dn, 1e-9)), -1});
        }
        n_kept = m;
        std::size_t next_standing = 0;
        for (int x = box.x0; x <= box.x1; ++x) {
          for (const std::size_t end = grid.cell_end(x, y);
               next_standing < standing_points.size() && standing_points[next_standing].first < end;
               ++next_standing)
            obstacle_points.push_back(standing_points[next_standing].second);
          add_obstacles(grid.statics_begin(x, y), grid.statics_end(x, y));
        }
      }
    } else {
      // The box's obstacles in cell order, each once: the same list as long as the walker's box of
      // cells is the same (the obstacles are static), so it is kept per walker and rescanned only
      // when the box changes (every few steps).
      if (box_cache.size() < snapshot.size()) box_cache.resize(snapshot.size());
      BoxObstacles& cache = box_cache[i];
      if (!cache.valid || cache.box.x0 != box.x0 || cache.box.y0 != box.y0 || cache.box.x1 != box.x1 ||
          cache.box.y1 != box.y1) {
        cache.valid = true;
        cache.box = box;
        cache.ids.clear();
        for (int y = box.y0; y <= box.y1; ++y)
          for (std::size_t j = grid.statics_begin(box.x0, y), e = grid.statics_end(box.x1, y); j < e; ++j)
            if (grid.first_visit(statics[j])) cache.ids.push_back(statics[j]);
      }
      for (const int id : cache.ids) add_obstacle(id);
      if (k > 0) {
        // An inner disc first (inside reach: its people are all kept), a little wider than this
        // walker's k-th nearest person last time (0.6 reach the first time).
        if (kth_hint.size() < snapshot.size()) kth_hint.resize(snapshot.size(), 0.0);
        const double hint = kth_hint[i];
        const double r1 = hint > 0.0 ? std::min(0.8 * reach, 1.1 * hint + 0.15) : 0.6 * reach;
        const double inner = r1 * r1;
        const auto disc =
            grid.cells(me.position - Vec2(r1, r1), me.position + Vec2(r1, r1), 1e-6 * (1.0 + r1));
        for (int y = disc.y0; y <= disc.y1; ++y)
          scan_row(y, disc.x0, disc.x1, r1, [inner](double d2, double) { return d2 <= inner; });
        full = n_kept < k;
        if (full) {
          n_kept = 0;
          for (int y = box.y0; y <= box.y1; ++y) scan_row(y, box.x0, box.x1, reach_people, in_reach);
        }
      }
    }
    px[self] = self_x;
    const Vec2 d = me.position - robot_pos();
    const double n = d.norm();
    if (n > 1e-9 && n - scenario.robot.radius < reach)
      obstacle_points.push_back({robot_pos() + d * (scenario.robot.radius / n), -1});
    // The nearest max_neighbors by (squared distance, id): a fixed order for the models. When a
    // disc of 0.5 or 0.71 reach holds at least max_neighbors, only its people need ranking.
    const std::size_t k_out = std::min(n_kept, k);
    double inner = 1e300;
    if (full && k_out > 0) {
      const double inner1 = 0.25 * reach * reach, inner2 = 0.5 * reach * reach;
      std::size_t n1 = 0, n2 = 0;
      for (std::size_t j = 0; j < n_kept; ++j) n1 += kd2[j] <= inner1, n2 += kd2[j] <= inner2;
      inner = n1 >= k_out ? inner1 : n2 >= k_out ? inner2 : 1e300;
    }
    if (near.size() < n_kept + 1) near.resize(n_kept + 1);  // + 1: the last store below
    std::pair<double, int>* out = near.data();
    std::size_t m = 0;
    // The people to rank, this walker's nearest of last time first (in last time's order: nearly
    // sorted, so the insertion below mostly appends), then the others. The ranking does not depend
    // on the order (the pairs are distinct), only its work does.
    if (kept_stamp.size() < snapshot.size())
      kept_stamp.resize(snapshot.size(), 0), kept_slot.resize(snapshot.size());
    if (prev_nb.size() < snapshot.size() * k)
      prev_nb.resize(snapshot.size() * k), prev_n.resize(snapshot.size(), 0);
    kept_query += 2;
    for (std::size_t j = 0; j < n_kept; ++j)
      kept_stamp[kat[j]] = kept_query, kept_slot[kat[j]] = static_cast<std::uint32_t>(j);
    int* prev = prev_nb.data() + i * k;
    for (std::size_t q = 0; q < prev_n[i]; ++q) {
      const std::size_t at = grid.packed_of(static_cast<std::size_t>(prev[q]));
      if (kept_stamp[at] != kept_query) continue;
      const std::uint32_t j = kept_slot[at];
      if (!(kd2[j] <= inner)) continue;
      out[m++] = {kd2[j], pid[kat[j]]};
      kept_stamp[at] = kept_query + 1;
    }
    for (std::size_t j = 0; j < n_kept; ++j) {  // stored always, counted when it is to be ranked
      out[m] = {kd2[j], pid[kat[j]]};
      m += (kd2[j] <= inner) & (kept_stamp[kat[j]] == kept_query);
    }
    keep_smallest(out, m, k_out);
    if (k_out == k && k > 0 && !kth_hint.empty()) kth_hint[i] = std::sqrt(out[k - 1].first);
    prev_n[i] = k_out;
    for (std::size_t j = 0; j < k_out; ++j) prev[j] = out[j].second;
    neighbors.clear();
    for (std::size_t j = 0; j < k_out; ++j) {
      const PersonState& o = snapshot[static_cast<std::size_t>(out[j].second)];
      neighbors.push_back({o.position, o.velocity, o.radius, o.id});
    }
  }

  /// One step of the social force or ORCA model for walker i.
  void velocity_model_step(std::size_t i, const Vec2& target_in, double speed) {
    PersonState& p = people[i];
    Walker& w = walkers[i];
    const WalkerDef& wd = scenario.walker;
    Vec2 target = target_in;
    if (wd.model == WalkerModelKind::Orca && wd.orca.sway_deg > 0.0) {
      // Fluctuation of the preferred direction: an Ornstein-Uhlenbeck angle (stationary sd sway_deg,
      // correlation time sway_time), the target turned by it about the walker.
      if (sway.size() < people.size()) sway.resize(people.size(), 0.0);
      const double a = std::exp(-scenario.dt / wd.orca.sway_time);
      double& th = sway[i];
      th =
          a * th + wd.orca.sway_deg * (std::numbers::pi / 180.0) * std::sqrt(1.0 - a * a) * sway_rng.normal();
      const double c = std::cos(th), sn = std::sin(th);
      const Vec2 d = target - p.position;
      target = p.position + Vec2(c * d.x() - sn * d.y(), sn * d.x() + c * d.y());
    }
    detail::AgentInput in;
    in.position = p.position;
    in.velocity = p.velocity;
    in.heading = w.state.heading;
    in.radius = p.radius;
    in.target = target;
    in.preferred_speed = speed;
    in.dt = scenario.dt;
    Vec2 v;
    if (wd.model == WalkerModelKind::SocialForce) {
      gather(i, wd.social_force.range, wd.social_force.max_neighbors);
      if (w.jammed) {
        SocialForceDef jam = wd.social_force;
        jam.a_people = std::min(jam.a_people, jam.jammed_a_people);
        v = detail::social_force_step(jam, in, neighbors, obstacle_points);
      } else {
        v = detail::social_force_step(wd.social_force, in, neighbors, obstacle_points);
      }
    } else {
      // ORCA: standing people do not reciprocate; they are avoided like obstacles (whole avoidance).
      gather(i, std::max(0.0, wd.orca.neighbor_distance - p.radius), wd.orca.max_neighbors, true);
      if (w.jammed) {
        OrcaDef jam = wd.orca;
        jam.time_horizon = std::min(jam.time_horizon, jam.jammed_time_horizon);
        jam.personal_space = std::min(jam.personal_space, jam.jammed_personal_space);
        v = detail::orca_step(jam, in, neighbors, obstacle_points, orca_lines);
      } else {
        v = detail::orca_step(wd.orca, in, neighbors, obstacle_points, orca_lines);
      }
    }
    const double s = v.norm();
    w.state.speed = s;
    if (s > 0.05) w.state.heading = v / s;
    // Ground truth "reacting": the interactions turned the walker off the direction to its target.
    const Vec2 to = target - p.position;
    p.reacting = false;
    p.reacting_to_obstacle = p.reacting_to_person = -1;
    if (s > 0.05 && to.norm() > 1e-6 && v.dot(to) < std::cos(kReactAngle) * s * to.norm()) {
      double best = wd.reaction_distance;  // the nearest surface within the reaction distance
      for (const auto& nb : neighbors) {
        const double d = (nb.position - p.position).norm() - nb.radius - p.radius;
        if (d < best) best = d, p.reacting = true, p.reacting_to_person = nb.id, p.reacting_to_obstacle = -1;
      }
      for (const auto& op : obstacle_points) {
        const double d = (op.surface - p.position).norm() - p.radius;
        if (d < best)
          best = d, p.reacting = true, p.reacting_to_person = -1, p.reacting_to_obstacle = op.obstacle;
      }
    }
    bodies[i]->SetLinearVelocity(b2v(v));
  }

  /// Replayed people to their recorded state at time t; their bodies follow (absent: disabled).
  void sync_replay(double t) {
    if (!replay.size()) return;
    replay.update(t, people, obstacles);
    for (std::size_t i = n_simulated; i < people.size(); ++i) {
      bodies[i]->SetTransform(b2v(people[i].position), 0.0f);
      bodies[i]->SetLinearVelocity(b2v(people[i].velocity));
      bodies[i]->SetEnabled(people[i].present);
    }
  }

  void step_once() {
    const double dt = scenario.dt;
    snapshot = people;
    grid.set_people(snapshot, scenario.walker.model != WalkerModelKind::Reactive);
    for (std::size_t k = 0; k < replay.size(); ++k) {  // kinematic: reach the next sample point
      const std::size_t i = n_simulated + k;
      if (people[i].present) {
        bool next_present = false;
        const Vec2 next = replay.position_at(k, static_cast<double>(step + 1) * dt, &next_present);
        if (next_present) bodies[i]->SetLinearVelocity(b2v((next - people[i].position) / dt));
      }
    }
    for (std::size_t i = 0; i < n_simulated; ++i) {
      PersonState& p = people[i];
      if (p.stationary) continue;
      Walker& w = walkers[i];
      const double dist = (p.goal - p.position).norm();
      if (!w.finished && dist < scenario.walker.goal_tolerance) next_goal(i);
      const double speed = w.finished ? 0.0 : p.preferred_speed;
      const Vec2 target = route_target(i);
      if (scenario.walker.model != WalkerModelKind::Reactive) {
        velocity_model_step(i, target, speed);
        continue;
      }
      perceive(i);
      const auto r = detail::walker_step(model, p.position, p.radius, target, speed, percepts, w.state);
      p.reacting = r.reacting;
      p.reacting_to_obstacle = r.reacting_to_obstacle;
      p.reacting_to_person = r.reacting_to_person;
      const Vec2 v = w.state.speed * w.state.heading;
      bodies[i]->SetLinearVelocity(b2v(v));
    }
    RobotState robot_next;
    if (scenario.robot.has_goal) {
      robot_next = next_robot_state();
      robot->SetLinearVelocity(b2v((Vec2(robot_next.pose.x, robot_next.pose.y) - robot_pos()) / dt));
    }
    world.Step(static_cast<float>(dt), kVelocityIterations, kPositionIterations);
    ++step;
    sync_replay(static_cast<double>(step) * dt);
    if (scenario.robot.has_goal) commit_robot(robot_next);
    for (std::size_t i = 0; i < n_simulated; ++i) {
      PersonState& p = people[i];
      if (p.stationary) continue;
      const b2Vec2 x = bodies[i]->GetPosition();
      const b2Vec2 v = bodies[i]->GetLinearVelocity();
      p.position = {x.x, x.y};
      p.velocity = {v.x, v.y};
      Walker& w = walkers[i];
      if (w.finished) continue;
      w.replan_timer += dt;
      if ((p.position - w.anchor).norm() >= kImmobileMove) {
        w.anchor = p.position;
        w.immobile = 0.0;
        w.still_time = 0.0;
        w.jammed = false;
      } else {
        w.immobile += dt;
        w.still_time += dt;
        stats.max_stuck_s = std::max(stats.max_stuck_s, w.immobile);
      }
      const double dist = (p.goal - p.position).norm();
      if (dist < w.best_dist - kProgress) {
        w.best_dist = dist;
        w.stuck_time = 0.0;
      } else {
        w.stuck_time += dt;
      }
      if (w.stuck_time > scenario.walker.stuck_time || w.still_time > scenario.walker.stuck_time) on_stuck(i);
    }
  }
};

World::World(const Scenario& scenario, std::uint64_t seed) : impl_(std::make_unique<Impl>()) {
  if (scenario.dataset.format != DatasetFormat::None && !scenario.dataset.resolved)
    throw InputError(Diagnostic{scenario.path.empty() ? "<scenario>" : scenario.path, scenario.dataset.line,
                                "dataset",
                                "the dataset is not loaded: call sim::load_dataset (sim::load_scenario "
                                "does) on the scenario first"});
  impl_->scenario = scenario;
  impl_->seed = seed;
  impl_->rng = Rng::stream(seed, 0);
  impl_->sway_rng = Rng::stream(seed, 3);  // streams 1, 2: the episode's LiDAR and tracker noise
  impl_->build();
}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::step() {
  impl_->step_once();
}
double World::time() const {
  return static_cast<double>(impl_->step) * impl_->scenario.dt;
}
std::int64_t World::step_index() const {
  return impl_->step;
}
const Scenario& World::scenario() const {
  return impl_->scenario;
}
std::uint64_t World::seed() const {
  return impl_->seed;
}
const std::vector<Obstacle>& World::obstacles() const {
  return impl_->obstacles;
}
const std::vector<PersonState>& World::people() const {
  return impl_->people;
}
const WalkerStats& World::walker_stats() const {
  return impl_->stats;
}
Pose2 World::robot_pose() const {
  return impl_->robot_state.pose;
}
void World::set_robot_command(double v, double omega) {
  impl_->cmd_v = std::isfinite(v) ? v : 0.0;
  impl_->cmd_omega = std::isfinite(omega) ? omega : 0.0;
}
const RobotState& World::robot_state() const {
  return impl_->robot_state;
}
bool World::robot_moving() const {
  return impl_->scenario.robot.has_goal;
}
const std::optional<RobotContact>& World::robot_contact() const {
  return impl_->contact;
}
std::int64_t World::robot_touches() const {
  return impl_->touches;
}

}  // namespace crowdsight::sim
