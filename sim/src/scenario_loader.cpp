#include <crowdsight/sim/dataset.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include "yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

namespace crowdsight::sim {

std::string Diagnostic::str() const {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  s += ": ";
  if (!key.empty()) s += key + ": ";
  return s + message;
}

namespace {
std::string join(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const auto& d : ds) s += (s.empty() ? "" : "\n") + d.str();
  return s;
}
}  // namespace

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join(diagnostics)), diagnostics_(std::move(diagnostics)) {}
InputError::InputError(Diagnostic diagnostic) : InputError(std::vector<Diagnostic>{std::move(diagnostic)}) {}

namespace {

using detail::MapReader;
using detail::Sink;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kMaxGenerated = 10000;  ///< random obstacles per generator (placement is O(n^2))

/// A value given either as a number `v` or as a range `[lo, hi]`.
template <class T>
bool read_range(MapReader& m, Sink& sink, const std::string& k, T& lo, T& hi) {
  YAML::Node n = m.child(k);
  if (!n.IsDefined()) return false;
  if (n.IsSequence()) {
    if (n.size() != 2) {
      sink.error(n, m.key(k), "expected a number or a range [min, max]");
      return false;
    }
    T a{}, b{};
    // Both ends are decoded (and both errors reported) before either failure returns.
    const bool ok_a = detail::decode(sink, n[0], m.key(k) + "[0]", a);
    const bool ok_b = detail::decode(sink, n[1], m.key(k) + "[1]", b);
    if (!ok_a || !ok_b) return false;
    if (b < a) {
      sink.error(n, m.key(k), "range [min, max] has max < min");
      return false;
    }
    lo = a, hi = b;
    return true;
  }
  T v{};
  if (!detail::decode(sink, n, m.key(k), v)) return false;
  lo = hi = v;
  return true;
}

void read_obstacle(Sink& sink, const YAML::Node& item, const std::string& path, Scenario& s) {
  MapReader m(sink, item, path);
  if (!m.ok()) return;
  if (item.size() != 1) {
    sink.error(item, path, "expected exactly one of circle, box, polygon, wall, random");
    return;
  }
  const std::string kind = item.begin()->first.Scalar();
  const std::string kp = m.key(kind);
  if (kind == "circle") {
    MapReader c(sink, m.child(kind), kp);
    ObstacleDef o;
    o.type = ShapeType::Circle;
    o.line = c.line();
    c.require("center", o.center);
    if (c.require("radius", o.radius) && !(o.radius > 0))
      sink.error(c.node()["radius"], c.key("radius"), "radius must be > 0, got " + MapReader::fmt(o.radius));
    c.finish();
    s.obstacles.push_back(o);
  } else if (kind == "box") {
    MapReader c(sink, m.child(kind), kp);
    ObstacleDef o;
    o.type = ShapeType::Box;
    o.line = c.line();
    c.require("center", o.center);
    Vec2 size{0.4, 0.4};
    if (c.require("size", size) && !(size.x() > 0 && size.y() > 0))
      sink.error(c.node()["size"], c.key("size"), "box sides must be > 0");
    o.half_extents = size / 2.0;
    double deg = 0.0;
    c.get("angle_deg", deg);
    o.angle = deg * kDeg;
    c.finish();
    s.obstacles.push_back(o);
  } else if (kind == "wall") {
    // A wall is a thin box from `from` to `to`.
    MapReader c(sink, m.child(kind), kp);
    Vec2 a = Vec2::Zero(), b = Vec2::Zero();
    double thickness = 0.15;
    const bool ok_from = c.require("from", a);  // both read: a wall missing both ends gets both errors
    const bool ok_to = c.require("to", b);
    const bool ok = ok_from && ok_to;
    c.get_in("thickness", thickness, 0.0, 10.0, true);
    c.finish();
    if (!ok) return;
    if ((b - a).norm() < 1e-6) {
      sink.error(c.node(), kp, "wall has zero length (from == to)");
      return;
    }
    ObstacleDef o;
    o.type = ShapeType::Box;
    o.line = c.line();
    o.center = (a + b) / 2.0;
    o.half_extents = {(b - a).norm() / 2.0, thickness / 2.0};
    o.angle = std::atan2(b.y() - a.y(), b.x() - a.x());
    s.obstacles.push_back(o);
  } else if (kind == "polygon") {
    YAML::Node n = m.child(kind);
    ObstacleDef o;
    o.type = ShapeType::Polygon;
    o.line = Sink::line_of(n);
    if (!detail::decode(sink, n, kp, o.vertices)) return;
    s.obstacles.push_back(o);
  } else if (kind == "random") {
    MapReader c(sink, m.child(kind), kp);
    ObstacleGeneratorDef g;
    g.line = c.line();
    if (!c.has("count")) sink.error(c.node(), c.key("count"), "required key is missing");
    read_range(c, sink, "count", g.count_min, g.count_max);
    read_range(c, sink, "size", g.size_min, g.size_max);
    c.get_in("box_fraction", g.box_fraction, 0.0, 1.0);
    c.get_in("keepout", g.keepout_radius, 0.0, 1e3);
    c.get_in("margin", g.margin, 0.0, 1e3);
    c.finish();
    if (g.count_min < 0)
      sink.error(c.node()["count"], c.key("count"), "count must be >= 0");
    else if (g.count_max > kMaxGenerated)
      sink.error(c.node()["count"], c.key("count"), "count must be <= " + std::to_string(kMaxGenerated));
    if (!(g.size_min > 0)) sink.error(c.node()["size"], c.key("size"), "size must be > 0");
    s.obstacle_generators.push_back(g);
  } else {
    sink.error(item.begin()->first, kp,
               "unknown obstacle kind (expected circle, box, polygon, wall or random)");
  }
}

/// walker.model, walker.route and the models' sub-sections (issue 13).
void read_walker_models(Sink& sink, MapReader& w, WalkerDef& d) {
  w.get_choice("model", d.model,
               {{"reactive", WalkerModelKind::Reactive},
                {"social_force", WalkerModelKind::SocialForce},
                {"orca", WalkerModelKind::Orca}});
  w.get_choice("route", d.route,
               {{"auto", RouteMode::Auto}, {"straight", RouteMode::Straight}, {"astar", RouteMode::AStar}});
  w.get_in("route_cell", d.route_cell, 0.02, 2.0);
  w.get_in("route_clearance", d.route_clearance, 0.0, 5.0);
  w.get_in("route_lookahead", d.route_lookahead, 0.0, 1e3, true);
  w.get_in("stuck_time", d.stuck_time, 0.0, 1e6, true);
  if (w.has("social_force")) {
    MapReader m(sink, w.child("social_force"), w.key("social_force"));
    auto& f = d.social_force;
    m.get_in("tau", f.tau, 0.0, 100.0, true);
    m.get_in("a_people", f.a_people, 0.0, 1e4);
    m.get_in("b_people", f.b_people, 0.0, 100.0, true);
    m.get_in("lambda", f.lambda, 0.0, 1.0);
    m.get_in("a_obstacle", f.a_obstacle, 0.0, 1e4);
    m.get_in("b_obstacle", f.b_obstacle, 0.0, 100.0, true);
    m.get_in("body_k", f.body_k, 0.0, 1e7);
    m.get_in("friction_kappa", f.friction_kappa, 0.0, 1e7);
    m.get_in("range", f.range, 0.0, 100.0);
    m.get_in("max_neighbors", f.max_neighbors, 0, 1000);
    m.get_in("max_speed_factor", f.max_speed_factor, 0.0, 10.0, true);
    m.get_in("jammed_a_people", f.jammed_a_people, 0.0, 1e4);
    m.finish();
  } else {
    w.child("social_force");
  }
  if (w.has("orca")) {
    MapReader m(sink, w.child("orca"), w.key("orca"));
    auto& o = d.orca;
    m.get_in("time_horizon", o.time_horizon, 0.0, 100.0, true);
    m.get_in("time_horizon_obstacle", o.time_horizon_obstacle, 0.0, 100.0, true);
    m.get_in("neighbor_distance", o.neighbor_distance, 0.0, 100.0);
    m.get_in("max_neighbors", o.max_neighbors, 0, 1000);
    m.get_in("personal_space", o.personal_space, 0.0, 10.0);
    m.get_in("max_speed_factor", o.max_speed_factor, 0.0, 10.0, true);
    m.get_in("accel_max", o.accel_max, 0.0, 1e3, true);
    m.get_in("jammed_time_horizon", o.jammed_time_horizon, 0.0, 100.0, true);
    m.get_in("jammed_personal_space", o.jammed_personal_space, 0.0, 10.0);
    m.get_in("sway_deg", o.sway_deg, 0.0, 90.0);
    m.get_in("sway_time", o.sway_time, 0.0, 1e3, true);
    m.finish();
  } else {
    w.child("orca");
  }
}

void read_person(Sink& sink, const YAML::Node& item, const std::string& path, Scenario& s) {
  MapReader m(sink, item, path);
  if (!m.ok()) return;
  if (m.has("random")) {
    MapReader c(sink, m.child("random"), m.key("random"));
    CrowdGeneratorDef g;
    g.line = c.line();
    c.get_in("count", g.count, 0, 100000);
    c.get_in("stationary", g.stationary_count, 0, 100000);
    c.get_in("radius", g.radius, 0.0, 10.0, true);
    if (read_range(c, sink, "speed", g.speed_min, g.speed_max) && !(g.speed_min > 0))
      sink.error(c.node()["speed"], c.key("speed"),
                 "walking speed must be > 0 (use stationary: for standing people)");
    if (Vec2 normal; c.get("speed_normal", normal)) {  // [mean, sd] m/s
      if (!(normal.x() > 0 && normal.x() <= 20 && normal.y() >= 0 && normal.y() <= normal.x()))
        sink.error(c.node()["speed_normal"], c.key("speed_normal"),
                   "expected [mean, sd] with 0 < mean <= 20, 0 <= sd <= mean");
      else
        g.speed_mean = normal.x(), g.speed_sd = normal.y();
    }
    c.get_in("keepout", g.keepout_radius, 0.0, 1e3);
    c.finish();
    m.finish();
    s.crowd_generators.push_back(g);
    return;
  }
  PersonDef p;
  p.line = m.line();
  m.require("start", p.start);
  m.get_in("radius", p.radius, 0.0, 10.0, true);
  m.get_in("speed", p.speed, 0.0, 20.0);
  if (m.has("waypoints")) {
    p.goal_policy = GoalPolicy::Waypoints;
    if (m.get("waypoints", p.waypoints) && p.waypoints.empty())
      sink.error(m.node()["waypoints"], m.key("waypoints"), "waypoint list is empty");
  }
  m.get("loop", p.loop);
  m.get_in("jitter_m", p.jitter, 0.0, 100.0);
  if (m.get_choice("start_phase", p.random_phase, {{"start", false}, {"random", true}})) {
    if (p.random_phase && p.goal_policy != GoalPolicy::Waypoints)
      sink.error(m.node()["start_phase"], m.key("start_phase"), "start_phase: random needs waypoints:");
  }
  std::string goals;
  if (m.get("goals", goals)) {
    if (goals == "random") {
      if (p.goal_policy == GoalPolicy::Waypoints)
        sink.error(m.node()["goals"], m.key("goals"), "give either goals: random or waypoints, not both");
    } else {
      sink.error(m.node()["goals"], m.key("goals"),
                 "expected 'random' (or give waypoints:), got '" + goals + "'");
    }
  }
  m.finish();
  s.people.push_back(p);
}

/// SectionReader over a MapReader (sections parsed by other libraries; scenario_loader.hpp).
class MapSectionReader final : public SectionReader {
 public:
  MapSectionReader(Sink& sink, MapReader& m, std::string name) : sink_(sink), m_(m), name_(std::move(name)) {}
  const std::string& name() const override { return name_; }
  int line(const std::string& key) const override {
    if (!key.empty() && m_.has(key)) return Sink::line_of(m_.node()[key]);
    return m_.line();
  }
  bool has(const std::string& key) const override { return m_.has(key); }
  bool get(const std::string& key, bool& out) override { return m_.get(key, out); }
  bool get(const std::string& key, std::string& out) override { return m_.get(key, out); }
  bool get_in(const std::string& key, double& out, double lo, double hi, bool strict_lo) override {
    return m_.get_in(key, out, lo, hi, strict_lo);
  }
  bool get_in(const std::string& key, int& out, int lo, int hi) override {
    return m_.get_in(key, out, lo, hi);
  }
  void error(const std::string& key, const std::string& message) override {
    sink_.error(line(key), key.empty() ? name_ : m_.key(key), message);
  }

