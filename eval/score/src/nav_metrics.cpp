#include <crowdsight/eval/nav_metrics.hpp>
#include <crowdsight/predictor/track_window.hpp>
#include <crowdsight/sim/random.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace crowdsight::eval {

double freezing_time(std::span<const double> speed, double frame_dt) {
  double total = 0.0;
  std::size_t run = 0;
  auto close_run = [&] {
    const double d = static_cast<double>(run) * frame_dt;
    if (d > kNavFreezeMinTime + 1e-9) total += d;
    run = 0;
  };
  for (const double v : speed) {
    if (v < kNavFreezeSpeed)
      ++run;
    else
      close_run();
  }
  close_run();
  return total;
}

bool contains_loop(std::span<const double> time, std::span<const Eigen::Vector2d> position) {
  const std::size_t n = std::min(time.size(), position.size());
  if (n == 0) return false;
  // Per kept sample k >= 1: its time s_k and the cumulative turn Σ_{m=2..k} δ_m (0 at k = 1), so the turn
  // between kept samples i < j is turn[j] − turn[i].
  std::vector<double> at, turn;
  Eigen::Vector2d last = position[0], step = Eigen::Vector2d::Zero();
  for (std::size_t k = 1; k < n; ++k) {
    const Eigen::Vector2d d = position[k] - last;
    if (d.norm() < kNavLoopMinStep) continue;  // under 1 cm from the last kept sample: skipped
    // delta_k: the signed angle from the previous kept step to this one, in (-pi, pi] (0 for the first).
    turn.push_back(turn.empty() ? 0.0 : turn.back() + predictor::turning_angle(step, d));
    at.push_back(time[k]);
    step = d;
    last = position[k];
  }
  for (std::size_t j = 1; j < at.size(); ++j)
    for (std::size_t i = j; i-- > 0 && at[j] - at[i] <= kNavLoopWindow + 1e-9;)
      if (std::abs(turn[j] - turn[i]) > kNavLoopTurn) return true;
  return false;
}

EpisodeMetrics episode_metrics(const NavTrace& tr) {
  EpisodeMetrics m;
  m.collision = tr.collided;
  m.collision_person = tr.collided && tr.collided_person;
  m.collision_obstacle = tr.collided && !tr.collided_person;
  m.success = tr.reached && !tr.collided;
  if (m.success && !tr.time.empty()) m.time_to_goal_s = tr.time.back();
  for (std::size_t k = 1; k < tr.position.size(); ++k)
    m.path_length_m += (tr.position[k] - tr.position[k - 1]).norm();
  for (const double g : tr.person_gap) {
    if (!std::isfinite(g)) continue;
    m.min_person_distance_m = m.min_person_distance_m ? std::min(*m.min_person_distance_m, g) : g;
    if (g < kNavCloseGap) m.close_time_s += tr.frame_dt;
  }
  m.surprises = tr.surprises;
  m.freezing_s = freezing_time(tr.speed, tr.frame_dt);
  m.loop = contains_loop(tr.time, tr.position);
  return m;
}

int SurpriseCounter::add_frame(const predictor::Pose2& robot, double robot_radius,
                               std::span<const Sighting> visible) {
  int n = 0;
  const Eigen::Vector2d c(robot.x, robot.y), h(std::cos(robot.yaw), std::sin(robot.yaw));
  for (const Sighting& s : visible) {
    if (!seen_.insert(s.key).second || first_) continue;
    const Eigen::Vector2d d = s.nearest - c;
    if (d.norm() - robot_radius <= kNavSurpriseRange && d.dot(h) >= 0.0) ++n;
  }
  first_ = false;
  count_ += n;
  return n;
}

double quantile_sorted(std::span<const double> x, double p) {
  if (x.empty()) return 0.0;
  const double h = (static_cast<double>(x.size()) - 1.0) * std::clamp(p, 0.0, 1.0);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, x.size() - 1);
  return x[lo] + (h - static_cast<double>(lo)) * (x[hi] - x[lo]);
}

