#include <crowdsight/eval/baseline.hpp>
#include <crowdsight/eval/counted.hpp>
#include <crowdsight/eval/hashing.hpp>
#include <crowdsight/eval/navigation.hpp>
#include <crowdsight/predictor/predictor.hpp>

#include "navigation_json.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>

namespace crowdsight::eval {

namespace {

using Vec2 = Eigen::Vector2d;
using Json = nlohmann::ordered_json;
constexpr std::int64_t kObstacleKey = 1'000'000;  ///< sighting keys: person id, or this + obstacle id
constexpr double kOracleInflation = 0.1;  ///< m, added to a hidden person's radius in the oracle layer

/// Nearest point of an obstacle's surface to p (p itself when inside).
Vec2 nearest_on(const sim::Obstacle& o, const Vec2& p) {
  if (o.shape.type == sim::ShapeType::Circle) {
    const Vec2 d = p - o.shape.center;
    const double n = d.norm();
    if (n <= o.shape.radius) return p;
    return o.shape.center + d * (o.shape.radius / n);
  }
  const auto& v = o.outline;
  bool inside = v.size() >= 3;
  double best = std::numeric_limits<double>::infinity();
  Vec2 q = p;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i], b = v[(i + 1) % v.size()], e = b - a;
    const double t = std::clamp((p - a).dot(e) / std::max(e.squaredNorm(), 1e-12), 0.0, 1.0);
    const Vec2 c = a + t * e;
    if (const double d2 = (p - c).squaredNorm(); d2 < best) best = d2, q = c;
    if (e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x()) < 0) inside = false;
  }
  return inside ? p : q;
}

bool inside_obstacle(const sim::Obstacle& o, const Vec2& p) {
  return (nearest_on(o, p) - p).squaredNorm() == 0.0;
}