 private:
  Sink& sink_;
  MapReader& m_;
  std::string name_;
};

/// The registered extra sections of `r` (always asked for, so that typos get a did-you-mean).
/// Returns the names of the required sections that are missing.
std::vector<std::string> read_extra_sections(Sink& sink, MapReader& r, const SectionParsers& sections) {
  std::vector<std::string> missing;
  for (const auto& p : sections) {
    const bool present = r.has(p.name);
    YAML::Node n = r.child(p.name);
    if (!present) {
      if (p.required) missing.push_back(p.name);
      continue;
    }
    MapReader m(sink, n, p.name);
    if (!m.ok()) continue;
    MapSectionReader reader(sink, m, p.name);
    if (p.parse) p.parse(reader);
    m.finish();
  }
  return missing;
}

/// `dataset: {format: ewap|csv, path: ..., ...}` (issue 5); relative paths are relative to the scenario file.
void read_dataset(Sink& sink, MapReader& root, Scenario& s) {
  MapReader m(sink, root.child("dataset"), "dataset");
  if (!m.ok()) return;
  DatasetDef& d = s.dataset;
  d.line = m.line();
  d.whole_recording = !root.has("duration");
  std::string format;
  if (m.require("format", format)) {
    if (format == "ewap")
      d.format = DatasetFormat::Ewap;
    else if (format == "csv")
      d.format = DatasetFormat::Csv;
    else
      sink.error(m.node()["format"], m.key("format"), "expected ewap or csv, got '" + format + "'");
  }
  const auto dir = std::filesystem::path(sink.file()).parent_path();
  auto resolve = [&](std::string& p) {
    if (!p.empty() && p != "none" && std::filesystem::path(p).is_relative())
      p = (dir / p).lexically_normal().string();
  };
  if (m.require("path", d.path)) resolve(d.path);
  if (m.get("map", d.map)) {
    resolve(d.map);
    if (d.format == DatasetFormat::Csv)
      sink.error(m.node()["map"], m.key("map"),
                 "map: is for ewap datasets; list a csv dataset's obstacles under obstacles:");
  }
  m.get_in("frame_rate", d.frame_rate, 0.0, 1e6, true);
  m.get_in("start", d.start, 0.0, 1e9);
  m.get_in("person_radius", d.person_radius, 0.0, 10.0, true);
  m.get_in("map_threshold", d.map_threshold, 0, 254);
  m.get_in("map_block_px", d.map_block_px, 1, 1000);
  m.get("label_reactions", d.label_reactions);
  m.get_in("reaction_turn_rate", d.reaction_turn_rate, 0.0, 100.0);
  m.get_in("reaction_distance", d.reaction_distance, 0.0, 100.0, true);
  m.finish();
}

/// The entries of a YAML list (obstacles:, people:), each read by `read` into `out` (a random: entry adds
/// nothing there); what an entry adds remembers its index in the file's list, for messages.
template <class T, class Read>
void read_list(Sink& sink, const YAML::Node& list, const std::string& name, Scenario& s, std::vector<T>& out,
               Read&& read) {
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::size_t before = out.size();
    read(sink, list[i], name + "[" + std::to_string(i) + "]", s);
    for (std::size_t k = before; k < out.size(); ++k) out[k].source_index = static_cast<int>(i);
  }
}

