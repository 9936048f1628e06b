// The reaction-based walkers in the Box2D world: swerves, no overlaps, determinism.
#include "sim_test_util.hpp"

#include "../tools/bench/bench_room.hpp"  // the benchmarks' world, pinned below

#include <crowdsight/sim/episode.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

namespace crowdsight::sim {
namespace {

using test::box;
using test::circle;
using test::distance_to;
using test::empty_room;
using test::walker;

TEST(SimWorld, PersonSwervesAroundObstacleOnItsPath) {
  Scenario s = empty_room();
  s.obstacles.push_back(circle({0.0, 0.0}, 0.4));
  s.people.push_back(walker({-3.0, 0.0}, {{3.0, 0.0}}));
  World w(s, 0);
  const auto& obstacle = w.obstacles().at(0);
  double max_dev = 0.0, dev_before_front = 0.0, min_clear = 1e9, first_react_dist = -1.0;
  for (int i = 0; i < 200 && w.people()[0].position.x() < 2.5; ++i) {
    w.step();
    const PersonState& p = w.people()[0];
    const double clear = distance_to(obstacle, p.position) - p.radius;
    min_clear = std::min(min_clear, clear);
    if (p.velocity.norm() > 0.1) {
      const double dev = std::fabs(std::atan2(p.velocity.y(), p.velocity.x()));
      max_dev = std::max(max_dev, dev);
      if (p.position.x() < -0.4) dev_before_front = std::max(dev_before_front, dev);
    }
    if (p.reacting && first_react_dist < 0) {
      EXPECT_EQ(p.reacting_to_obstacle, 0);
      first_react_dist = distance_to(obstacle, p.position);
    }
  }
  EXPECT_GT(w.people()[0].position.x(), 2.5) << "the walker got past the obstacle";
  EXPECT_GT(dev_before_front, 25.0 * std::numbers::pi / 180.0) << "it turned before reaching the obstacle";
  EXPECT_LT(max_dev, 100.0 * std::numbers::pi / 180.0) << "a swerve, not a U-turn";
  EXPECT_GT(min_clear, 0.0) << "it never touched the obstacle";
  EXPECT_GT(first_react_dist, 0.5);
  EXPECT_LE(first_react_dist, s.walker.reaction_distance + 0.1);
}

TEST(SimWorld, HeadOnWalkersPassEachOther) {
  Scenario s = empty_room();
  s.people.push_back(walker({-3.0, 0.0}, {{3.0, 0.0}}));
  s.people.push_back(walker({3.0, 0.0}, {{-3.0, 0.0}}));
  World w(s, 0);
  bool reacted = false;
  for (int i = 0; i < 200; ++i) {
    w.step();
    const auto& a = w.people()[0];
    const auto& b = w.people()[1];
    EXPECT_GT((a.position - b.position).norm(), a.radius + b.radius - 0.03);
    reacted = reacted || a.reacting_to_person == 1;
  }
  EXPECT_TRUE(reacted);
  EXPECT_GT(w.people()[0].position.x(), 2.5);
  EXPECT_LT(w.people()[1].position.x(), -2.5);
}

TEST(SimWorld, PeopleNeverOverlapObstaclesOrEachOther) {
  Scenario s;
  s.bounds.min = {-5, -5};
  s.bounds.max = {5, 5};
  ObstacleGeneratorDef g;
  g.count_min = 6;
  g.count_max = 10;
  g.size_min = 0.4;
  g.size_max = 1.0;
  s.obstacle_generators.push_back(g);
  CrowdGeneratorDef c;
  c.count = 25;
  c.stationary_count = 5;
  s.crowd_generators.push_back(c);
  constexpr double kTolerance = 0.05;  // m, Box2D's contact slop plus one step of penetration
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    World w(s, seed);
    ASSERT_EQ(w.people().size(), 30u);
    int boundary = 0;
    for (const auto& o : w.obstacles()) boundary += o.boundary;
    EXPECT_EQ(boundary, 4);
    double worst = 1e9;
    for (int i = 0; i < 1200; ++i) {
      w.step();
      const auto& people = w.people();
      for (const auto& p : people) {
        for (const auto& o : w.obstacles()) worst = std::min(worst, distance_to(o, p.position) - p.radius);
        for (const auto& q : people)
          if (q.id > p.id) worst = std::min(worst, (p.position - q.position).norm() - p.radius - q.radius);
      }
    }
    EXPECT_GT(worst, -kTolerance) << "seed " << seed;
  }
}

TEST(SimWorld, StationaryPeopleStayPut) {
  Scenario s = empty_room();
  s.people.push_back(test::standing({0.0, 0.0}));
  s.people.push_back(walker({-2.0, 0.05}, {{2.0, 0.05}}));
  World w(s, 0);
  for (int i = 0; i < 100; ++i) w.step();
  EXPECT_TRUE(w.people()[0].stationary);
  EXPECT_EQ(w.people()[0].position, Vec2(0.0, 0.0));
  EXPECT_GT(w.people()[1].position.x(), 1.5);
}

TEST(SimWorld, GeneratorFailureNamesItsLine) {
  Scenario s = empty_room(2.0);
  s.path = "room.yaml";
  ObstacleGeneratorDef g;
  g.count_min = g.count_max = 50;
  g.size_min = g.size_max = 1.0;
  g.line = 7;
  s.obstacle_generators.push_back(g);
  try {
    World w(s, 0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].line, 7);
    EXPECT_NE(std::string(e.what()).find("room.yaml:7:"), std::string::npos) << e.what();
  }
}

