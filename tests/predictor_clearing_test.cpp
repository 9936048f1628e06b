// Stage 4: sensor-based clearing, including the paper's figure configurations.
#include <crowdsight/predictor/sector_clearing.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "predictor_test_util.hpp"

using namespace crowdsight::predictor;
using Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

TEST(Clearing, SectorOfWrapsBearings) {
  EXPECT_EQ(sector_of(0.0, 4), 0);
  EXPECT_EQ(sector_of(kPi / 2 - 1e-9, 4), 0);
  EXPECT_EQ(sector_of(kPi / 2, 4), 1);
  EXPECT_EQ(sector_of(-0.1, 4), 3);  // -0.1 rad == 2 pi - 0.1
  EXPECT_EQ(sector_of(2 * kPi + 0.1, 4), 0);
  EXPECT_EQ(sector_of(-7 * kPi, 36), 18);
}

TEST(Clearing, WorkedThresholds) {
  // 8 rays (45 deg apart), 4 sectors of 90 deg: rays {0,1} {2,3} {4,5} {6,7}.
  Scan s = testutil::uniform_scan(8, 3.0);
  s.ranges = {1.0f, 2.0f, 3.0f, 3.0f, 3.0f, 3.0f, 0.5f, 1.5f};
  SectorThresholds st;
  compute_sector_thresholds(s, 4, st);
  EXPECT_NEAR(st.ray[0], 1.5, 1e-6);
  EXPECT_NEAR(st.ray[1], 3.0, 1e-6);
  EXPECT_NEAR(st.ray[2], 3.0, 1e-6);
  EXPECT_NEAR(st.ray[3], 1.0, 1e-6);
  EXPECT_NEAR(st.threshold[0], (1.0 + 1.5 + 3.0) / 3, 1e-6);  // circular: sector 3 is sector 0's left
  EXPECT_NEAR(st.threshold[1], (1.5 + 3.0 + 3.0) / 3, 1e-6);
  EXPECT_NEAR(st.threshold[2], (3.0 + 3.0 + 1.0) / 3, 1e-6);
  EXPECT_NEAR(st.threshold[3], (3.0 + 1.0 + 1.5) / 3, 1e-6);
}

TEST(Clearing, NonFiniteRangesHandled) {
  Scan s = testutil::uniform_scan(8, 3.0);
  s.ranges = {std::numeric_limits<float>::quiet_NaN(),
              2.0f,
              std::numeric_limits<float>::infinity(),
              9.0f,
              -1.0f,
              -1.0f,
              3.0f,
              3.0f};
  SectorThresholds st;
  compute_sector_thresholds(s, 4, st);
  EXPECT_NEAR(st.ray[0], 2.0, 1e-6);  // NaN ignored
  EXPECT_NEAR(st.ray[1], 3.0, 1e-6);  // inf and > range_max count as range_max
  EXPECT_EQ(st.ray_count[2], 0);      // negative ranges ignored: no evidence -> Ray = 0
  EXPECT_NEAR(st.ray[2], 0.0, 1e-12);
}

TEST(Clearing, DropsInVisibleFreeSpaceKeepsBehindAHit) {
  Scan s = testutil::uniform_scan(360, 3.0);
  testutil::set_rays(s, 60 * kDeg, 120 * kDeg, 1.0);  // wall 1 m ahead on the left (+y)
  SectorThresholds st;
  compute_sector_thresholds(s, 36, st);
  const Pose2 robot{};
  EXPECT_FALSE(clearing_keeps(st, robot, {2.0, 0.0}));  // +x: visible free space to 3 m
  EXPECT_TRUE(clearing_keeps(st, robot, {0.0, 2.0}));   // +y, behind the wall at 1 m
  EXPECT_FALSE(clearing_keeps(st, robot, {0.0, 0.5}));  // +y, in front of the wall
  EXPECT_FALSE(clearing_keeps(st, robot, {0.0, 3.5}));  // beyond MAXRAY
}