/// "obstacles[k]" / "people[k]" with k the entry's index in the file's list (authored entries after a
/// `random:` one are not at their index in Scenario::obstacles / people).
template <class T>
std::string list_key(const char* name, const std::vector<T>& items, std::size_t i) {
  const int k = items[i].source_index;
  return std::string(name) + "[" + std::to_string(k >= 0 ? k : static_cast<int>(i)) + "]";
}

void read_root(Sink& sink, const YAML::Node& root, Scenario& s, const SectionParsers& sections) {
  MapReader r(sink, root, "");
  if (!r.ok()) {
    if (!root.IsDefined() || root.IsNull()) sink.error(0, "", "file is empty (expected a scenario mapping)");
    return;
  }
  r.get("name", s.name);
  r.get("seed", s.seed);
  r.get_in("dt", s.dt, 0.0, 1.0, true);
  r.get_in("duration", s.duration, 0.0, 1e6, true);

  if (r.has("world")) {
    MapReader w(sink, r.child("world"), "world");
    w.require("min", s.bounds.min);
    w.require("max", s.bounds.max);
    w.get("walls", s.bounds.walls);
    w.finish();
    if (!(s.bounds.max.x() > s.bounds.min.x() && s.bounds.max.y() > s.bounds.min.y()))
      sink.error(w.node(), "world", "world.max must be greater than world.min in x and y");
  } else if (r.has("dataset")) {
    s.dataset.auto_bounds = true;  // bounds from the data, set by load_dataset (dataset.hpp)
    s.bounds.min = {-1e5, -1e5};
    s.bounds.max = {1e5, 1e5};
    s.bounds.walls = false;
  } else {
    sink.error(root, "world", "required key is missing");
  }
  if (r.has("dataset")) read_dataset(sink, r, s);

  if (YAML::Node obs = r.child("obstacles"); obs.IsDefined() && !obs.IsNull()) {
    if (!obs.IsSequence())
      sink.error(obs, "obstacles", "expected a list");
    else
      read_list(sink, obs, "obstacles", s, s.obstacles, read_obstacle);
  }
  if (YAML::Node ppl = r.child("people"); ppl.IsDefined() && !ppl.IsNull()) {
    if (!ppl.IsSequence())
      sink.error(ppl, "people", "expected a list");
    else
      read_list(sink, ppl, "people", s, s.people, read_person);
  }
  if (r.has("walker")) {
    MapReader w(sink, r.child("walker"), "walker");
    auto& d = s.walker;
    w.get_in("reaction_distance", d.reaction_distance, 0.0, 100.0, true);
    double fov_deg = d.reaction_fov / kDeg;
    if (w.get_in("reaction_fov_deg", fov_deg, 0.0, 360.0, true)) d.reaction_fov = fov_deg * kDeg;
    w.get_in("repulsion_gain", d.repulsion_gain, 0.0, 1e3);
    double turn_deg = d.turn_rate_max / kDeg;
    if (w.get_in("turn_rate_max_deg", turn_deg, 0.0, 1e5, true)) d.turn_rate_max = turn_deg * kDeg;
    w.get_in("accel_max", d.accel_max, 0.0, 1e3, true);
    w.get_in("goal_tolerance", d.goal_tolerance, 0.0, 100.0, true);
    w.get_in("goal_min_distance", d.goal_min_distance, 0.0, 1e3);
    read_walker_models(sink, w, d);
    w.finish();
  }
  if (r.has("robot")) {
    MapReader w(sink, r.child("robot"), "robot");
    s.robot.line = w.line();
    // `start` (issue 12, moving robot) is another name for `pose`; not both.
    const bool has_start = w.has("start");
    if (has_start && w.has("pose")) {
      sink.error(w.child("start"), "robot.start", "give either pose or start, not both");
      (void)w.child("pose");  // reported above: not also an unknown key
    }
    const std::string pk = has_start ? "start" : "pose";
    YAML::Node pose = w.child(pk);
    if (pose.IsDefined()) {
      if (!pose.IsSequence() || (pose.size() != 2 && pose.size() != 3)) {
        sink.error(pose, "robot." + pk, "expected [x, y] or [x, y, yaw_deg]");
      } else {
        double yaw_deg = 0.0;
        detail::decode(sink, pose[0], "robot." + pk + "[0]", s.robot.x);
        detail::decode(sink, pose[1], "robot." + pk + "[1]", s.robot.y);
        if (pose.size() == 3 && detail::decode(sink, pose[2], "robot." + pk + "[2]", yaw_deg))
          s.robot.yaw = yaw_deg * kDeg;
      }
    }
    w.get_in("radius", s.robot.radius, 0.0, 10.0, true);
    if (YAML::Node goal = w.child("goal"); goal.IsDefined()) {
      s.robot.goal_line = Sink::line_of(goal);
      if (!goal.IsSequence() || goal.size() != 2) {
        sink.error(goal, "robot.goal", "expected [x, y]");
      } else {
        double gx = 0, gy = 0;
        const bool ok_x = detail::decode(sink, goal[0], "robot.goal[0]", gx);  // both errors reported
        const bool ok_y = detail::decode(sink, goal[1], "robot.goal[1]", gy);
        if (ok_x && ok_y) {
          s.robot.goal = {gx, gy};
          s.robot.has_goal = true;
        }
      }
    }
    w.get_in("goal_tolerance", s.robot.goal_tolerance, 0.0, 100.0, true);
    w.get_in("v_max", s.robot.v_max, 0.0, 100.0, true);
    w.get_in("accel_max", s.robot.accel_max, 0.0, 1e3, true);
    double omega_deg = s.robot.omega_max / kDeg;
    if (w.get_in("omega_max_deg", omega_deg, 0.0, 1e5, true)) s.robot.omega_max = omega_deg * kDeg;
    double alpha_deg = s.robot.alpha_max / kDeg;
    if (w.get_in("alpha_max_deg", alpha_deg, 0.0, 1e6, true)) s.robot.alpha_max = alpha_deg * kDeg;
    w.finish();
  }
  if (r.has("lidar")) {
    MapReader w(sink, r.child("lidar"), "lidar");
    auto& d = s.lidar;
    w.get_in("rays", d.rays, 1, 100000);
    double fov_deg = d.fov / kDeg;
    if (w.get_in("fov_deg", fov_deg, 0.0, 360.0, true)) d.fov = fov_deg * kDeg;
    w.get_in("range_max", d.range_max, 0.0, 1e3, true);
    w.get_in("rate_hz", d.rate_hz, 0.0, 1e4, true);
    w.get_in("noise_sigma", d.noise_sigma, 0.0, 10.0);
    w.finish();
  }
  if (r.has("tracker")) {
    MapReader w(sink, r.child("tracker"), "tracker");
    w.get_in("min_hits", s.tracker.min_hits, 1, 100000);
    w.get_in("position_noise", s.tracker.position_noise, 0.0, 10.0);
    w.get_in("velocity_noise", s.tracker.velocity_noise, 0.0, 10.0);
    w.finish();
  }
  read_extra_sections(sink, r, sections);
  r.finish();
}

}  // namespace