TEST(SimWorld, RandomGoalsAreRedrawnOnArrival) {
  Scenario s = empty_room();
  CrowdGeneratorDef c;
  c.count = 3;
  s.crowd_generators.push_back(c);
  World w(s, 5);
  std::vector<Vec2> first;
  for (const auto& p : w.people()) first.push_back(p.goal);
  for (int i = 0; i < 400; ++i) w.step();  // 20 s: every walker reached a goal or got a new one
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_NE(w.people()[i].goal, first[i]) << i;
}

// --- determinism -----------------------------------------------------------------------------

std::uint64_t fnv(std::uint64_t h, const void* data, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 0x100000001b3ull;
  return h;
}

std::uint64_t episode_hash(const Scenario& s, std::uint64_t seed) {
  Episode e(s, seed);
  Frame f;
  std::uint64_t h = 0xcbf29ce484222325ull;
  while (e.next(f)) {
    h = fnv(h, &f.time, sizeof f.time);
    for (const auto& p : f.people) {
      h = fnv(h, p.position.data(), 2 * sizeof(double));
      h = fnv(h, p.velocity.data(), 2 * sizeof(double));
      h = fnv(h, &p.reacting, sizeof p.reacting);
    }
    h = fnv(h, f.lidar.scan.ranges.data(), f.lidar.scan.ranges.size() * sizeof(float));
    for (const auto& r : f.lidar.hits) h = fnv(h, &r.id, sizeof r.id);
    for (const auto& t : f.tracks) {
      h = fnv(h, &t.id, sizeof t.id);
      h = fnv(h, t.position.data(), 2 * sizeof(double));
    }
  }
  return h;
}

Scenario determinism_scenario() {
  Scenario s;
  ObstacleGeneratorDef g;
  g.count_min = 5;
  g.count_max = 9;
  s.obstacle_generators.push_back(g);
  CrowdGeneratorDef c;
  c.count = 12;
  c.stationary_count = 2;
  s.crowd_generators.push_back(c);
  s.lidar.noise_sigma = 0.01;
  s.tracker.position_noise = 0.02;
  s.duration = 20.0;
  return s;
}

TEST(SimDeterminism, SameSeedSameBytesDifferentSeedsDiffer) {
  const Scenario s = determinism_scenario();
  EXPECT_EQ(episode_hash(s, 11), episode_hash(s, 11));
  EXPECT_NE(episode_hash(s, 11), episode_hash(s, 12));
}

TEST(SimDeterminism, PaperScenarioIsReproducible) {
  const Scenario s = load_scenario(std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/paper.yaml");
  EXPECT_EQ(episode_hash(s, 3), episode_hash(s, 3));
}

// Like Box2D's determinism test: this value pins the whole simulation (layout draws, walker model,
// Box2D stepping, LiDAR, tracker noise). Changing it needs a reason: a deliberate change to one of
// those, stated in the commit message. Last changed by issue 13's escape goals for stuck walkers (was
// 0xf8ac3949ecd4d4bc).
TEST(SimDeterminism, PinnedEpisodeHash) {
  EXPECT_EQ(episode_hash(determinism_scenario(), 42), 0x93b4b519e88015ccull);
}

// The same pin for the velocity models (issue 13): the determinism scenario walked by social force
// and by ORCA (A* routes, standing people as ORCA obstacles), and a dense crowd (300 people, 10 or
// none standing: the BM_SimStep* room, bench_room.hpp) stepped 60 times, hashing every person's position,
// velocity and "reacting" flag each step. Pure speed-ups of the models, the neighbour search or the linear
// programs must leave them unchanged; a change of behaviour must say so in its commit message.
std::uint64_t crowd_hash(WalkerModelKind model, int standing) {
  Scenario s = bench::bench_room(300, standing);
  s.walker.model = model;
  World w(s, 5);
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (int k = 0; k < 60; ++k) {
    w.step();
    for (const auto& p : w.people()) {
      h = fnv(h, p.position.data(), 2 * sizeof(double));
      h = fnv(h, p.velocity.data(), 2 * sizeof(double));
      h = fnv(h, &p.reacting, sizeof p.reacting);
      h = fnv(h, &p.reacting_to_person, sizeof p.reacting_to_person);
      h = fnv(h, &p.reacting_to_obstacle, sizeof p.reacting_to_obstacle);
    }
  }
  return h;
}

TEST(SimDeterminism, PinnedEpisodeHashVelocityModels) {
  Scenario s = determinism_scenario();
  s.walker.model = WalkerModelKind::SocialForce;
  EXPECT_EQ(episode_hash(s, 42), 0x61441b5e58f1fddcull) << "social force";
  s.walker.model = WalkerModelKind::Orca;
  EXPECT_EQ(episode_hash(s, 42), 0x2826047d12a2445bull) << "orca";
  EXPECT_EQ(crowd_hash(WalkerModelKind::SocialForce, 10), 0x804526d477634dfbull) << "social force crowd";
  EXPECT_EQ(crowd_hash(WalkerModelKind::Orca, 10), 0x9665f1152a44ef07ull) << "orca crowd";
  // Without standing people ORCA's neighbour search takes its inner-disc path (as in BM_SimStepOrca).
  EXPECT_EQ(crowd_hash(WalkerModelKind::Orca, 0), 0x8a54978f642ba3d2ull) << "orca crowd, nobody standing";
}

}  // namespace
}  // namespace crowdsight::sim
