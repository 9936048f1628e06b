// Per-seed randomisation of authored people (jitter_m, start_phase: random) and the warning for
// scenarios whose seeds are all the same episode.
#include "sim_test_util.hpp"

#include <crowdsight/sim/scenario_loader.hpp>
#include <crowdsight/sim/world.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <array>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>

namespace crowdsight::sim {
namespace {

using test::circle;
using test::empty_room;
using test::standing;
using test::walker;
using ::testing::HasSubstr;

/// Distance from p to the segment a-b.
double to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * e)).norm();
}

TEST(AuthoredRandomisation, WithoutJitterEverySeedStartsAsAuthored) {
  Scenario s = empty_room();
  s.people.push_back(walker({-3.0, 1.0}, {{3.0, 1.0}, {3.0, -2.0}}));
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    World w(s, seed);
    EXPECT_EQ(w.people()[0].position, Vec2(-3.0, 1.0));
    EXPECT_EQ(w.people()[0].goal, Vec2(3.0, 1.0));
  }
}

TEST(AuthoredRandomisation, JitterMovesStartAndWaypointsWithinTheDiscPerSeed) {
  Scenario s = empty_room();
  // An obstacle right next to the authored start: jittered starts must avoid it.
  s.obstacles.push_back(circle({-3.0, 1.5}, 0.3));
  PersonDef p = walker({-3.0, 0.9}, {{3.0, 1.0}, {3.0, -2.0}});
  p.jitter = 0.5;
  s.people.push_back(p);
  PersonDef q = standing({2.0, 3.0});
  q.jitter = 0.4;
  s.people.push_back(q);
  std::set<std::pair<double, double>> starts, goals, standing_at;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    World w(s, seed);
    const auto& a = w.people()[0];
    EXPECT_LE((a.position - p.start).norm(), 0.5 + 1e-12);
    EXPECT_GE((a.position - Vec2(-3.0, 1.5)).norm(), 0.3 + a.radius)
        << "start inside the obstacle, seed " << seed;
    EXPECT_LE((a.goal - p.waypoints[0]).norm(), 0.5 + 1e-12);
    EXPECT_LE((w.people()[1].position - q.start).norm(), 0.4 + 1e-12);
    EXPECT_TRUE(w.people()[1].stationary);
    starts.insert({a.position.x(), a.position.y()});
    goals.insert({a.goal.x(), a.goal.y()});
    standing_at.insert({w.people()[1].position.x(), w.people()[1].position.y()});
    // Same seed, same draw.
    World again(s, seed);
    EXPECT_EQ(again.people()[0].position, a.position);
    EXPECT_EQ(again.people()[0].goal, a.goal);
  }
  EXPECT_EQ(starts.size(), 20u);
  EXPECT_EQ(goals.size(), 20u);
  EXPECT_EQ(standing_at.size(), 20u);
}

TEST(AuthoredRandomisation, RandomPhaseStartsOnTheLoopHeadingForTheNextWaypoint) {
  Scenario s = empty_room();
  const std::vector<Vec2> square{{2, -2}, {2, 2}, {-2, 2}, {-2, -2}};
  PersonDef p = walker({-2.0, -2.0}, square);
  p.random_phase = true;
  s.people.push_back(p);
  std::set<int> first_goals;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    World w(s, seed);
    const auto& a = w.people()[0];
    // The start lies on the segment that ends at the person's first goal.
    int k = -1;
    for (int i = 0; i < 4; ++i)
      if ((a.goal - square[static_cast<std::size_t>(i)]).norm() < 1e-12) k = i;
    ASSERT_GE(k, 0) << "goal is not a waypoint";
    const Vec2 from = square[static_cast<std::size_t>((k + 3) % 4)];
    EXPECT_LT(to_segment(a.position, from, square[static_cast<std::size_t>(k)]), 1e-9) << "seed " << seed;
    first_goals.insert(k);
  }
  EXPECT_EQ(first_goals.size(), 4u);  // every side of the loop is drawn in 40 seeds
}