// ------------------------------------------------------------------------------------------------
// Semantic validation

namespace {

bool inside_bounds(const Bounds& b, const Vec2& p, double margin) {
  return p.x() >= b.min.x() + margin && p.x() <= b.max.x() - margin && p.y() >= b.min.y() + margin &&
         p.y() <= b.max.y() - margin;
}

/// Signed distance from p to an authored obstacle (negative inside).
double obstacle_distance(const ObstacleDef& o, const Vec2& p) {
  switch (o.type) {
    case ShapeType::Circle:
      return (p - o.center).norm() - o.radius;
    case ShapeType::Box: {
      const double c = std::cos(-o.angle), s = std::sin(-o.angle);
      const Vec2 d = p - o.center;
      const Vec2 l{c * d.x() - s * d.y(), s * d.x() + c * d.y()};
      const Vec2 q = l.cwiseAbs() - o.half_extents;
      return q.cwiseMax(0.0).norm() + std::min(std::max(q.x(), q.y()), 0.0);
    }
    case ShapeType::Polygon: {
      double best = 1e300;
      bool inside = true;
      const auto& v = o.vertices;
      for (std::size_t i = 0; i < v.size(); ++i) {
        const Vec2 a = v[i], b = v[(i + 1) % v.size()];
        const Vec2 e = b - a;
        const double t = std::clamp((p - a).dot(e) / std::max(e.squaredNorm(), 1e-12), 0.0, 1.0);
        best = std::min(best, (p - (a + t * e)).norm());
        if (e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x()) < 0) inside = false;
      }
      return inside ? -best : best;
    }
  }
  return 1e300;
}

}  // namespace