void stamp_disc(predictor::Costmap& m, const Vec2& c, double r, std::uint8_t cost) {
  const auto& d = m.def;
  const int c0 = std::max(0, static_cast<int>(std::floor((c.x() - r - d.origin_x) / d.resolution)));
  const int c1 = std::min(d.width - 1, static_cast<int>(std::floor((c.x() + r - d.origin_x) / d.resolution)));
  const int r0 = std::max(0, static_cast<int>(std::floor((c.y() - r - d.origin_y) / d.resolution)));
  const int r1 =
      std::min(d.height - 1, static_cast<int>(std::floor((c.y() + r - d.origin_y) / d.resolution)));
  for (int row = r0; row <= r1; ++row)
    for (int col = c0; col <= c1; ++col) {
      const Vec2 q(d.origin_x + (col + 0.5) * d.resolution, d.origin_y + (row + 0.5) * d.resolution);
      if ((q - c).squaredNorm() > r * r) continue;
      auto& cell = m.cells[static_cast<std::size_t>(row) * d.width + col];
      cell = std::max(cell, cost);
    }
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

/// A number of the `navigation` object: 6 significant digits (%.6g), held as an integer when that text
/// is one (so it prints as "1", not "1.0"); null when absent or not finite.
Json num(const std::optional<double>& v) {
  if (!v || !std::isfinite(*v)) return nullptr;
  const std::string t = fmt("%.6g", *v);
  if (t.find_first_not_of("-0123456789") == std::string::npos) return std::strtoll(t.c_str(), nullptr, 10);
  return std::strtod(t.c_str(), nullptr);
}

struct MetricDef {
  const char* name;
  const char* label;
  std::optional<double> (*get)(const EpisodeMetrics&);
  bool rate = false;  ///< a 0/1 outcome per episode: Wilson interval, not the bootstrap (eval/README.md)
};
const MetricDef kMetrics[] = {
    {"success_rate", "success",
     [](const EpisodeMetrics& m) -> std::optional<double> { return m.success ? 1.0 : 0.0; }, true},
    {"collision_rate", "collision",
     [](const EpisodeMetrics& m) -> std::optional<double> { return m.collision ? 1.0 : 0.0; }, true},
    {"collision_rate_person", "collision (person)",
     [](const EpisodeMetrics& m) -> std::optional<double> { return m.collision_person ? 1.0 : 0.0; }, true},
    {"collision_rate_obstacle", "collision (obstacle)",
     [](const EpisodeMetrics& m) -> std::optional<double> { return m.collision_obstacle ? 1.0 : 0.0; }, true},
    {"timeout_rate", "timeout",
     [](const EpisodeMetrics& m) -> std::optional<double> { return !m.success && !m.collision ? 1.0 : 0.0; },
     true},
    {"overlap_rate", "overlap with a person (any speed)",
     [](const EpisodeMetrics& m) -> std::optional<double> {
       return m.min_person_distance_m && *m.min_person_distance_m < 0.0 ? 1.0 : 0.0;
     },
     true},
    {"loop_rate", "loop", [](const EpisodeMetrics& m) -> std::optional<double> { return m.loop ? 1.0 : 0.0; },
     true},
    {"time_to_goal_s", "time to goal (s)", [](const EpisodeMetrics& m) { return m.time_to_goal_s; }},
    {"path_length_m", "path length (m)",
     [](const EpisodeMetrics& m) -> std::optional<double> {
       if (!m.success) return std::nullopt;
       return m.path_length_m;
     }},
    {"min_person_distance_m", "min gap to a person (m)",
     [](const EpisodeMetrics& m) { return m.min_person_distance_m; }},
    {"close_time_s", "time within 0.5 m (s)",
     [](const EpisodeMetrics& m) -> std::optional<double> { return m.close_time_s; }},
    {"surprises_per_run", "surprises per run",
     [](const EpisodeMetrics& m) -> std::optional<double> { return static_cast<double>(m.surprises); }},
    {"freezing_s", "freezing (s)",
     [](const EpisodeMetrics& m) -> std::optional<double> { return m.freezing_s; }},
};

std::vector<std::optional<double>> column(const std::vector<NavEpisodeResult>& eps, const MetricDef& md) {
  std::vector<std::optional<double>> v;
  for (const auto& e : eps) v.push_back(md.get(e.metrics));
  return v;
}

/// A variant's aggregate of one metric: a rate with its Wilson interval, any other mean with the bootstrap.
NavEstimate aggregate(const std::vector<NavEpisodeResult>& eps, const MetricDef& md) {
  const auto v = column(eps, md);
  return md.rate ? wilson_rate(v) : bootstrap_mean(v);
}

/// The paired differences reported (eval/README.md, Navigation): variant − base, per seed.
struct PairedDef {
  NavVariant variant, base;
  const char* json_key;
  const char* heading;
};
const PairedDef kPaired[] = {
    {NavVariant::Predictor, NavVariant::LidarOnly, "paired_predictor_minus_lidar_only",
     "predictor − lidar_only (paired)"},
    {NavVariant::Oracle, NavVariant::LidarOnly, "paired_oracle_minus_lidar_only",
     "oracle − lidar_only (paired)"},
    {NavVariant::Memory, NavVariant::LidarOnly, "paired_memory_minus_lidar_only",
     "memory − lidar_only (paired)"},
    {NavVariant::Predictor, NavVariant::Memory, "paired_predictor_minus_memory",
     "predictor − memory (paired)"},
};

/// Per seed m_variant(s) − m_base(s); no value where either has none.
std::vector<std::optional<double>> paired(const NavResults& r, const MetricDef& md, const PairedDef& pd) {
  const auto a = column(r.episodes[static_cast<int>(pd.variant)], md);
  const auto b = column(r.episodes[static_cast<int>(pd.base)], md);
  std::vector<std::optional<double>> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] && b[i]) d[i] = *a[i] - *b[i];
  return d;
}

/// A paired difference's estimate: Newcombe's paired score interval for a rate, the seed bootstrap of the
/// per-seed differences for any other metric (eval/README.md, Navigation).
NavEstimate paired_estimate(const NavResults& r, const MetricDef& md, const PairedDef& pd) {
  if (md.rate)
    return newcombe_paired_rate(column(r.episodes[static_cast<int>(pd.variant)], md),
                                column(r.episodes[static_cast<int>(pd.base)], md));
  return bootstrap_mean(paired(r, md, pd));  // the RNG restarts per call
}

}  // namespace

nav::PlannerDef planner_def_for(const sim::Scenario& s) {
  nav::PlannerDef d;
  d.robot_radius = s.robot.radius;
  d.v_max = s.robot.v_max;
  d.accel_max = s.robot.accel_max;
  d.omega_max = s.robot.omega_max;
  d.alpha_max = s.robot.alpha_max;
  d.goal_tolerance = s.robot.goal_tolerance;
  d.control_period = 1.0 / s.lidar.rate_hz;
  return d;
}

