#include <crowdsight/eval/motion_stats.hpp>
#include <crowdsight/sim/dataset.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace crowdsight::eval {

namespace {

/// Distance from p to an obstacle's surface (negative inside).
double surface_distance(const sim::Obstacle& o, const sim::Vec2& p) {
  if (o.shape.type == sim::ShapeType::Circle) return (p - o.shape.center).norm() - o.shape.radius;
  double best = 1e300;
  bool inside = true;
  const auto& v = o.outline;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const sim::Vec2 a = v[i], b = v[(i + 1) % v.size()];
    const sim::Vec2 e = b - a;
    const double t = std::clamp((p - a).dot(e) / std::max(e.squaredNorm(), 1e-18), 0.0, 1.0);
    best = std::min(best, (p - (a + t * e)).norm());
    if (e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x()) < 0) inside = false;
  }
  return inside ? -best : best;
}

double nearest_obstacle(const std::vector<sim::Obstacle>& obstacles, const sim::Vec2& p) {
  double best = 1e300;
  for (const auto& o : obstacles) {
    if ((p - o.bound_center).norm() - o.bound_radius >= best) continue;
    best = std::min(best, surface_distance(o, p));
  }
  return best;
}

/// Turning angle (deg, [0, 180]) between displacements a and b.
double turn_deg(const sim::Vec2& a, const sim::Vec2& b) {
  const double c = a.x() * b.x() + a.y() * b.y(), s = a.x() * b.y() - a.y() * b.x();
  return std::fabs(std::atan2(s, c)) * 180.0 / std::numbers::pi;
}

}  // namespace

void MotionSamples::append(const MotionSamples& o) {
  speed.insert(speed.end(), o.speed.begin(), o.speed.end());
  turning_deg.insert(turning_deg.end(), o.turning_deg.begin(), o.turning_deg.end());
  nn_distance.insert(nn_distance.end(), o.nn_distance.begin(), o.nn_distance.end());
  swerve_obstacle_m.insert(swerve_obstacle_m.end(), o.swerve_obstacle_m.begin(), o.swerve_obstacle_m.end());
}

void collect_motion(const std::vector<TrackSeries>& tracks, const std::vector<sim::Obstacle>& obstacles,
                    const MotionDef& def, MotionSamples& out) {
  std::size_t steps = 0;
  for (const auto& t : tracks) steps = std::max(steps, t.position.size());
  auto at = [](const TrackSeries& t, std::size_t k) { return k < t.present.size() && t.present[k]; };
  for (const auto& t : tracks) {
    if (!t.mobile) continue;
    bool was_swerving = false;
    for (std::size_t k = 0; k + 1 < t.position.size(); ++k) {
      if (!at(t, k) || !at(t, k + 1)) {
        was_swerving = false;
        continue;
      }
      const sim::Vec2 next = t.position[k + 1] - t.position[k];
      out.speed.push_back(next.norm() / def.step_s);
      if (k == 0 || !at(t, k - 1)) continue;
      const sim::Vec2 prev = t.position[k] - t.position[k - 1];
      if (prev.norm() < def.min_step_m || next.norm() < def.min_step_m) {
        was_swerving = false;
        continue;
      }
      const double turn = turn_deg(prev, next);
      out.turning_deg.push_back(turn);
      const bool swerving = turn >= def.swerve_deg;
      if (swerving && !was_swerving && !obstacles.empty())
        out.swerve_obstacle_m.push_back(std::max(0.0, nearest_obstacle(obstacles, t.position[k])));
      was_swerving = swerving;
    }
  }
  for (std::size_t k = 0; k < steps; ++k)
    for (std::size_t i = 0; i < tracks.size(); ++i) {
      if (!tracks[i].mobile || !at(tracks[i], k)) continue;
      double best = 1e300;
      for (std::size_t j = 0; j < tracks.size(); ++j)
        if (j != i && at(tracks[j], k))
          best = std::min(best, (tracks[i].position[k] - tracks[j].position[k]).norm());
      if (best < 1e299) out.nn_distance.push_back(best);
    }
}