namespace {

/// Source lines of keys whose checks span several sections (0 = scenario built in code).
struct SourceLines {
  int robot_pose = 0;
  int lidar_rate = 0;
};

/// Line of root[k0][k1], else of root[k0], else `fallback`; const lookups only (no node insertion).
int line_at(const YAML::Node& root, const char* k0, const char* k1, int fallback = 0) {
  if (!root.IsMap()) return fallback;
  const YAML::Node a = root[k0];
  if (!a.IsDefined()) return fallback;
  if (a.IsMap()) {
    const YAML::Node b = a[k1];
    if (b.IsDefined()) return Sink::line_of(b);
  }
  return Sink::line_of(a);
}

SourceLines source_lines(const YAML::Node& root) {
  SourceLines l;
  l.robot_pose = line_at(root, "robot", "pose");
  if (l.robot_pose == line_at(root, "robot", ""))
    l.robot_pose = line_at(root, "robot", "start");  // no pose: start
  l.lidar_rate = line_at(root, "lidar", "rate_hz", line_at(root, "dt", ""));
  return l;
}

/// List entries (their index in the file's obstacles: / people: list) whose own keys had errors: their
/// values may be defaults, so the semantic checks leave them out, and check nothing against them.
struct BrokenEntries {
  std::set<int> obstacles, people;
};

std::vector<Diagnostic> validate_with_lines(const Scenario& s, const SourceLines& lines,
                                            const BrokenEntries& broken = {});

}  // namespace

std::vector<Diagnostic> validate_scenario(const Scenario& s) {
  return validate_with_lines(s, {});
}

std::string identical_seeds_warning(const Scenario& s) {
  // Everything that draws from a seed's random streams (sim/world.cpp, lidar.cpp, tracker.cpp).
  // Recorded people are replayed as recorded: `replay` varies the robot's pose, not the seed.
  if (s.dataset.format != DatasetFormat::None) return "";
  for (const auto& g : s.obstacle_generators)
    if (g.count_max > 0) return "";
  for (const auto& g : s.crowd_generators)
    if (g.count + g.stationary_count > 0) return "";
  for (const auto& p : s.people) {
    if (p.jitter > 0 || p.random_phase) return "";
    if (p.speed > 0 && p.goal_policy == GoalPolicy::RandomGoals) return "";
  }
  if (s.lidar.noise_sigma > 0 || s.tracker.position_noise > 0 || s.tracker.velocity_noise > 0) return "";
  return "every seed gives the same episode: no random obstacles or people, no random goals, no jitter_m or "
         "start_phase: random on the authored people and no sensor noise; a batch over seeds repeats one "
         "episode";
}

std::string no_walkers_warning(const Scenario& s) {
  if (s.dataset.format != DatasetFormat::None) return "";  // recorded people
  int walking = 0, standing = 0;
  for (const auto& p : s.people) (p.speed > 0 ? walking : standing)++;
  for (const auto& g : s.crowd_generators) walking += g.count, standing += g.stationary_count;
  if (walking > 0) return "";
  return standing > 0
             ? "no walking people (only standing ones): nobody swerves, so the predictor has nothing "
               "to read and every occlusion metric but the memory's is empty"
             : "no people: nobody swerves, so the predictor has nothing to read and every occlusion "
               "metric but the memory's is empty";
}

std::string fixed_robot_warning(const Scenario& s) {
  if (s.robot.has_goal) return "";
  const RobotDef d;
  std::string keys;
  auto add = [&](bool differs, const char* k) {
    if (differs) keys += std::string(keys.empty() ? "" : ", ") + k;
  };
  add(s.robot.goal_tolerance != d.goal_tolerance, "goal_tolerance");
  add(s.robot.v_max != d.v_max, "v_max");
  add(s.robot.accel_max != d.accel_max, "accel_max");
  add(s.robot.omega_max != d.omega_max, "omega_max_deg");
  add(s.robot.alpha_max != d.alpha_max, "alpha_max_deg");
  if (keys.empty()) return "";
  return "robot: " + keys + " set, but without robot.goal the robot stays fixed and they are not used";
}