predictor::CostmapDef layer_def_at(const predictor::CostmapDef& style, const predictor::Pose2& robot) {
  predictor::CostmapDef d = style;
  d.resolution = 0.1;
  d.width = d.height = 70;
  d.origin_x = robot.x - 3.5;
  d.origin_y = robot.y - 3.5;
  return d;
}

predictor::Costmap oracle_layer(const sim::Frame& f, std::span<const sim::Obstacle> obstacles,
                                const predictor::CostmapDef& def) {
  predictor::Costmap m;
  m.def = def;
  m.cells.assign(static_cast<std::size_t>(def.width) * def.height, predictor::kCostFree);
  const Vec2 lo(def.origin_x, def.origin_y), hi = lo + Vec2(def.width, def.height) * def.resolution;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (i < f.obstacle_seen.size() && f.obstacle_seen[i]) continue;
    const sim::Obstacle& o = obstacles[i];
    const Vec2 bc = o.bound_center;
    const double br = o.bound_radius;
    if (bc.x() + br < lo.x() || bc.y() + br < lo.y() || bc.x() - br > hi.x() || bc.y() - br > hi.y())
      continue;
    const int c0 = std::max(0, static_cast<int>(std::floor((bc.x() - br - lo.x()) / def.resolution)));
    const int c1 =
        std::min(def.width - 1, static_cast<int>(std::floor((bc.x() + br - lo.x()) / def.resolution)));
    const int r0 = std::max(0, static_cast<int>(std::floor((bc.y() - br - lo.y()) / def.resolution)));
    const int r1 =
        std::min(def.height - 1, static_cast<int>(std::floor((bc.y() + br - lo.y()) / def.resolution)));
    for (int row = r0; row <= r1; ++row)
      for (int col = c0; col <= c1; ++col) {
        const Vec2 q(lo.x() + (col + 0.5) * def.resolution, lo.y() + (row + 0.5) * def.resolution);
        if (inside_obstacle(o, q))
          m.cells[static_cast<std::size_t>(row) * def.width + col] = predictor::kCostLethal;
      }
  }
  for (std::size_t i = 0; i < f.people.size(); ++i) {
    const sim::PersonState& p = f.people[i];
    if (!p.present || (i < f.person_visible.size() && f.person_visible[i])) continue;
    const double r = p.radius + kOracleInflation;
    stamp_disc(m, p.position, r, predictor::kCostLethal);
    stamp_disc(m, p.position + 0.5 * p.velocity, r, predictor::kCostLethal);
    stamp_disc(m, p.position + 1.0 * p.velocity, r, predictor::kCostLethal);
  }
  return m;
}

nav::GoalField route_for(const sim::Scenario& sc, std::span<const sim::Obstacle> obstacles) {
  // The robot's prior map: every static obstacle (authored, generated, walls), inflated by its radius
  // plus 5 cm, on 10 cm cells over the world (+ 0.5 m).
  const double res = 0.1, inflate = sc.robot.radius + 0.05;
  const Vec2 lo = sc.bounds.min - Vec2(0.5, 0.5), hi = sc.bounds.max + Vec2(0.5, 0.5);
  const int w = static_cast<int>(std::ceil((hi.x() - lo.x()) / res)),
            h = static_cast<int>(std::ceil((hi.y() - lo.y()) / res));
  std::vector<std::uint8_t> blocked(static_cast<std::size_t>(w) * h, 0);
  for (const auto& o : obstacles) {
    const double br = o.bound_radius + inflate;
    const int c0 = std::max(0, static_cast<int>(std::floor((o.bound_center.x() - br - lo.x()) / res)));
    const int c1 = std::min(w - 1, static_cast<int>(std::floor((o.bound_center.x() + br - lo.x()) / res)));
    const int r0 = std::max(0, static_cast<int>(std::floor((o.bound_center.y() - br - lo.y()) / res)));
    const int r1 = std::min(h - 1, static_cast<int>(std::floor((o.bound_center.y() + br - lo.y()) / res)));
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) {
        const Vec2 q(lo.x() + (c + 0.5) * res, lo.y() + (r + 0.5) * res);
        if ((nearest_on(o, q) - q).norm() < inflate) blocked[static_cast<std::size_t>(r) * w + c] = 1;
      }
  }
  nav::GoalField f;
  f.build(blocked, w, h, res, lo, sc.robot.goal);
  return f;
}

