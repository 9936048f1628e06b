// Navigation metrics (eval/README.md "Navigation", issue 12), each against hand-computed values on tiny
// trajectories, the percentile bootstrap, the Wilson intervals of the rates and the paired differences.
#include <crowdsight/eval/nav_metrics.hpp>
#include <crowdsight/eval/navigation.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <numbers>

using namespace crowdsight;
using namespace crowdsight::eval;
using Eigen::Vector2d;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

NavTrace tiny() {
  NavTrace t;
  t.frame_dt = 0.1;
  t.time = {0.0, 0.1, 0.2, 0.3};
  t.position = {{0, 0}, {0.3, 0.4}, {0.3, 0.4}, {1.3, 0.4}};
  t.speed = {0.0, 1.0, 0.0, 1.0};
  t.person_gap = {kInf, 0.6, 0.4, 0.2};
  return t;
}
}  // namespace

TEST(NavMetrics, SuccessfulEpisode) {
  NavTrace t = tiny();
  t.reached = true;
  t.surprises = 2;
  const auto m = episode_metrics(t);
  EXPECT_TRUE(m.success);
  EXPECT_FALSE(m.collision);
  ASSERT_TRUE(m.time_to_goal_s.has_value());
  EXPECT_DOUBLE_EQ(*m.time_to_goal_s, 0.3);
  EXPECT_DOUBLE_EQ(m.path_length_m, 0.5 + 0.0 + 1.0);  // 3-4-5 step, a pause, 1 m
  ASSERT_TRUE(m.min_person_distance_m.has_value());
  EXPECT_DOUBLE_EQ(*m.min_person_distance_m, 0.2);
  EXPECT_DOUBLE_EQ(m.close_time_s, 0.2);  // two frames with a gap < 0.5 m
  EXPECT_EQ(m.surprises, 2);
  EXPECT_EQ(m.freezing_s, 0.0);  // stops of one frame only
}

TEST(NavMetrics, CollisionIsNoSuccessEvenAtTheGoal) {
  NavTrace t = tiny();
  t.collided = true;
  t.collided_person = true;
  auto m = episode_metrics(t);
  EXPECT_FALSE(m.success);
  EXPECT_TRUE(m.collision);
  EXPECT_TRUE(m.collision_person);
  EXPECT_FALSE(m.collision_obstacle);
  EXPECT_FALSE(m.time_to_goal_s.has_value());
  t.reached = true;
  t.collided_person = false;
  m = episode_metrics(t);
  EXPECT_FALSE(m.success);
  EXPECT_TRUE(m.collision_obstacle);
}

TEST(NavMetrics, NoPersonNoDistance) {
  NavTrace t = tiny();
  t.person_gap.assign(4, kInf);
  const auto m = episode_metrics(t);
  EXPECT_FALSE(m.min_person_distance_m.has_value());
  EXPECT_EQ(m.close_time_s, 0.0);
}