namespace {

std::vector<Diagnostic> validate_with_lines(const Scenario& s, const SourceLines& lines,
                                            const BrokenEntries& broken) {
  Sink sink(s.path.empty() ? "<scenario>" : s.path);
  const auto broken_obstacle = [&](std::size_t j) {
    return broken.obstacles.count(s.obstacles[j].source_index) > 0;
  };
  const Bounds& b = s.bounds;
  const Vec2 robot{s.robot.x, s.robot.y};
  if (!inside_bounds(b, robot, s.robot.radius))
    sink.error(lines.robot_pose, "robot.pose", "robot is outside the world bounds");
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    if (broken_obstacle(i)) continue;
    const auto& o = s.obstacles[i];
    const std::string key = list_key("obstacles", s.obstacles, i);
    if (o.type == ShapeType::Polygon) {
      const auto& v = o.vertices;
      if (v.size() < 3 || v.size() > 8) {
        sink.error(o.line, key, "polygon needs 3 to 8 vertices, got " + std::to_string(v.size()));
        continue;
      }
      double area2 = 0.0;
      bool convex = true;
      for (std::size_t k = 0; k < v.size(); ++k) {
        const Vec2 a = v[k], bb = v[(k + 1) % v.size()], c = v[(k + 2) % v.size()];
        area2 += a.x() * bb.y() - bb.x() * a.y();
        const Vec2 e1 = bb - a, e2 = c - bb;
        if (e1.x() * e2.y() - e1.y() * e2.x() < -1e-12) convex = false;
      }
      if (area2 < 0) {
        sink.error(o.line, key, "polygon vertices must be counter-clockwise");
        continue;
      }
      if (area2 < 1e-6) {
        sink.error(o.line, key, "polygon has (near) zero area");
        continue;
      }
      if (!convex) {
        sink.error(o.line, key, "polygon must be convex (split it into several)");
        continue;
      }
      for (const auto& p : v)
        if (!inside_bounds(b, p, -1e-9)) {
          sink.error(o.line, key, "polygon vertex is outside the world bounds");
          break;
        }
    } else {
      const double r = o.type == ShapeType::Circle ? o.radius : 0.0;
      if (!inside_bounds(b, o.center, r - 1e-9))
        sink.error(o.line, key, "obstacle is outside the world bounds");
    }
    if (obstacle_distance(o, robot) < s.robot.radius)
      sink.error(o.line, key, "the robot is inside (or touching) this obstacle");
    if (s.robot.has_goal && (o.type != ShapeType::Polygon || o.vertices.size() >= 3) &&
        obstacle_distance(o, s.robot.goal) < s.robot.radius)
      sink.error(s.robot.goal_line, "robot.goal",
                 "the robot at the goal would touch " + key +
                     " (the goal must be at least the robot's radius, " + MapReader::fmt(s.robot.radius) +
                     " m, from every obstacle)");
  }
  if (s.robot.has_goal) {
    if (!inside_bounds(b, s.robot.goal, s.robot.radius))
      sink.error(
          s.robot.goal_line, "robot.goal",
          "the robot at the goal would leave the world (the goal must be at least the robot's radius, " +
              MapReader::fmt(s.robot.radius) + " m, inside the bounds)");
    if ((s.robot.goal - robot).norm() <= s.robot.goal_tolerance)
      sink.error(s.robot.goal_line, "robot.goal",
                 "the goal is within goal_tolerance (" + MapReader::fmt(s.robot.goal_tolerance) +
                     " m) of the robot's start: the episode would end before it began");
    if (s.dataset.format != DatasetFormat::None)
      sink.error(s.robot.goal_line, "robot.goal", "a moving robot is not supported with a dataset: section");
  }
  for (std::size_t i = 0; i < s.people.size(); ++i) {
    const auto& p = s.people[i];
    if (broken.people.count(p.source_index)) continue;
    const std::string key = list_key("people", s.people, i);
    if (!inside_bounds(b, p.start, p.radius))
      sink.error(p.line, key + ".start", "person starts outside the world");
    for (std::size_t j = 0; j < s.obstacles.size(); ++j)
      if (!broken_obstacle(j) &&
          (s.obstacles[j].vertices.size() >= 3 || s.obstacles[j].type != ShapeType::Polygon))
        if (obstacle_distance(s.obstacles[j], p.start) < p.radius) {
          sink.error(p.line, key + ".start", "person starts inside " + list_key("obstacles", s.obstacles, j));
          break;
        }
    if ((p.start - robot).norm() < p.radius + s.robot.radius)
      sink.error(
          p.line, key + ".start",
          std::string("person starts on top of the robot") + (s.robot.has_goal ? " (robot.start)" : ""));
    // Bodies must not overlap at the start (Box2D would shove them); a start redrawn per seed
    // (start_phase: random, jitter_m) is placed clear of the others by the world instead.
    auto redrawn = [](const PersonDef& q) { return q.random_phase || q.jitter > 0.0; };
    for (std::size_t j = 0; j < i && !redrawn(p); ++j)
      if (const double d = (p.start - s.people[j].start).norm();
          !redrawn(s.people[j]) && d < p.radius + s.people[j].radius) {
        sink.error(p.line, key + ".start",
                   "person starts overlapping " + list_key("people", s.people, j) + " (centres " +
                       MapReader::fmt(d) + " m apart, radii sum " +
                       MapReader::fmt(p.radius + s.people[j].radius) + " m)");
        break;
      }
    for (std::size_t k = 0; k < p.waypoints.size(); ++k)
      if (!inside_bounds(b, p.waypoints[k], p.radius))
        sink.error(p.line, key + ".waypoints[" + std::to_string(k) + "]", "waypoint is outside the world");
  }
  // Capacity: random people need room. Count disc footprints against free area (hexagonal packing
  // at 50% is the practical limit for random placement).
  const double area = (b.max - b.min).prod();
  double used = 0.0;
  for (const auto& o : s.obstacles)
    if (o.type == ShapeType::Circle)
      used += std::numbers::pi * o.radius * o.radius;
    else if (o.type == ShapeType::Box)
      used += 4.0 * o.half_extents.prod();
  for (const auto& g : s.obstacle_generators) {
    const double side = g.size_max + 2 * g.margin;
    used += g.count_max * side * side;
  }
  double people_area = 0.0;
  for (const auto& g : s.crowd_generators) {
    const int n = g.count + g.stationary_count;
    people_area += n * std::pow(2.0 * g.radius + 0.1, 2.0);
    if (g.speed_max > 0 && !(g.speed_min > 0)) sink.error(g.line, "people.random.speed", "speed must be > 0");
  }
  for (const auto& p : s.people) people_area += std::pow(2.0 * p.radius + 0.1, 2.0);
  if (people_area > 0.5 * std::max(area - used, 0.0)) {
    const int line = s.crowd_generators.empty() ? 0 : s.crowd_generators.front().line;
    sink.error(line, "people",
               "more people than fit: they need ~" + MapReader::fmt(people_area) +
                   " m^2 but the free area is ~" + MapReader::fmt(std::max(area - used, 0.0)) + " m^2");
  }
  for (const auto& g : s.obstacle_generators)
    if (g.keepout_radius > (b.max - b.min).norm())
      sink.error(g.line, "obstacles.random.keepout", "keep-out radius is larger than the world");
  // The LiDAR must fire on a physics step.
  const double steps = 1.0 / (s.lidar.rate_hz * s.dt);
  if (std::fabs(steps - std::round(steps)) > 1e-6 || std::round(steps) < 1) {
    // Name what would fit: the rates of the whole step counts on either side, or the dt a faster LiDAR needs.
    std::string fix;
    if (steps < 1.0) {
      fix = "; at dt " + MapReader::fmt(s.dt) + " s the LiDAR fires at most every step (" +
            MapReader::fmt(1.0 / s.dt) + " Hz): for " + MapReader::fmt(s.lidar.rate_hz) + " Hz set dt to " +
            MapReader::fmt(1.0 / s.lidar.rate_hz) + " or a whole fraction of it";
    } else {
      const double lo = std::floor(steps), hi = std::ceil(steps);
      fix = "; at dt " + MapReader::fmt(s.dt) + " s rate_hz " + MapReader::fmt(1.0 / (hi * s.dt)) + " or " +
            MapReader::fmt(1.0 / (lo * s.dt)) + " fits";
    }
    sink.error(
        lines.lidar_rate, "lidar.rate_hz",
        "1 / (rate_hz * dt) must be a whole number of physics steps, got " + MapReader::fmt(steps) + fix);
  }
  return std::move(sink.diagnostics());
}