TEST(AuthoredRandomisation, IdenticalSeedsWarning) {
  Scenario s = empty_room();
  s.people.push_back(walker({-3.0, 1.0}, {{3.0, 1.0}}));
  s.people.push_back(standing({2.0, 3.0}));
  EXPECT_THAT(identical_seeds_warning(s), HasSubstr("every seed gives the same episode"));
  auto with = [&](auto change) {
    Scenario t = s;
    change(t);
    return identical_seeds_warning(t);
  };
  EXPECT_EQ(with([](Scenario& t) { t.people[0].jitter = 0.2; }), "");
  EXPECT_EQ(with([](Scenario& t) { t.people[0].random_phase = true; }), "");
  EXPECT_EQ(with([](Scenario& t) { t.people[0].goal_policy = GoalPolicy::RandomGoals; }), "");
  EXPECT_EQ(with([](Scenario& t) { t.lidar.noise_sigma = 0.01; }), "");
  EXPECT_EQ(with([](Scenario& t) { t.tracker.velocity_noise = 0.01; }), "");
  EXPECT_EQ(with([](Scenario& t) {
              ObstacleGeneratorDef g;
              g.count_min = g.count_max = 2;
              t.obstacle_generators.push_back(g);
            }),
            "");
  EXPECT_EQ(with([](Scenario& t) {
              CrowdGeneratorDef g;
              g.stationary_count = 1;
              t.crowd_generators.push_back(g);
            }),
            "");
  // A standing person's random goals draw nothing.
  EXPECT_NE(with([](Scenario& t) { t.people[1].goal_policy = GoalPolicy::RandomGoals; }), "");
}

TEST(AuthoredRandomisation, LoaderReadsJitterAndStartPhase) {
  const std::string head = "world: {min: [-5, -5], max: [5, 5]}\npeople:\n";
  const Scenario s = parse_scenario(
      head + "  - {start: [1, 1], jitter_m: 0.3, start_phase: random, waypoints: [[2, 2], [3, -1]]}\n",
      "t.yaml");
  EXPECT_DOUBLE_EQ(s.people.at(0).jitter, 0.3);
  EXPECT_TRUE(s.people.at(0).random_phase);
  try {
    parse_scenario(head +
                       "  - {start: [1, 1], start_phase: random}\n  - {start: [2, 2], start_phase: late, "
                       "waypoints: [[0, 3]], jitter_m: -1}\n",
                   "t.yaml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_THAT(w, HasSubstr("t.yaml:3: people[0].start_phase: start_phase: random needs waypoints:"));
    EXPECT_THAT(w, HasSubstr("t.yaml:4: people[1].start_phase: expected start or random, got 'late'"));
    EXPECT_THAT(w, HasSubstr("t.yaml:4: people[1].jitter_m: value -1 is out of range [0, 100]"));
  }
}

TEST(AuthoredRandomisation, ValidateAndBatchWarnWhenEverySeedIsTheSame) {
  const std::string dir = std::string(CROWDSIGHT_BINARY_DIR) + "/tests/authored_warning";
  std::string cmd = "rm -rf " + dir + " && mkdir -p " + dir +  // fresh: an old run's out/ would be refused
                    " && printf 'world: {min: [-4, -4], max: [4, 4]}\\nduration: 2\\n"
                    "people:\\n  - {start: [-2, 1], waypoints: [[2, 1]]}\\n' > " +
                    dir + "/fixed.yaml";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  auto run = [](const std::string& args) {
    std::string out;
    FILE* p = popen((std::string(CROWDSIGHT_CLI) + " " + args + " 2>&1").c_str(), "r");
    std::array<char, 4096> buf{};
    std::size_t n = 0;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
    const int st = pclose(p);
    return std::make_pair(WIFEXITED(st) ? WEXITSTATUS(st) : -1, out);
  };
  auto [rc, out] = run("validate " + dir + "/fixed.yaml");
  EXPECT_EQ(rc, 0) << out;
  EXPECT_THAT(out, HasSubstr("fixed.yaml: warning: every seed gives the same episode"));
  std::tie(rc, out) =
      run("batch " + dir + "/fixed.yaml --seeds 2 --no-ablations --no-progress --out " + dir + "/out");
  EXPECT_EQ(rc, 0) << out;
  EXPECT_THAT(out, HasSubstr("[batch] warning: "));
  // paper.yaml varies per seed: no warning.
  std::tie(rc, out) = run("validate " + std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/paper.yaml");
  EXPECT_EQ(rc, 0) << out;
  EXPECT_THAT(out, ::testing::Not(HasSubstr("warning")));
}

}  // namespace
}  // namespace crowdsight::sim