TEST(NavMetrics, FreezingCountsOnlyStopsLongerThanTwoSeconds) {
  auto speeds = [](std::vector<std::pair<int, double>> runs) {
    std::vector<double> v;
    for (auto [n, s] : runs) v.insert(v.end(), static_cast<std::size_t>(n), s);
    return v;
  };
  EXPECT_DOUBLE_EQ(freezing_time(speeds({{1, 1.0}, {25, 0.0}, {1, 1.0}}), 0.1), 2.5);
  EXPECT_DOUBLE_EQ(freezing_time(speeds({{20, 0.0}, {1, 1.0}}), 0.1), 0.0);  // exactly 2 s: not more
  EXPECT_NEAR(freezing_time(speeds({{21, 0.04}, {3, 0.5}, {30, 0.0}}), 0.1), 2.1 + 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(freezing_time(speeds({{30, 0.05}}), 0.1), 0.0);  // 0.05 m/s is not below 0.05
}

namespace {
/// A path of 10 Hz frames (times 0, 0.1, …), built piece by piece.
struct Path {
  std::vector<double> t;
  std::vector<Vector2d> p;
  void add(const Vector2d& q) {
    t.push_back(0.1 * static_cast<double>(t.size()));
    p.push_back(q);
  }
  /// An arc on the circle of radius 1 m about the origin from angle a0 to a1 (deg, a1 < a0: clockwise),
  /// driven at a constant rate in `seconds` (the frame at a0 included only if the path is empty).
  void arc(double a0, double a1, double seconds) {
    const int n = static_cast<int>(std::lround(seconds * 10));
    for (int k = t.empty() ? 0 : 1; k <= n; ++k) {
      const double a = (a0 + (a1 - a0) * k / n) * std::numbers::pi / 180.0;
      add({std::cos(a), std::sin(a)});
    }
  }
  /// Stands at the last position for `seconds`, wiggling by 3 mm (under kNavLoopMinStep).
  void stop(double seconds) {
    const Vector2d q = p.back();
    for (int k = 1; k <= std::lround(seconds * 10); ++k)
      add(q + Vector2d(k % 2 ? 0.003 : 0.0, k % 3 ? 0.0 : -0.003));
  }
  bool loop() const { return contains_loop(t, p); }
};
}  // namespace

TEST(NavMetrics, LoopIsATurnOfMoreThan300DegreesWithin8Seconds) {
  Path line;  // straight, 1 m/s for 10 s
  for (int k = 0; k <= 100; ++k) line.add({0.1 * k, 0.0});
  EXPECT_FALSE(line.loop());
  Path fast;  // a full circle in 6 s: 6 deg per frame, 354 deg between the first and the last heading
  fast.arc(0, 360, 6.0);
  EXPECT_TRUE(fast.loop());
  Path clockwise;  // the sign does not matter
  clockwise.arc(90, -270, 6.0);
  EXPECT_TRUE(clockwise.loop());
  Path slow;  // the same circle in 12 s: 30 deg/s, at most 240 deg within 8 s
  slow.arc(0, 360, 12.0);
  EXPECT_FALSE(slow.loop());
  Path arc270;  // 270 deg, however fast
  arc270.arc(0, 270, 3.0);
  EXPECT_FALSE(arc270.loop());
  Path arc330;  // 330 deg in 5.5 s: 324 deg between the first and the last heading
  arc330.arc(0, 330, 5.5);
  EXPECT_TRUE(arc330.loop());
  Path stops;  // the fast circle with three stops of 0.5 s (3 mm wiggles, skipped): 7.5 s in all
  stops.arc(0, 90, 1.5);
  stops.stop(0.5);
  stops.arc(90, 180, 1.5);
  stops.stop(0.5);
  stops.arc(180, 270, 1.5);
  stops.stop(0.5);
  stops.arc(270, 360, 1.5);
  EXPECT_TRUE(stops.loop());
  Path long_stop;  // a 4 s stop halfway: any 300 deg now take 5 s of driving + the stop, 9 s > 8 s
  long_stop.arc(0, 180, 3.0);
  long_stop.stop(4.0);
  long_stop.arc(180, 360, 3.0);
  EXPECT_FALSE(long_stop.loop());
  Path jitter;  // a stopped robot wiggling on a 4 mm circle for 5 s (60 deg per frame): nothing is kept
  for (int k = 0; k <= 50; ++k)
    jitter.add(0.004 * Vector2d(std::cos(k * std::numbers::pi / 3), std::sin(k * std::numbers::pi / 3)));
  EXPECT_FALSE(jitter.loop());
  Path zigzag;  // headings 0, 90, 0, 90 deg, …: turns of +90, −90, … that never add up
  for (int k = 0; k <= 100; ++k) zigzag.add({0.1 * ((k + 1) / 2), 0.1 * (k / 2)});
  EXPECT_FALSE(zigzag.loop());
  EXPECT_FALSE(contains_loop({}, {}));
  // The metric of an episode is that of its frames.
  NavTrace tr = tiny();
  EXPECT_FALSE(episode_metrics(tr).loop);
  tr.time = fast.t;
  tr.position = fast.p;
  EXPECT_TRUE(episode_metrics(tr).loop);
  // A navigation file does not store the flag: reading it back recomputes it from the path, and
  // navigation.csv's last column and the loop rate report it.
  NavResults r;
  r.seeds = {5};
  for (auto& v : r.episodes) {
    NavEpisodeResult e;
    e.seed = 5;
    e.trace = tr;
    e.metrics = episode_metrics(tr);
    v.push_back(e);
  }
  const auto back = parse_nav_seed(serialize_nav_seed(r, 0, "0123456789abcdef"), "0123456789abcdef", 5);
  ASSERT_TRUE(back.has_value());
  for (const auto& e : *back) EXPECT_TRUE(e.metrics.loop);
  const std::string csv = navigation_csv(r);
  EXPECT_NE(csv.find(",touches_while_stopped,loop\n"), std::string::npos) << csv;
  EXPECT_EQ(csv.substr(csv.size() - 3), ",1\n") << csv;
  EXPECT_EQ(nlohmann::json::parse(navigation_json(r)).at("oracle").at("loop_rate"), 1);
}

TEST(NavMetrics, SurprisesAreFirstSightingsCloseAndInFront) {
  SurpriseCounter c;
  const predictor::Pose2 robot{0.0, 0.0, 0.0};  // facing +x, radius 0.25
  std::vector<Sighting> f0{{1, {0.5, 0.0}}};
  EXPECT_EQ(c.add_frame(robot, 0.25, f0), 0);  // visible from the start: never a surprise
  std::vector<Sighting> f1{{1, {0.5, 0.0}},    // already seen
                           {2, {0.9, 0.3}},    // gap 0.949 - 0.25 = 0.70 m, in front: surprise
                           {3, {1.5, 0.0}},    // gap 1.25 m: too far
                           {4, {-0.5, 0.0}},   // behind
                           {5, {0.0, 0.8}}};   // abeam (bearing 90 deg): counts as in front
  EXPECT_EQ(c.add_frame(robot, 0.25, f1), 2);
  std::vector<Sighting> f2{{2, {0.3, 0.0}}, {3, {0.4, 0.0}}};  // seen before: not first sightings
  EXPECT_EQ(c.add_frame(robot, 0.25, f2), 0);
  EXPECT_EQ(c.count(), 2);
}

TEST(NavMetrics, QuantileIsType7) {
  const std::vector<double> x{1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(quantile_sorted(x, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile_sorted(x, 0.025), 1.075);
  EXPECT_DOUBLE_EQ(quantile_sorted(x, 1.0), 4.0);
}

TEST(NavMetrics, BootstrapIsDeterministicAndBracketsTheMean) {
  // Every seed the same (no seed freezes, say): the mean, and no interval rather than the zero-width [2, 2].
  const std::vector<std::optional<double>> constant{2.0, 2.0, std::nullopt, 2.0};
  const auto c = bootstrap_mean(constant);
  EXPECT_EQ(c.n, 3);
  EXPECT_DOUBLE_EQ(*c.mean, 2.0);
  EXPECT_FALSE(c.lo.has_value());
  EXPECT_FALSE(c.hi.has_value());
  // One seed that differs is spread: [2, 2.75] (the resample means of three values 2, 2, 2.75 with one
  // absent lie in [2, 2.75]).
  const auto d = bootstrap_mean(std::vector<std::optional<double>>{2.0, 2.0, std::nullopt, 2.75});
  ASSERT_TRUE(d.lo.has_value());
  EXPECT_DOUBLE_EQ(*d.lo, 2.0);
  EXPECT_DOUBLE_EQ(*d.hi, 2.75);
  std::vector<std::optional<double>> coin;
  for (int i = 0; i < 80; ++i) coin.push_back(i % 4 == 0 ? 1.0 : 0.0);  // mean 0.25
  const auto a = bootstrap_mean(coin), b = bootstrap_mean(coin);
  EXPECT_DOUBLE_EQ(*a.mean, 0.25);
  EXPECT_EQ(*a.lo, *b.lo);
  EXPECT_EQ(*a.hi, *b.hi);
  EXPECT_LT(*a.lo, 0.25);
  EXPECT_GT(*a.hi, 0.25);
  // Binomial standard error sqrt(0.25 * 0.75 / 80) = 0.048: the 95 % interval is about +-0.095.
  EXPECT_NEAR(*a.hi - *a.lo, 2 * 1.96 * 0.0484, 0.03);
  const auto none = bootstrap_mean(std::vector<std::optional<double>>{std::nullopt});
  EXPECT_FALSE(none.mean.has_value());
  // One present value (say one successful seed of four): its mean, but no interval rather than [x, x].
  const auto one =
      bootstrap_mean(std::vector<std::optional<double>>{std::nullopt, 37.3, std::nullopt, std::nullopt});
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(*one.mean, 37.3);
  EXPECT_FALSE(one.lo.has_value());
  EXPECT_FALSE(one.hi.has_value());
}

namespace {
EpisodeMetrics outcome(bool collision, std::optional<double> time_to_goal) {
  EpisodeMetrics m;
  m.collision = m.collision_person = collision;
  m.success = time_to_goal.has_value();
  m.time_to_goal_s = time_to_goal;
  return m;
}
}  // namespace

TEST(NavMetrics, PairedOracleMinusLidarOnlyIsPerSeed) {
  // Three seeds. lidar_only: collides on 0 and 1, reaches the goal on 2 in 20 s. oracle: reaches on 0
  // (18 s) and 2 (21 s), collides on 1. predictor: lidar_only's episodes; memory: the oracle's.
  NavResults r;
  r.seeds = {0, 1, 2};
  const EpisodeMetrics lidar[] = {outcome(true, {}), outcome(true, {}), outcome(false, 20.0)};
  const EpisodeMetrics oracle[] = {outcome(false, 18.0), outcome(true, {}), outcome(false, 21.0)};
  for (std::size_t s = 0; s < 3; ++s) {
    NavEpisodeResult l, o;
    l.seed = o.seed = s;
    l.metrics = lidar[s], o.metrics = oracle[s];
    r.episodes[static_cast<int>(NavVariant::LidarOnly)].push_back(l);
    r.episodes[static_cast<int>(NavVariant::Predictor)].push_back(l);
    r.episodes[static_cast<int>(NavVariant::Oracle)].push_back(o);
    r.episodes[static_cast<int>(NavVariant::Memory)].push_back(o);
  }
  const auto j = nlohmann::json::parse(navigation_json(r));
  const auto& d = j.at("paired_oracle_minus_lidar_only");
  // Collision, a rate: Newcombe's paired score interval of the table a = 1 (seed 1: both), b = 0, c = 1
  // (seed 0: lidar_only only), d = 1 (seed 2): φ = 0 (A = 1 ≤ n/2), θ = −1/3 and the Wilson limits of 1 of 3
  // [0.0615, 0.7923] on both sides give [−1/3 − √(0.2718² + 0.4590²), −1/3 + √(0.2718² + 0.4590²)] =
  // [−0.7178, 0.3158].
  EXPECT_NEAR(d.at("collision_rate").at("mean").get<double>(), -1.0 / 3.0, 1e-6);
  EXPECT_NEAR(d.at("collision_rate").at("ci95")[0].get<double>(), -0.717775, 1e-5);
  EXPECT_NEAR(d.at("collision_rate").at("ci95")[1].get<double>(), 0.315801, 1e-5);
  EXPECT_EQ(d.at("collision_rate").at("n"), 3);
  // The bootstrap of the per-seed differences d = (−1, 0, 0), which the rates used before, is [−1, 0]
  // (resample means in {−1, −2/3, −1/3, 0}; P(−1) = 1/27 and P(0) = 8/27 are both above 2.5 %).
  const std::vector<std::optional<double>> dc = {-1.0, 0.0, 0.0};
  const NavEstimate e = bootstrap_mean(dc);
  EXPECT_EQ(*e.lo, -1.0);
  EXPECT_EQ(*e.hi, 0.0);
  // Time to goal: only seed 2 has both successful: d = 21 − 20 = +1 over n = 1.
  EXPECT_EQ(d.at("time_to_goal_s").at("mean"), 1);
  EXPECT_EQ(d.at("time_to_goal_s").at("ci95"), nlohmann::json::array({nullptr, nullptr}));  // one value
  EXPECT_EQ(d.at("time_to_goal_s").at("n"), 1);
  // Success: d = (+1, 0, 0).
  EXPECT_NEAR(d.at("success_rate").at("mean").get<double>(), 1.0 / 3.0, 1e-6);
  // The predictor's pair is next to it and is 0 (its episodes are lidar_only's); the memory's is computed
  // from the memory's own episodes (here the oracle's).
  EXPECT_EQ(j.at("paired_predictor_minus_lidar_only").at("collision_rate").at("mean"), 0);
  EXPECT_EQ(j.at("paired_memory_minus_lidar_only"), d);
  // predictor − memory = lidar_only − oracle here: collision d = (+1, 0, 0), its CI the mirror of the
  // oracle's.
  EXPECT_NEAR(j.at("paired_predictor_minus_memory").at("collision_rate").at("mean").get<double>(), 1.0 / 3.0,
              1e-6);
  EXPECT_NEAR(j.at("paired_predictor_minus_memory").at("collision_rate").at("ci95")[0].get<double>(),
              -0.315801, 1e-5);
  EXPECT_NEAR(j.at("paired_predictor_minus_memory").at("collision_rate").at("ci95")[1].get<double>(),
              0.717775, 1e-5);
  // navigation.md: the four paired columns, predictor, oracle and memory against lidar_only, then predictor
  // against memory.
  const std::string md = navigation_markdown(r, "tiny");
  EXPECT_NE(md.find("| predictor − lidar_only (paired) | oracle − lidar_only (paired) | memory − lidar_only "
                    "(paired) | predictor − memory (paired) |\n|---|---|---|---|---|---|---|---|---|\n"),
            std::string::npos)
      << md;
  // A cell over fewer seeds than the run's says so; one value has no interval.
  EXPECT_NE(
      md.find(
          "| time to goal (s) | 20.000 [–, –] (n = 1) | 20.000 [–, –] (n = 1) | 19.500 [18.000, "
          "21.000] (n = 2) | 19.500 [18.000, 21.000] (n = 2) | 0.000 [–, –] (n = 1) | 1.000 [–, –] (n = 1) "
          "| 1.000 [–, –] (n = 1) | -1.000 [–, –] (n = 1) |\n"),
      std::string::npos)
      << md;
  // Timeouts: neither goal nor collision (none here); overlap: a person's disc overlapping the robot's at any
  // speed (no person distances here, so none).
  // Rates carry Wilson intervals: 0 of 3 is [0, z²/3 / (1 + z²/3)] = [0, 0.5615], not [0, 0]; lidar_only's
  // collisions, 2 of 3, are [0.2077, 0.9385].
  EXPECT_NE(md.find("| timeout | 0.000 [0.000, 0.561] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| overlap with a person (any speed) | 0.000 [0.000, 0.561] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| collision | 0.667 [0.208, 0.939] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| collision |"), std::string::npos);
  EXPECT_NE(
      md.find("| -0.333 [-0.718, 0.316] | -0.333 [-0.718, 0.316] | 0.333 [-0.316, 0.718] |\n| collision "
              "(person)"),
      std::string::npos)
      << md;
}

TEST(NavMetrics, RatesHaveWilsonScoreIntervals) {
  // Hand-computed with z = 1.959963984540054: p = k/n, centre = (p + z²/2n) / (1 + z²/n), half-width =
  // z sqrt(p(1 − p)/n + z²/4n²) / (1 + z²/n).
  auto outcomes = [](int k, int n) {
    std::vector<std::optional<double>> v;
    for (int i = 0; i < n; ++i) v.push_back(i < k ? 1.0 : 0.0);
    return v;
  };
  const NavEstimate none = wilson_rate(outcomes(0, 80));  // no event in 80 seeds: not [0, 0]
  EXPECT_EQ(*none.mean, 0.0);
  EXPECT_EQ(*none.lo, 0.0);  // exactly 0 (the formula gives 0 up to rounding)
  EXPECT_NEAR(*none.hi, 0.0458181, 1e-6);
  const NavEstimate half = wilson_rate(outcomes(5, 10));
  EXPECT_DOUBLE_EQ(*half.mean, 0.5);
  EXPECT_NEAR(*half.lo, 0.236593, 1e-6);
  EXPECT_NEAR(*half.hi, 0.763407, 1e-6);
  const NavEstimate all = wilson_rate(outcomes(3, 3));  // every seed: exactly 1 above, mirror of 0 of 3
  EXPECT_EQ(*all.hi, 1.0);
  EXPECT_NEAR(*all.lo, 1.0 - 0.561497, 1e-6);
  const NavEstimate one = wilson_rate(outcomes(1, 1));  // one seed is enough for a (wide) interval
  EXPECT_NEAR(*one.lo, 0.206549, 1e-6);
  EXPECT_EQ(*one.hi, 1.0);
  // Absent outcomes are not episodes: 1 of {1, –, 0, 0} is 1 of 3.
  const NavEstimate gaps = wilson_rate(std::vector<std::optional<double>>{1.0, std::nullopt, 0.0, 0.0});
  EXPECT_EQ(gaps.n, 3);
  EXPECT_NEAR(*gaps.mean, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(*gaps.lo, 0.0614919, 1e-6);
  EXPECT_NEAR(*gaps.hi, 0.792340, 1e-6);
  EXPECT_FALSE(wilson_rate(std::vector<std::optional<double>>{std::nullopt}).mean.has_value());
  // Interval contains the rate and widens as n shrinks at the same rate (property).
  for (int n = 2; n <= 64; n *= 2) {
    const NavEstimate a = wilson_rate(outcomes(n / 2, n)), b = wilson_rate(outcomes(n, 2 * n));
    EXPECT_LT(*a.lo, 0.5);
    EXPECT_GT(*a.hi, 0.5);
    EXPECT_GT(*a.hi - *a.lo, *b.hi - *b.lo) << n;
  }
}

TEST(NavMetrics, PairedRatesHaveNewcombeIntervals) {
  // Newcombe's paired score interval (method 10), hand-computed from the Wilson limits above: a = both have
  // the event, b = the variant only, c = the base only, d = neither (eval/README.md, Navigation).
  auto table = [](int a, int b, int c, int d) {
    std::pair<std::vector<std::optional<double>>, std::vector<std::optional<double>>> t;
    auto add = [&t](int k, double x, double y) {
      for (int i = 0; i < k; ++i) t.first.push_back(x), t.second.push_back(y);
    };
    add(a, 1, 1), add(b, 1, 0), add(c, 0, 1), add(d, 0, 0);
    return t;
  };
  {  // no event in either variant: ±(Wilson upper of 0 of 80), where the bootstrap gave [0, 0]
    const auto [v, w] = table(0, 0, 0, 80);
    const NavEstimate e = newcombe_paired_rate(v, w);
    EXPECT_EQ(e.n, 80);
    EXPECT_EQ(*e.mean, 0.0);
    EXPECT_NEAR(*e.lo, -0.0458181, 1e-6);
    EXPECT_NEAR(*e.hi, 0.0458181, 1e-6);
  }
  {  // positive correlation, A = 59·80 − 6·16 = 4624 > n/2: φ = (4624 − 80.5) / √(65·96·75·86) = 0.716174
    const auto [v, w] = table(59, 6, 16, 80);
    const NavEstimate e = newcombe_paired_rate(v, w);
    EXPECT_NEAR(*e.mean, -10.0 / 161.0, 1e-12);
    EXPECT_NEAR(*e.lo, -0.118621, 1e-6);
    EXPECT_NEAR(*e.hi, -0.004625, 1e-6);
  }
  {  // 0 ≤ A = 1·12 − 1·7 = 5 ≤ n/2 = 10.5: φ = 0, the two Wilson half-widths added in quadrature
    const auto [v, w] = table(1, 1, 7, 12);
    const NavEstimate e = newcombe_paired_rate(v, w);
    EXPECT_NEAR(*e.mean, -6.0 / 21.0, 1e-12);
    EXPECT_NEAR(*e.lo, -0.506920, 1e-6);
    EXPECT_NEAR(*e.hi, -0.025559, 1e-6);
  }
  {  // negative A = −9: φ = −9 / √(3·77·3·77) = −0.038961, symmetric here because b = c
    const auto [v, w] = table(0, 3, 3, 74);
    const NavEstimate e = newcombe_paired_rate(v, w);
    EXPECT_EQ(*e.mean, 0.0);
    EXPECT_NEAR(*e.lo, -0.072337, 1e-6);
    EXPECT_NEAR(*e.hi, 0.072337, 1e-6);
  }
  {  // one seed, the variant only: θ = 1, the upper end clamped to 1
    const auto [v, w] = table(0, 1, 0, 0);
    const NavEstimate e = newcombe_paired_rate(v, w);
    EXPECT_EQ(*e.mean, 1.0);
    EXPECT_NEAR(*e.lo, -0.122109, 1e-6);
    EXPECT_EQ(*e.hi, 1.0);
  }
  // A seed where either has no outcome is left out; swapping the variants mirrors the interval.
  const std::vector<std::optional<double>> v{1.0, std::nullopt, 0.0, 1.0, 0.0},
      w{0.0, 1.0, std::nullopt, 1.0, 0.0};
  const NavEstimate e = newcombe_paired_rate(v, w), m = newcombe_paired_rate(w, v);
  EXPECT_EQ(e.n, 3);  // table (1, 1, 0, 1)
  EXPECT_NEAR(*e.mean, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(*e.lo, -0.315801, 1e-6);
  EXPECT_NEAR(*e.hi, 0.717775, 1e-6);
  EXPECT_NEAR(*m.lo, -*e.hi, 1e-12);
  EXPECT_NEAR(*m.hi, -*e.lo, 1e-12);
  EXPECT_FALSE(newcombe_paired_rate(std::vector<std::optional<double>>{std::nullopt},
                                    std::vector<std::optional<double>>{1.0})
                   .mean.has_value());
  // Property: the interval contains θ and narrows as the seeds double at the same table shares.
  for (int k = 1; k <= 16; k *= 2) {
    const auto [v1, w1] = table(2 * k, 3 * k, k, 10 * k);
    const auto [v2, w2] = table(4 * k, 6 * k, 2 * k, 20 * k);
    const NavEstimate a = newcombe_paired_rate(v1, w1), b = newcombe_paired_rate(v2, w2);
    EXPECT_LT(*a.lo, *a.mean);
    EXPECT_GT(*a.hi, *a.mean);
    EXPECT_GT(*a.hi - *a.lo, *b.hi - *b.lo) << k;
  }
}

TEST(NavMetrics, TimeoutAndOverlapRates) {
  // lidar_only's three seeds: reaches the goal although a person's disc overlapped the robot's while it
  // stood (gap -0.01 m: no collision, which needs the robot moving); times out 0.3 m from everyone;
  // collides. Timeout = neither goal nor collision: 1/3. Overlap = any negative gap: 1/3 (the collision's
  // gap is not known here).
  NavResults r;
  r.seeds = {0, 1, 2};
  EpisodeMetrics m[3] = {outcome(false, 20.0), outcome(false, {}), outcome(true, {})};
  m[0].min_person_distance_m = -0.01;
  m[1].min_person_distance_m = 0.3;
  for (std::size_t s = 0; s < 3; ++s) {
    NavEpisodeResult e;
    e.seed = s;
    e.metrics = m[s];
    for (auto& v : r.episodes) v.push_back(e);
  }
  const auto j = nlohmann::json::parse(navigation_json(r));
  EXPECT_NEAR(j.at("lidar_only").at("timeout_rate").get<double>(), 1.0 / 3.0, 1e-6);
  EXPECT_NEAR(j.at("lidar_only").at("overlap_rate").get<double>(), 1.0 / 3.0, 1e-6);
  EXPECT_NEAR(j.at("lidar_only").at("success_rate").get<double>(), 1.0 / 3.0, 1e-6);
  EXPECT_NEAR(j.at("lidar_only").at("collision_rate").get<double>(), 1.0 / 3.0, 1e-6);
  // summary.json's interval of a rate is its Wilson interval (1 of 3), not a bootstrap one.
  EXPECT_NEAR(j.at("lidar_only").at("ci95").at("timeout_rate").at(0).get<double>(), 0.0614919, 1e-6);
  EXPECT_NEAR(j.at("lidar_only").at("ci95").at("timeout_rate").at(1).get<double>(), 0.792340, 1e-6);
}

TEST(NavMetrics, MarkdownNamesTheSeedsItAggregates) {
  auto head = [](std::vector<std::uint64_t> seeds) {
    NavResults r;
    r.seeds = seeds;
    for (auto& v : r.episodes) v.resize(seeds.size());
    const std::string md = navigation_markdown(r, "tiny");
    return md.substr(md.find("\n\n") + 2, md.find(", every variant") - md.find("\n\n") - 2);
  };
  EXPECT_EQ(head({0, 1, 2, 3}), "4 seeds (0–3)");
  EXPECT_EQ(head({7}), "1 seed (7)");
  EXPECT_EQ(head({0, 2, 4}), "3 seeds (0, 2, 4)");  // a shard's seeds are not a range
  EXPECT_EQ(head({0, 2, 4, 6, 8, 10, 12, 14, 16, 18}), "10 seeds (0, 2, …, 18)");
}
