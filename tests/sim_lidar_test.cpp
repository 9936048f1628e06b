// The analytic LiDAR against hand-computed distances, and the tracker's occlusion behaviour.
#include "sim_test_util.hpp"

#include <crowdsight/sim/episode.hpp>
#include <crowdsight/sim/lidar.hpp>
#include <crowdsight/sim/tracker.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace crowdsight::sim {
namespace {

using test::box;
using test::circle;
using test::empty_room;

constexpr double kPi = std::numbers::pi;

Scenario lidar_room() {
  Scenario s = empty_room();
  s.robot.x = 0.0;
  s.robot.y = 0.0;
  return s;
}

double ray_angle(const LidarScan& scan, int i, double yaw = 0.0) {
  return yaw + scan.scan.angle_min + i * scan.scan.angle_increment;
}

TEST(SimLidar, RangesEqualAnalyticDistanceToCircle) {
  Scenario s = lidar_room();
  s.obstacles.push_back(circle({2.0, 0.5}, 0.5));
  World w(s, 0);
  Rng noise(1);
  LidarScan scan;
  cast_scan(w, s.lidar, noise, scan);
  ASSERT_EQ(scan.scan.ranges.size(), 360u);
  EXPECT_NEAR(scan.scan.angle_min, -kPi, 1e-12);
  EXPECT_NEAR(scan.scan.angle_increment, 2 * kPi / 360, 1e-12);
  int hits = 0;
  for (int i = 0; i < 360; ++i) {
    const double a = ray_angle(scan, i);
    // Ray (cos a, sin a) t against |x - c| = r.
    const double b = std::cos(a) * 2.0 + std::sin(a) * 0.5;
    const double disc = b * b - (2.0 * 2.0 + 0.5 * 0.5 - 0.25);
    if (disc > 1e-9 && b > 0) {
      ++hits;
      EXPECT_NEAR(scan.scan.ranges[i], b - std::sqrt(disc), 1e-5) << "ray " << i;
      EXPECT_EQ(scan.hits[i].kind, HitKind::Obstacle);
      EXPECT_EQ(scan.hits[i].id, 0);
    } else if (disc < -1e-6 || b < 0) {
      EXPECT_FLOAT_EQ(scan.scan.ranges[i], 3.0f) << "ray " << i;
      EXPECT_EQ(scan.hits[i].kind, HitKind::None);
    }
  }
  // Angular width 2 asin(0.5 / |c|) = 27.9 deg -> 27 or 28 rays.
  EXPECT_GE(hits, 27);
  EXPECT_LE(hits, 29);
  EXPECT_NEAR(scan.scan.ranges[180 + 14], std::hypot(2.0, 0.5) - 0.5, 0.01);  // ray at ~14 deg
}

TEST(SimLidar, RangesEqualAnalyticDistanceToRotatedBox) {
  Scenario s = lidar_room();
  s.robot.yaw = kPi / 2;                                         // rays are in the robot frame
  s.obstacles.push_back(box({0.0, 2.0}, {0.6, 0.25}));           // face at y = 1.75
  s.obstacles.push_back(box({-2.0, 0.0}, {0.3, 0.3}, kPi / 4));  // diamond, corner at x = -2 + 0.424
  World w(s, 0);
  Rng noise(1);
  LidarScan scan;
  cast_scan(w, s.lidar, noise, scan);
  int face = 0, corner = 0;
  for (int i = 0; i < 360; ++i) {
    const double a = ray_angle(scan, i, s.robot.yaw);
    const double c = std::cos(a), sn = std::sin(a);
    if (sn > 0 && std::fabs(1.75 / sn * c) < 0.599) {
      ++face;
      EXPECT_NEAR(scan.scan.ranges[i], 1.75 / sn, 1e-5) << "ray " << i;
      EXPECT_EQ(scan.hits[i].id, 0);
    }
    // Diamond |x + 2| + |y| = 0.3 sqrt 2, near side x > -2: (-2 - x) ... solve along the ray.
    if (c < 0) {
      const double k = 0.3 * std::sqrt(2.0);
      // Right half of the diamond: (x + 2) + |y| = k with x = t c, y = t s.
      const double t = (k - 2.0) / (c + std::fabs(sn));
      const double x = t * c;
      if (t > 0 && x + 2.0 > 0.01 && x + 2.0 < k - 0.01) {
        ++corner;
        EXPECT_NEAR(scan.scan.ranges[i], t, 1e-5) << "ray " << i;
        EXPECT_EQ(scan.hits[i].id, 1);
      }
    }
  }
  EXPECT_GT(face, 30);
  EXPECT_GT(corner, 8);
  // With yaw = 90 deg the ray pointing at world +y is the robot's 0-bearing ray (index 180).
  EXPECT_NEAR(scan.scan.ranges[180], 1.75, 1e-5);
}

TEST(SimLidar, PartialFovAndPeopleBlockRays) {
  Scenario s = lidar_room();
  s.obstacles.push_back(circle({2.5, 0.0}, 0.3));
  s.people.push_back(test::standing({1.0, 0.0}));
  s.lidar.fov = kPi;
  s.lidar.rays = 181;
  World w(s, 0);
  Rng noise(1);
  LidarScan scan;
  cast_scan(w, s.lidar, noise, scan);
  EXPECT_NEAR(scan.scan.angle_min, -kPi / 2, 1e-12);
  EXPECT_NEAR(scan.scan.angle_increment, kPi / 180, 1e-12);
  EXPECT_NEAR(scan.scan.ranges[90], 0.8, 1e-5);  // the person, not the circle behind
  EXPECT_EQ(scan.hits[90].kind, HitKind::Person);
  EXPECT_EQ(scan.hits[90].id, 0);
  EXPECT_FLOAT_EQ(scan.scan.ranges[0], 3.0f);  // -90 deg: nothing
}

TEST(SimLidar, NoiseIsSeededAndClamped) {
  Scenario s = lidar_room();
  s.obstacles.push_back(circle({2.0, 0.0}, 0.5));
  s.lidar.noise_sigma = 0.05;
  World w(s, 0);
  LidarScan a, b;
  Rng n1(9), n2(9);
  cast_scan(w, s.lidar, n1, a);
  cast_scan(w, s.lidar, n2, b);
  EXPECT_EQ(a.scan.ranges, b.scan.ranges);
  EXPECT_NE(a.scan.ranges[180], 1.5f);
  EXPECT_NEAR(a.scan.ranges[180], 1.5, 0.25);
  for (float r : a.scan.ranges) {
    EXPECT_GE(r, 0.0f);
    EXPECT_LE(r, 3.0f);
  }
}

// A walker starting in the shadow of an occluder, walking out of it along +y.
void expect_hidden_then_tracked(Scenario s, double shadow_edge_y) {
  s.people.push_back(test::walker({2.0, 0.0}, {{2.0, 2.2}}, 1.0));
  const int id = static_cast<int>(s.people.size()) - 1;
  Episode e(s, 0);
  Frame f;
  ASSERT_TRUE(e.next(f));
  EXPECT_FALSE(f.person_visible[static_cast<std::size_t>(id)]);
  EXPECT_LT(f.person_hits[static_cast<std::size_t>(id)], s.tracker.min_hits);
  EXPECT_TRUE(std::none_of(f.tracks.begin(), f.tracks.end(), [&](const auto& t) { return t.id == id; }));
  int first_seen = -1;
  while (e.next(f) && f.time < 3.0) {
    const bool tracked =
        std::any_of(f.tracks.begin(), f.tracks.end(), [&](const auto& t) { return t.id == id; });
    EXPECT_EQ(tracked, static_cast<bool>(f.person_visible[static_cast<std::size_t>(id)]));
    if (tracked && first_seen < 0) {
      first_seen = static_cast<int>(f.index);
      const auto& p = f.people[static_cast<std::size_t>(id)];
      EXPECT_GT(p.position.y(), shadow_edge_y) << "it is seen only once out of the shadow";
      const auto t =
          *std::find_if(f.tracks.begin(), f.tracks.end(), [&](const auto& tr) { return tr.id == id; });
      EXPECT_EQ(t.position, p.position);  // no tracker noise configured
      EXPECT_EQ(t.velocity, p.velocity);
    }
  }
  EXPECT_GE(first_seen, 1) << "the person became tracked after stepping out";
}

TEST(SimTracker, PersonBehindWallIsHiddenUntilItStepsOut) {
  Scenario s = lidar_room();
  s.obstacles.push_back(box({1.5, 0.0}, {0.1, 0.8}));
  // Shadow edge at atan(0.8 / 1.4) = 29.7 deg; the walker (0.2 m at ~2.1 m, ~5.4 deg half-width)
  // needs two rays beyond it: y > 0.9.
  expect_hidden_then_tracked(s, 0.9);
}

TEST(SimTracker, PersonBehindPersonIsHiddenUntilItStepsOut) {
  Scenario s = lidar_room();
  s.people.push_back(test::standing({1.0, 0.0}));
  Episode e(s, 0);
  Frame f;
  ASSERT_TRUE(e.next(f));
  EXPECT_TRUE(f.person_visible[0]) << "the occluder itself is tracked";
  // Occluder edge at asin(0.2 / 1) = 11.5 deg, walker half-width 5.7 deg: seen from y > ~0.2.
  expect_hidden_then_tracked(s, 0.19);
}

TEST(SimTracker, CountsHitsAndAppliesMinHits) {
  LidarScan scan;
  scan.hits = {{HitKind::Person, 1}, {HitKind::Person, 1}, {HitKind::Obstacle, 0}, {HitKind::Person, 0}};
  EXPECT_EQ(count_person_hits(scan, 3), (std::vector<int>{1, 2, 0}));
}

TEST(SimEpisode, FramesAtTheLidarRateFromTimeZero) {
  Scenario s = lidar_room();
  s.obstacles.push_back(circle({1.5, 0.0}, 0.3));
  s.obstacles.push_back(circle({-4.0, -4.0}, 0.3));  // out of range
  s.duration = 2.0;
  Episode e(s, 0);
  Frame f;
  int n = 0;
  while (e.next(f)) {
    EXPECT_EQ(f.index, n);
    EXPECT_NEAR(f.time, 0.1 * n, 1e-9);
    EXPECT_TRUE(f.obstacle_seen[0]);
    EXPECT_FALSE(f.obstacle_seen[1]);
    ++n;
  }
  EXPECT_EQ(n, 20);
  EXPECT_EQ(e.world().step_index(), 19 * 2);
}

}  // namespace
}  // namespace crowdsight::sim