NavEpisodeResult run_nav_episode(const Experiment& ex, std::uint64_t seed, NavVariant variant,
                                 const nav::PlannerDef& def, const NavObserver* observer) {
  const sim::Scenario& sc = ex.scenario;
  NavEpisodeResult res;
  res.seed = seed;
  res.variant = variant;
  NavTrace& tr = res.trace;
  sim::Episode ep(sc, seed);
  sim::Frame f;
  predictor::Predictor pred(ex.predictor);  // the predictor: section, parsed by eval (experiment.hpp)
  nav::Planner planner(def);
  SurpriseCounter surprises;
  std::vector<Vec2> returns;
  std::vector<Sighting> seen;
  predictor::Costmap layer;
  std::optional<LidarMemoryBaseline> memory;  // variant memory only (eval/README.md section 6)
  if (variant == NavVariant::Memory) memory.emplace(sc.bounds, sc.lidar.range_max);
  const double R = sc.robot.radius;
  const auto& obstacles = ep.world().obstacles();
  const nav::GoalField route = route_for(sc, obstacles);
  res.goal_reachable = std::isfinite(route.distance(Vec2(sc.robot.x, sc.robot.y)));
  tr.frame_dt = std::max(1, static_cast<int>(std::lround(1.0 / (sc.lidar.rate_hz * sc.dt)))) * sc.dt;
  while (ep.next(f)) {
    const sim::RobotState& rs = ep.world().robot_state();
    const Vec2 c(f.robot.x, f.robot.y);
    tr.time.push_back(f.time);
    tr.position.push_back(c);
    tr.speed.push_back(rs.v);
    double gap = std::numeric_limits<double>::infinity();
    for (const auto& p : f.people)
      if (p.present) gap = std::min(gap, (p.position - c).norm() - p.radius - R);
    tr.person_gap.push_back(gap);
    seen.clear();
    for (std::size_t i = 0; i < f.people.size(); ++i)
      if (f.person_visible[i]) {
        const Vec2 d = c - f.people[i].position;
        const double n = d.norm();
        seen.push_back({static_cast<std::int64_t>(i),
                        n > 1e-9 ? Vec2(f.people[i].position + d * (f.people[i].radius / n)) : c});
      }
    for (std::size_t i = 0; i < f.obstacle_seen.size(); ++i)
      if (f.obstacle_seen[i])
        seen.push_back({kObstacleKey + static_cast<std::int64_t>(i), nearest_on(obstacles[i], c)});
    surprises.add_frame(f.robot, R, seen);
    const auto end_here = [&] {
      if (observer && *observer)
        (*observer)(NavFrameView{f, planner, nav::Command{}, nullptr, tr.position, nullptr, true});
    };
    if (const auto& hit = ep.world().robot_contact()) {
      tr.collided = true;
      tr.collided_person = hit->person;
      tr.contact_id = hit->id;
      tr.contact_time = hit->time;
      end_here();
      break;
    }
    if ((sc.robot.goal - c).norm() <= sc.robot.goal_tolerance) {
      tr.reached = true;
      end_here();
      break;
    }
    const predictor::Costmap* lp = nullptr;
    const std::vector<predictor::Prediction>* preds = nullptr;
    if (variant == NavVariant::Predictor) {
      preds = &pred.update(f.time, f.robot, f.tracks, f.lidar.scan);
      const predictor::CostmapDef ld = layer_def_at(ex.costmap, f.robot);
      layer = predictor::rasterize(pred.candidates(), ld);  // rasterize skips unconfirmed unless ld asks
      lp = &layer;
    } else if (variant == NavVariant::Oracle) {
      layer = oracle_layer(f, obstacles, layer_def_at(ex.costmap, f.robot));
      lp = &layer;
    } else if (variant == NavVariant::Memory) {
      memory->update(f.time, f.robot, f.lidar.scan);
      layer.def = layer_def_at(ex.costmap, f.robot);
      memory->scores(layer.def, f.time, layer.cells);
      lp = &layer;
    }
    nav::scan_points(f.robot, f.lidar.scan, returns);
    nav::PlannerInput in;
    in.pose = f.robot;
    in.v = rs.v;
    in.omega = rs.omega;
    in.goal = sc.robot.goal;
    in.returns = returns;
    in.people = f.tracks;
    in.layer = lp;
    in.route = &route;
    const nav::Command cmd = planner.plan(in);
    ep.world().set_robot_command(cmd.v, cmd.omega);
    if (observer && *observer) (*observer)(NavFrameView{f, planner, cmd, lp, tr.position, preds});
  }
  tr.surprises = surprises.count();
  tr.touches = ep.world().robot_touches();
  res.walkers = ep.world().walker_stats();
  res.metrics = episode_metrics(tr);
  return res;
}

