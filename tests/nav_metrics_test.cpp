// Navigation metrics (eval/README.md "Navigation", issue 12), each against hand-computed values on tiny
// trajectories, and the percentile bootstrap.
#include <crowdsight/eval/nav_metrics.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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
  const std::vector<std::optional<double>> constant{2.0, 2.0, std::nullopt, 2.0};
  const auto c = bootstrap_mean(constant);
  EXPECT_EQ(c.n, 3);
  EXPECT_DOUBLE_EQ(*c.mean, 2.0);
  EXPECT_DOUBLE_EQ(*c.lo, 2.0);
  EXPECT_DOUBLE_EQ(*c.hi, 2.0);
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
}