std::vector<TrackSeries> series_from_recorded(const std::vector<sim::RecordedTrack>& tracks,
                                              const MotionDef& def) {
  double t0 = 1e300, t1 = -1e300;
  for (const auto& tr : tracks)
    if (!tr.samples.empty()) t0 = std::min(t0, tr.samples.front().t), t1 = std::max(t1, tr.samples.back().t);
  std::vector<TrackSeries> out;
  if (t0 > t1) return out;
  const auto steps = static_cast<std::size_t>(std::floor((t1 - t0) / def.step_s + 1e-6)) + 1;
  for (const auto& tr : tracks) {
    TrackSeries s;
    s.id = tr.id;
    s.position.assign(steps, sim::Vec2::Zero());
    s.present.assign(steps, 0);
    for (std::size_t k = 0; k < steps; ++k) {
      sim::Vec2 p, v;
      // A tiny tolerance: grid times equal sample times up to rounding.
      const double t = t0 + static_cast<double>(k) * def.step_s;
      if (sim::sample_track(tr, std::clamp(t, tr.samples.front().t - 1e-9, tr.samples.back().t + 1e-9), p,
                            v) &&
          t >= tr.samples.front().t - 1e-6 && t <= tr.samples.back().t + 1e-6) {
        s.position[k] = p;
        s.present[k] = 1;
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

MotionSamples simulate_motion(const sim::Scenario& scenario, std::uint64_t seed, const MotionDef& def,
                              sim::WalkerStats* stats) {
  sim::World world(scenario, seed);
  const int every = std::max(1, static_cast<int>(std::lround(def.step_s / scenario.dt)));
  const std::size_t n = world.people().size() - scenario.recorded.size();
  std::vector<TrackSeries> tracks(n);
  for (std::size_t i = 0; i < n; ++i) {
    tracks[i].id = static_cast<int>(i);
    tracks[i].mobile = !world.people()[i].stationary;
  }
  auto record = [&] {
    for (std::size_t i = 0; i < n; ++i) {
      tracks[i].position.push_back(world.people()[i].position);
      tracks[i].present.push_back(1);
    }
  };
  record();
  const auto total = static_cast<std::int64_t>(std::llround(scenario.duration / scenario.dt));
  for (std::int64_t k = 1; k <= total; ++k) {
    world.step();
    if (k % every == 0) record();
  }
  MotionSamples out;
  collect_motion(tracks, world.obstacles(), def, out);
  if (stats) *stats = world.walker_stats();
  return out;
}

std::vector<sim::Obstacle> scenario_obstacles(const sim::Scenario& scenario) {
  return sim::World(scenario, 0).obstacles();
}

double ks_statistic(std::vector<double> a, std::vector<double> b) {
  if (a.empty() || b.empty()) return 0.0;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  std::size_t i = 0, j = 0;
  double d = 0.0;
  while (i < a.size() && j < b.size()) {
    const double x = std::min(a[i], b[j]);
    while (i < a.size() && a[i] <= x) ++i;  // step both CDFs past every value equal to x
    while (j < b.size() && b[j] <= x) ++j;
    d = std::max(d, std::fabs(static_cast<double>(i) / na - static_cast<double>(j) / nb));
  }
  return d;
}

double wasserstein1(std::vector<double> a, std::vector<double> b) {
  if (a.empty() || b.empty()) return 0.0;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  // Integrate |F_a - F_b| over the merged breakpoints.
  std::size_t i = 0, j = 0;
  double x = std::min(a.front(), b.front()), w = 0.0;
  while (i < a.size() || j < b.size()) {
    const double next = j >= b.size() || (i < a.size() && a[i] <= b[j]) ? a[i] : b[j];
    w += std::fabs(static_cast<double>(i) / na - static_cast<double>(j) / nb) * (next - x);
    x = next;
    while (i < a.size() && a[i] <= x) ++i;
    while (j < b.size() && b[j] <= x) ++j;
  }
  return w;
}

std::vector<double> histogram(const std::vector<double>& v, double lo, double hi, int bins) {
  std::vector<double> h(static_cast<std::size_t>(std::max(bins, 1)), 0.0);
  if (v.empty() || !(hi > lo)) return h;
  for (const double x : v) {
    const int b = std::clamp(static_cast<int>(std::floor((x - lo) / (hi - lo) * bins)), 0, bins - 1);
    h[static_cast<std::size_t>(b)] += 1.0;
  }
  for (auto& c : h) c /= static_cast<double>(v.size());
  return h;
}

}  // namespace crowdsight::eval