NavResults run_navigation(const Experiment& ex, const std::vector<std::uint64_t>& seeds, int jobs,
                          const nav::PlannerDef& def) {
  NavResults r;
  r.seeds = seeds;
  for (auto& v : r.episodes) v.resize(seeds.size());
  const std::size_t n = seeds.size() * kNavVariantCount;
  tbb::task_arena arena(std::max(1, jobs));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1),
                      [&](const tbb::blocked_range<std::size_t>& b) {
                        for (std::size_t k = b.begin(); k != b.end(); ++k) {
                          const std::size_t s = k / kNavVariantCount;
                          const int v = static_cast<int>(k % kNavVariantCount);
                          r.episodes[static_cast<std::size_t>(v)][s] =
                              run_nav_episode(ex, seeds[s], static_cast<NavVariant>(v), def);
                        }
                      });
  });
  return r;
}

nlohmann::ordered_json navigation_object(const NavResults& r) {
  Json o = Json::object();
  for (int v = 0; v < kNavVariantCount; ++v) {
    const auto& eps = r.episodes[static_cast<std::size_t>(v)];
    Json x{{"episodes", eps.size()}}, ci = Json::object(), n = Json::object();
    for (const auto& md : kMetrics) {
      const NavEstimate e = aggregate(eps, md);
      x[md.name] = num(e.mean);
      ci[md.name] = Json::array({num(e.lo), num(e.hi)});
      n[md.name] = e.n;
    }
    x["ci95"] = std::move(ci);
    x["n"] = std::move(n);  // seeds with a value (successful ones for time and path)
    o[std::string(kNavVariantNames[static_cast<std::size_t>(v)])] = std::move(x);
  }
  for (const auto& pd : kPaired) {
    Json diff = Json::object();
    for (const auto& md : kMetrics) {
      const NavEstimate e = paired_estimate(r, md, pd);
      diff[md.name] = Json{{"mean", num(e.mean)}, {"ci95", Json::array({num(e.lo), num(e.hi)})}, {"n", e.n}};
    }
    o[pd.json_key] = std::move(diff);
  }
  return o;
}

std::string navigation_json(const NavResults& r) {
  return navigation_object(r).dump(2);
}

std::string serialize_nav_seed(const NavResults& r, std::size_t i, const std::string& config_hash) {
  std::string s = "crowdsight-nav " + std::to_string(kNavSeedFormatVersion) + "\nconfig " + config_hash +
                  "\nseed " + std::to_string(r.seeds[i]) + "\n";
  auto opt = [](const std::optional<double>& v) { return v ? fmt("%.17g", *v) : std::string("-"); };
  char buf[512];
  for (int v = 0; v < kNavVariantCount; ++v) {
    const NavEpisodeResult& e = r.episodes[static_cast<std::size_t>(v)][i];
    const EpisodeMetrics& m = e.metrics;
    std::snprintf(buf, sizeof buf, "variant %s\nm %d %d %d %d %s %.17g %s %.17g %d %.17g\nc %d %lld %zu\n",
                  kNavVariantNames[static_cast<std::size_t>(v)].data(), m.success, m.collision,
                  m.collision_person, m.collision_obstacle, opt(m.time_to_goal_s).c_str(), m.path_length_m,
                  opt(m.min_person_distance_m).c_str(), m.close_time_s, m.surprises, m.freezing_s,
                  e.trace.contact_id, static_cast<long long>(e.trace.touches), e.trace.time.size());
    s += buf;
    for (std::size_t k = 0; k < e.trace.time.size(); ++k) {
      std::snprintf(buf, sizeof buf, "p %.17g %.17g %.17g %.17g\n", e.trace.time[k], e.trace.position[k].x(),
                    e.trace.position[k].y(), k < e.trace.speed.size() ? e.trace.speed[k] : 0.0);
      s += buf;
    }
  }
  append_checksum_line(s);
  return s;
}