NavEstimate bootstrap_mean(std::span<const std::optional<double>> v, int resamples, std::uint64_t seed) {
  NavEstimate e;
  double sum = 0;
  for (const auto& x : v)
    if (x) sum += *x, ++e.n;
  if (e.n == 0) return e;
  e.mean = sum / static_cast<double>(e.n);
  if (e.n < 2) return e;  // one value has no spread to resample: no interval (not a zero-width one)
  // Nor have values that are all the same (no seed freezes; a paired difference no seed shows): every
  // resample would return the mean, and [x, x] would read as certainty.
  bool spread = false;
  for (const auto& x : v)
    if (x && *x != *e.mean) spread = true;
  if (!spread) return e;
  sim::Rng rng(seed);
  std::vector<double> means;
  means.reserve(static_cast<std::size_t>(resamples));
  const auto n = static_cast<std::int64_t>(v.size());
  for (int b = 0; b < resamples; ++b) {
    double s = 0;
    std::int64_t k = 0;
    for (std::int64_t i = 0; i < n; ++i) {
      const auto& x = v[static_cast<std::size_t>(rng.uniform_int(0, n - 1))];
      if (x) s += *x, ++k;
    }
    if (k > 0) means.push_back(s / static_cast<double>(k));
  }
  std::sort(means.begin(), means.end());
  if (!means.empty()) {
    e.lo = quantile_sorted(means, 0.025);
    e.hi = quantile_sorted(means, 0.975);
  }
  return e;
}

namespace {

constexpr double kZ975 = 1.959963984540054;  // the 0.975 quantile of the standard normal

/// The Wilson score interval of k events in n ≥ 1 trials (exact 0 below at k = 0, exact 1 above at k = n).
std::pair<double, double> wilson_bounds(std::int64_t k, std::int64_t n_trials) {
  const double n = static_cast<double>(n_trials), p = static_cast<double>(k) / n, z2n = kZ975 * kZ975 / n;
  const double centre = (p + z2n / 2.0) / (1.0 + z2n);
  const double half = kZ975 * std::sqrt(p * (1.0 - p) / n + z2n / (4.0 * n)) / (1.0 + z2n);
  return {k == 0 ? 0.0 : std::max(0.0, centre - half), k == n_trials ? 1.0 : std::min(1.0, centre + half)};
}

}  // namespace

NavEstimate wilson_rate(std::span<const std::optional<double>> outcomes) {
  NavEstimate e;
  std::int64_t k = 0;
  for (const auto& x : outcomes)
    if (x) k += *x != 0.0 ? 1 : 0, ++e.n;
  if (e.n == 0) return e;
  e.mean = static_cast<double>(k) / static_cast<double>(e.n);
  const auto [lo, hi] = wilson_bounds(k, e.n);
  e.lo = lo;
  e.hi = hi;
  return e;
}

NavEstimate newcombe_paired_rate(std::span<const std::optional<double>> variant,
                                 std::span<const std::optional<double>> base) {
  // The paired 2×2 table: a = both have the event, b = the variant only, c = the base only, d = neither.
  std::int64_t a = 0, b = 0, c = 0, d = 0;
  const std::size_t m = std::min(variant.size(), base.size());
  for (std::size_t i = 0; i < m; ++i) {
    if (!variant[i] || !base[i]) continue;
    const bool x = *variant[i] != 0.0, y = *base[i] != 0.0;
    (x ? (y ? a : b) : (y ? c : d)) += 1;
  }
  NavEstimate e;
  e.n = a + b + c + d;
  if (e.n == 0) return e;
  const double n = static_cast<double>(e.n);
  const double p1 = static_cast<double>(a + b) / n, p2 = static_cast<double>(a + c) / n;
  const auto [l1, u1] = wilson_bounds(a + b, e.n);
  const auto [l2, u2] = wilson_bounds(a + c, e.n);
  // φ: the correlation of the two outcomes, 0 when a margin is empty; Newcombe's correction pulls a positive
  // ad − bc toward 0 by n/2 (and to 0 when it is at most n/2).
  double phi = 0.0;
  if (a + b > 0 && c + d > 0 && a + c > 0 && b + d > 0) {
    const double cross =
        static_cast<double>(a) * static_cast<double>(d) - static_cast<double>(b) * static_cast<double>(c);
    const double margins = std::sqrt(static_cast<double>(a + b) * static_cast<double>(c + d) *
                                     static_cast<double>(a + c) * static_cast<double>(b + d));
    phi = cross > n / 2.0 ? (cross - n / 2.0) / margins : cross < 0.0 ? cross / margins : 0.0;
  }
  auto spread = [phi](double x, double y) {
    return std::sqrt(std::max(0.0, x * x - 2.0 * phi * x * y + y * y));
  };
  const double theta = p1 - p2;
  e.mean = theta;
  e.lo = std::max(-1.0, theta - spread(p1 - l1, u2 - p2));
  e.hi = std::min(1.0, theta + spread(p2 - l2, u1 - p1));
  return e;
}

}  // namespace crowdsight::eval