/// 1-based line of the first tab in a line's indentation (YAML forbids them), 0 if none.
int first_tab_indent_line(const std::string& text) {
  int line = 1;
  bool indent = true;
  for (char c : text) {
    if (c == '\n') {
      ++line;
      indent = true;
    } else if (indent && c == '\t') {
      return line;
    } else if (c != ' ' && c != '-') {
      indent = false;
    }
  }
  return 0;
}

/// "people[2].start" -> "people", "lidar.rays" -> "lidar".
std::string section_of(const std::string& key) {
  return key.substr(0, key.find_first_of(".["));
}

/// A key path an override owns (its own key, or the first mapping it created) and the override.
struct OwnedKey {
  std::string key;
  const Override* by;
};

bool owns(const std::string& owned, const std::string& key) {
  return key == owned || (key.size() > owned.size() && key.compare(0, owned.size(), owned) == 0 &&
                          (key[owned.size()] == '.' || key[owned.size()] == '['));
}

/// One step of an override's key path: a mapping key (name), or a list entry (no name, index).
struct KeyStep {
  std::string name;
  std::size_t index = 0;
  bool is_index() const { return name.empty(); }
};

/// "obstacles[2].random.size" -> obstacles, [2], random, size. The key was checked by parse_override.
std::vector<KeyStep> key_steps(const std::string& key) {
  std::vector<KeyStep> steps;
  for (std::size_t i = 0; i < key.size();) {
    if (key[i] == '.') {
      ++i;
    } else if (key[i] == '[') {
      const auto close = key.find(']', i);
      steps.push_back({"", static_cast<std::size_t>(std::stoul(key.substr(i + 1, close - i - 1)))});
      i = close + 1;
    } else {
      const auto end = key.find_first_of(".[", i);
      steps.push_back({key.substr(i, end == std::string::npos ? std::string::npos : end - i)});
      i = end == std::string::npos ? key.size() : end;
    }
  }
  return steps;
}

/// Write every override into the parsed file (later ones win). Problems applying one go to `ds`.
std::vector<OwnedKey> apply_overrides(YAML::Node& root, const Overrides& overrides,
                                      std::vector<Diagnostic>& ds) {
  std::vector<OwnedKey> owned;
  if (overrides.empty() || !(root.IsMap() || root.IsNull())) return owned;  // read_root reports it
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  for (const auto& o : overrides) {
    YAML::Node value;
    try {
      value = YAML::Load(o.value);
    } catch (const YAML::ParserException& e) {
      ds.push_back({o.label(), 0, o.key, "value is not valid YAML: " + e.msg});
      continue;
    }
    const std::vector<KeyStep> steps = key_steps(o.key);
    YAML::Node n = root;
    std::string path, created;
    for (std::size_t i = 0; i < steps.size(); ++i) {
      const KeyStep& st = steps[i];
      const std::string parent = path;
      path += st.is_index() ? "[" + std::to_string(st.index) + "]" : (i ? "." : "") + st.name;
      const bool last = i + 1 == steps.size();
      if (st.is_index()) {  // an existing list entry: lists are never grown from the command line
        if (!n.IsSequence()) {
          ds.push_back({o.label(), 0, parent, "is not a list in the file, cannot set '" + o.key + "'"});
          break;
        }
        if (st.index >= n.size()) {
          ds.push_back({o.label(), 0, parent,
                        "has " + std::to_string(n.size()) + " entries in the file, no [" +
                            std::to_string(st.index) + "]: cannot set '" + o.key + "'"});
          break;
        }
        if (last) {
          n[st.index] = value;
          owned.push_back({created.empty() ? o.key : created, &o});
          break;
        }
        n.reset(n[st.index]);
        continue;
      }
      if (!n.IsMap()) {
        ds.push_back({o.label(), 0, parent, "is not a mapping in the file, cannot set '" + o.key + "'"});
        break;
      }
      if (last) {
        n[st.name] = value;
        owned.push_back({created.empty() ? o.key : created, &o});
        break;
      }
      const YAML::Node c = n[st.name];
      if (!c.IsDefined() || c.IsNull()) {
        if (steps[i + 1].is_index()) {
          ds.push_back({o.label(), 0, path, "is not in the file, cannot set '" + o.key + "'"});
          break;
        }
        n[st.name] = YAML::Node(YAML::NodeType::Map);
        if (created.empty()) created = path;
      }
      n.reset(n[st.name]);  // rebind (operator= would overwrite the node's content)
    }
  }
  return owned;
}

std::vector<Diagnostic> parse_into(const std::string& text, const std::string& file, Scenario& s,
                                   const SectionParsers& sections, bool load_data = true,
                                   const Overrides& overrides = {}) {
  Sink sink(file);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    if (const int tab_line = first_tab_indent_line(text))
      sink.error(tab_line, "", "tabs are not allowed in YAML (use spaces)");
    else
      sink.error(e.mark.line + 1, "", "YAML syntax error: " + e.msg);
    return std::move(sink.diagnostics());
  }
  std::vector<Diagnostic> override_errors;
  const auto owned = apply_overrides(root, overrides, override_errors);
  if (!override_errors.empty()) return override_errors;
  s.path = file;
  read_root(sink, root, s, sections);
  if (s.name.empty()) s.name = std::filesystem::path(file).stem().string();
  auto ds = std::move(sink.diagnostics());
  {
    // Semantic checks also run next to syntax/key errors (so "robot outside the world" is not hidden
    // by a typo elsewhere), except for sections that had errors: their values may be defaults.
    // In the obstacles: and people: lists only the broken entries are left out (a broken obstacle does
    // not hide that the robot stands inside the next one).
    std::set<std::string> broken;
    BrokenEntries entries;
    for (const auto& d : ds) {
      const std::string sec = section_of(d.key);
      if ((sec == "obstacles" || sec == "people") && d.key.size() > sec.size() && d.key[sec.size()] == '[')
        (sec == "obstacles" ? entries.obstacles : entries.people)
            .insert(std::atoi(d.key.c_str() + sec.size() + 1));
      else
        broken.insert(sec);
    }
    if (!broken.count("world") && !broken.count("") && !broken.count("(top level)")) {
      for (auto& d : validate_with_lines(s, source_lines(root), entries))
        if (!broken.count(section_of(d.key))) ds.push_back(std::move(d));
    }
  }
  // A problem with an overridden value is the command line's, not the file's (last override wins).
  for (auto& d : ds)
    for (auto it = owned.rbegin(); it != owned.rend(); ++it)
      if (owns(it->key, d.key)) {
        d.file = it->by->label();
        d.line = 0;
        break;
      }
  blame_overrides(ds, overrides);  // the entries they changed, and a note on the rest
  // Report in file order (sections are read in a fixed order, not the file's).
  std::stable_sort(ds.begin(), ds.end(),
                   [](const Diagnostic& a, const Diagnostic& b) { return a.line < b.line; });
  if (ds.empty() && load_data &&
      s.dataset.format != DatasetFormat::None) {  // recorded people + map (dataset.hpp)
    try {
      load_dataset(s);
    } catch (const InputError& e) {
      ds = e.diagnostics();
    }
  }
  return ds;
}

}  // namespace