std::optional<std::array<NavEpisodeResult, kNavVariantCount>> parse_nav_seed(const std::string& text,
                                                                             const std::string& config_hash,
                                                                             std::uint64_t seed) {
  const auto body = checksummed_body(text);
  if (!body) return std::nullopt;
  std::istringstream in{std::string(*body)};
  std::string word, cfg;
  int version = 0;
  std::uint64_t file_seed = 0;
  if (!(in >> word >> version) || word != "crowdsight-nav" || version != kNavSeedFormatVersion)
    return std::nullopt;
  if (!(in >> word >> cfg) || word != "config" || cfg != config_hash) return std::nullopt;
  if (!(in >> word >> file_seed) || word != "seed" || file_seed != seed) return std::nullopt;
  auto opt = [](const std::string& t, std::optional<double>& v) {
    v.reset();
    if (t == "-") return true;
    char* end = nullptr;
    v = std::strtod(t.c_str(), &end);
    return end != t.c_str() && *end == '\0';
  };
  std::array<NavEpisodeResult, kNavVariantCount> out;
  for (int v = 0; v < kNavVariantCount; ++v) {
    NavEpisodeResult& e = out[static_cast<std::size_t>(v)];
    EpisodeMetrics& m = e.metrics;
    e.seed = seed;
    e.variant = static_cast<NavVariant>(v);
    std::string name, time_to_goal, min_distance;
    int flags[4] = {};
    std::size_t frames = 0;
    if (!(in >> word >> name) || word != "variant" || name != kNavVariantNames[static_cast<std::size_t>(v)])
      return std::nullopt;
    if (!(in >> word >> flags[0] >> flags[1] >> flags[2] >> flags[3] >> time_to_goal >> m.path_length_m >>
          min_distance >> m.close_time_s >> m.surprises >> m.freezing_s) ||
        word != "m" || !opt(time_to_goal, m.time_to_goal_s) || !opt(min_distance, m.min_person_distance_m))
      return std::nullopt;
    m.success = flags[0] != 0, m.collision = flags[1] != 0;
    m.collision_person = flags[2] != 0, m.collision_obstacle = flags[3] != 0;
    if (!(in >> word >> e.trace.contact_id >> e.trace.touches >> frames) || word != "c" ||
        frames > 10'000'000)
      return std::nullopt;
    e.trace.time.resize(frames);
    e.trace.position.resize(frames);
    e.trace.speed.resize(frames);
    for (std::size_t k = 0; k < frames; ++k)
      if (!(in >> word >> e.trace.time[k] >> e.trace.position[k].x() >> e.trace.position[k].y() >>
            e.trace.speed[k]) ||
          word != "p")
        return std::nullopt;
    // Not in the `m` line (format 3 as before): recomputed from the path, which reads back exactly.
    m.loop = contains_loop(e.trace.time, e.trace.position);
  }
  if (in >> word) return std::nullopt;  // nothing may follow the last variant
  return out;
}