TEST(Clearing, BearingIsMeasuredInTheRobotFrame) {
  Scan s = testutil::uniform_scan(360, 3.0);
  testutil::set_rays(s, 60 * kDeg, 120 * kDeg, 1.0);  // occluder at robot-frame bearing 90 deg
  SectorThresholds st;
  compute_sector_thresholds(s, 36, st);
  const Pose2 robot{1.0, 1.0, kPi / 2};                 // facing +y: robot-frame 90 deg is world -x
  EXPECT_TRUE(clearing_keeps(st, robot, {-1.0, 1.0}));  // world -x at 2 m: behind the occluder
  EXPECT_FALSE(clearing_keeps(st, robot, {1.0, 3.0}));  // world +y: robot-frame 0 deg, visible
}

TEST(Clearing, PaperFigureVisibleSectorNextToOccludedIsKept) {
  // Paper Fig. "sensor-based clearing", sectors 8 -> 9: sector 8 is fully visible (Ray = 3 m) but its
  // neighbour sector 9 sees an obstacle at 0.9 m. Threshold[8] = (3 + 3 + 0.9) / 3 = 2.3 m, so an estimate
  // at 2.5 m in the *visible* sector 8 (someone about to come out of the occlusion) is kept, while one at
  // 2.0 m is cleared.
  Scan s = testutil::uniform_scan(360, 3.0);
  testutil::set_rays(s, 90 * kDeg, 100 * kDeg - 1e-9, 0.9);  // sector 9 = [90, 100) deg
  SectorThresholds st;
  compute_sector_thresholds(s, 36, st);
  EXPECT_NEAR(st.ray[8], 3.0, 1e-6);
  EXPECT_NEAR(st.threshold[8], 2.3, 1e-6);
  const double b = 85 * kDeg;  // inside sector 8
  EXPECT_TRUE(clearing_keeps(st, Pose2{}, 2.5 * Vector2d(std::cos(b), std::sin(b))));
  EXPECT_FALSE(clearing_keeps(st, Pose2{}, 2.0 * Vector2d(std::cos(b), std::sin(b))));
}

TEST(Clearing, PaperFigureCloseHitClearsBeyondIt) {
  // Sector 7 case: a very close hit (0.4 m) only in sector 7, neighbours see 3 m: Threshold[7] =
  // (3 + 0.4 + 3) / 3 = 2.13 m, so an estimate right behind the close hit (1.0 m) is cleared as noise.
  Scan s = testutil::uniform_scan(360, 3.0);
  testutil::set_rays(s, 70 * kDeg, 80 * kDeg - 1e-9, 0.4);
  SectorThresholds st;
  compute_sector_thresholds(s, 36, st);
  const double b = 75 * kDeg;
  EXPECT_FALSE(clearing_keeps(st, Pose2{}, 1.0 * Vector2d(std::cos(b), std::sin(b))));
  EXPECT_TRUE(clearing_keeps(st, Pose2{}, 2.5 * Vector2d(std::cos(b), std::sin(b))));
}

TEST(Clearing, CheckScan) {
  Scan s = testutil::uniform_scan(360, 3.0);
  EXPECT_EQ(check_scan(s), ScanStatus::Ok);
  EXPECT_EQ(check_scan(s, 360), ScanStatus::Ok);
  EXPECT_EQ(check_scan(s, 180), ScanStatus::WrongSize);
  Scan e = s;
  e.ranges.clear();
  EXPECT_EQ(check_scan(e), ScanStatus::Empty);
  Scan g = s;
  g.angle_increment = 0.0;
  EXPECT_EQ(check_scan(g), ScanStatus::BadGeometry);
  g.angle_increment = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(check_scan(g), ScanStatus::BadGeometry);
  g = s;
  g.angle_increment = 2 * kPi / 100;  // 360 rays over 3.6 turns
  EXPECT_EQ(check_scan(g), ScanStatus::BadGeometry);
  g = s;
  g.range_max = -1.0;
  EXPECT_EQ(check_scan(g), ScanStatus::BadGeometry);
}