Override parse_override(const std::string& text) {
  // KEY = step ('.' step)*, step = name ('[' digits ']')*, name = [A-Za-z0-9_]+
  const auto eq = text.find('=');
  bool ok = eq != std::string::npos && eq > 0;
  const auto name_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  const auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  for (std::size_t i = 0; ok && i < eq;) {
    const std::size_t name_start = i;
    while (i < eq && name_char(text[i])) ++i;
    ok = i > name_start;
    while (ok && i < eq && text[i] == '[') {
      const std::size_t digits_start = ++i;
      while (i < eq && digit(text[i])) ++i;
      ok = i > digits_start && i - digits_start <= 9 && i < eq && text[i] == ']';
      ++i;
    }
    if (ok && i < eq) {
      ok = text[i] == '.' && i + 1 < eq;
      ++i;
    }
  }
  if (!ok)
    throw InputError(Diagnostic{"--set", 0, "",
                                "expected KEY=VALUE with KEY a dotted path of names and list indices "
                                "(walker.model=orca, obstacles[2].circle.radius=0.5), got '" +
                                    text + "'"});
  return {text.substr(0, eq), text.substr(eq + 1), ""};
}

void blame_overrides(std::vector<Diagnostic>& ds, const Overrides& overrides) {
  if (overrides.empty()) return;
  std::string all;
  for (const auto& o : overrides) all += (all.empty() ? "" : ", ") + o.label();
  for (auto& d : ds) {
    if (d.file.rfind("--set", 0) == 0) continue;
    bool blamed = false;
    for (auto it = overrides.rbegin(); it != overrides.rend() && !blamed; ++it)
      if (!d.key.empty() && (owns(it->key, d.key) || owns(d.key, it->key))) {
        d.file = it->label();
        d.line = 0;
        blamed = true;
      }
    if (!blamed) d.message += " (with " + all + " applied)";
  }
}

std::string overrides_text(const Overrides& overrides) {
  std::string s;
  for (const auto& o : overrides) s += o.key + "=" + o.value + "\n";
  return s;
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& file, const SectionParsers& sections,
                        bool load_data) {
  Scenario s;
  auto ds = parse_into(yaml_text, file, s, sections, load_data);
  if (!ds.empty()) throw InputError(std::move(ds));
  return s;
}

std::vector<Diagnostic> check_scenario_text(const std::string& yaml_text, const std::string& file,
                                            Scenario* out, const SectionParsers& sections, bool load_data,
                                            const Overrides& overrides) {
  Scenario s;
  auto ds = parse_into(yaml_text, file, s, sections, load_data, overrides);
  if (ds.empty() && out) *out = std::move(s);
  return ds;
}

std::vector<Diagnostic> check_scenario_file(const std::string& path, Scenario* out,
                                            const SectionParsers& sections, const Overrides& overrides) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return {{path, 0, "", std::filesystem::exists(path, ec) ? "not a regular file" : "no such file"}};
  std::ifstream in(path, std::ios::binary);
  if (!in) return {{path, 0, "", "cannot open file for reading"}};
  std::stringstream ss;
  ss << in.rdbuf();
  return check_scenario_text(ss.str(), path, out, sections, true, overrides);
}

std::vector<Diagnostic> read_sections_file(const std::string& path, const SectionParsers& sections,
                                           std::vector<std::string>* defaulted, bool* is_scenario) {
  if (is_scenario) *is_scenario = false;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return {{path, 0, "", std::filesystem::exists(path, ec) ? "not a regular file" : "no such file"}};
  Sink sink(path);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    if (const int tab_line = first_tab_indent_line(text.str()))
      return {{path, tab_line, "", "tabs are not allowed in YAML (use spaces)"}};
    return {{path, e.mark.line + 1, "", "YAML syntax error: " + e.msg}};
  } catch (const YAML::BadFile&) {
    return {{path, 0, "", "cannot open file for reading"}};
  }
  MapReader r(sink, root, "");
  if (!r.ok()) {
    std::string names;
    for (const auto& p : sections) names += (names.empty() ? "" : ", ") + p.name + ":";
    sink.error(0, "",
               "expected a mapping with " + std::string(sections.size() == 1 ? "a " : "") + names +
                   (sections.size() == 1 ? " section" : " sections"));
  } else {
    const bool scenario = r.has("world") || r.has("dataset");
    if (is_scenario) *is_scenario = scenario;
    for (const auto& name : read_extra_sections(sink, r, sections)) {
      if (scenario && defaulted)
        defaulted->push_back(name);  // a scenario without it: the defaults (issue 15)
      else
        sink.error(root, name, "required key is missing (a parameter file holds a " + name + ": mapping)");
    }
    if (!scenario) r.finish();  // a parameter file: nothing but these sections
  }
  auto ds = std::move(sink.diagnostics());
  std::stable_sort(ds.begin(), ds.end(),
                   [](const Diagnostic& a, const Diagnostic& b) { return a.line < b.line; });
  return ds;
}

Scenario load_scenario(const std::string& path, const SectionParsers& sections, const Overrides& overrides) {
  Scenario s;
  auto ds = check_scenario_file(path, &s, sections, overrides);
  if (!ds.empty()) throw InputError(std::move(ds));
  return s;
}

}  // namespace crowdsight::sim