std::string navigation_markdown(const NavResults& r, const std::string& name) {
  std::string s = "# Navigation: " + name + "\n\n";
  s += counted(r.seeds.size(), "seed", "seeds");
  if (!r.seeds.empty()) {  // a range when consecutive (a shard's are not: 0, 2, …, 18)
    bool consecutive = true;
    for (std::size_t i = 1; i < r.seeds.size(); ++i)
      consecutive = consecutive && r.seeds[i] == r.seeds[i - 1] + 1;
    std::string list;
    if (r.seeds.size() == 1) {
      list = std::to_string(r.seeds.front());
    } else if (consecutive) {
      list = std::to_string(r.seeds.front()) + "–" + std::to_string(r.seeds.back());
    } else {
      for (std::size_t i = 0; i < r.seeds.size(); ++i) {
        if (r.seeds.size() > 6 && i == 2) {
          list += ", …";
          i = r.seeds.size() - 2;
          continue;
        }
        list += (i ? ", " : "") + std::to_string(r.seeds[i]);
      }
    }
    s += " (" + list + ")";
  }
  s += ", every variant on the same seeds. Mean [95 % CI: Wilson for the rates, percentile bootstrap over "
       "seeds otherwise; paired differences: Newcombe's paired score interval for the rates, the bootstrap "
       "otherwise]; time to goal and path length over successful episodes, paired differences over the seeds "
       "where both have a value; (n = K) when a cell has fewer seeds; [–, –]: no interval, as fewer than two "
       "seeds have a value or all have the same one (eval/README.md, Navigation).\n\n| "
       "metric |";
  for (const auto& n : kNavVariantNames) s += " " + std::string(n) + " |";
  for (const auto& pd : kPaired) s += " " + std::string(pd.heading) + " |";
  s += "\n|---|";
  for (std::size_t c = 0; c < kNavVariantCount + std::size(kPaired); ++c) s += "---|";
  s += "\n";
  const auto seeds = static_cast<std::int64_t>(r.seeds.size());
  auto cell = [seeds](const NavEstimate& e) {
    if (!e.mean) return std::string("–");
    return fmt("%.3f", *e.mean) + " [" + (e.lo ? fmt("%.3f", *e.lo) : "–") + ", " +
           (e.hi ? fmt("%.3f", *e.hi) : "–") + "]" +
           (e.n < seeds ? " (n = " + std::to_string(e.n) + ")" : std::string());  // over fewer seeds
  };
  for (const auto& md : kMetrics) {
    s += "| " + std::string(md.label) + " |";
    for (int v = 0; v < kNavVariantCount; ++v)
      s += " " + cell(aggregate(r.episodes[static_cast<std::size_t>(v)], md)) + " |";
    for (const auto& pd : kPaired) s += " " + cell(paired_estimate(r, md, pd)) + " |";
    s += "\n";
  }
  return s;
}

std::string navigation_paths_csv(const NavResults& r) {
  std::string s = "seed,variant,t,x,y,v\n";
  char buf[128];
  for (std::size_t i = 0; i < r.seeds.size(); ++i)
    for (int v = 0; v < kNavVariantCount; ++v) {
      const auto& tr = r.episodes[static_cast<std::size_t>(v)][i].trace;
      for (std::size_t k = 0; k < tr.position.size(); ++k) {
        std::snprintf(buf, sizeof buf, "%" PRIu64 ",%s,%.2f,%.3f,%.3f,%.4f\n", r.seeds[i],
                      kNavVariantNames[static_cast<std::size_t>(v)].data(), tr.time[k], tr.position[k].x(),
                      tr.position[k].y(), k < tr.speed.size() ? tr.speed[k] : 0.0);
        s += buf;
      }
    }
  return s;
}

std::string navigation_csv(const NavResults& r) {
  std::string s =
      "seed,variant,success,collision,collision_with,contact_id,time_to_goal_s,path_length_m,min_person_"
      "distance_m,"
      "close_time_s,surprises,freezing_s,end_time_s,touches_while_stopped,loop\n";
  for (std::size_t i = 0; i < r.seeds.size(); ++i)
    for (int v = 0; v < kNavVariantCount; ++v) {
      const auto& e = r.episodes[static_cast<std::size_t>(v)][i];
      const auto& m = e.metrics;
      char buf[512];
      std::snprintf(
          buf, sizeof buf, "%" PRIu64 ",%s,%d,%d,%s,%d,%s,%.6g,%s,%.6g,%d,%.6g,%.6g,%lld,%d\n", e.seed,
          kNavVariantNames[static_cast<std::size_t>(v)].data(), m.success ? 1 : 0, m.collision ? 1 : 0,
          m.collision_person     ? "person"
          : m.collision_obstacle ? "obstacle"
                                 : "",
          e.trace.contact_id, m.time_to_goal_s ? fmt("%.6g", *m.time_to_goal_s).c_str() : "", m.path_length_m,
          m.min_person_distance_m ? fmt("%.6g", *m.min_person_distance_m).c_str() : "", m.close_time_s,
          m.surprises, m.freezing_s, e.trace.time.empty() ? 0.0 : e.trace.time.back(),
          static_cast<long long>(e.trace.touches), m.loop ? 1 : 0);
      s += buf;
    }
  return s;
}

}  // namespace crowdsight::eval
