// Issue 13: the sim-to-real statistics (KS, Wasserstein-1, histograms, motion samples) on
// hand-computed cases.
#include <crowdsight/eval/motion_stats.hpp>

#include <gtest/gtest.h>

namespace crowdsight::eval {
namespace {

TEST(MotionStats, KolmogorovSmirnovOfKnownSamples) {
  // F_a jumps at 1, 2, 3; F_b at 1.5, 2.5, 3.5: the CDFs differ by 1/3 just after each jump of a.
  EXPECT_NEAR(ks_statistic({1, 2, 3}, {1.5, 2.5, 3.5}), 1.0 / 3.0, 1e-15);
  EXPECT_EQ(ks_statistic({1, 2, 3}, {3, 2, 1}), 0.0);
  EXPECT_EQ(ks_statistic({0, 1}, {5, 6, 7}), 1.0);
  // Ties across the samples: a = {0, 0, 1, 1}, b = {0, 1, 1, 1}: after 0, 1/2 vs 1/4.
  EXPECT_NEAR(ks_statistic({0, 0, 1, 1}, {0, 1, 1, 1}), 0.25, 1e-15);
  EXPECT_EQ(ks_statistic({}, {1.0}), 0.0);
}

TEST(MotionStats, WassersteinOfShiftedSamplesIsTheShift) {
  EXPECT_NEAR(wasserstein1({1, 2, 3, 7}, {1.5, 2.5, 3.5, 7.5}), 0.5, 1e-12);
  EXPECT_NEAR(wasserstein1({0, 0, 1}, {0, 1, 1}), 1.0 / 3.0, 1e-15);  // |2/3 - 1/3| over [0, 1)
  EXPECT_NEAR(wasserstein1({0}, {0, 2}), 1.0, 1e-15);                 // half the mass moves 2
  EXPECT_EQ(wasserstein1({4, 4}, {4}), 0.0);
}

TEST(MotionStats, HistogramFractions) {
  const auto h = histogram({0.1, 0.2, 0.9, 5.0, -1.0}, 0.0, 1.0, 2);
  ASSERT_EQ(h.size(), 2u);
  EXPECT_NEAR(h[0], 3.0 / 5.0, 1e-15);  // 0.1, 0.2 and -1 (clamped)
  EXPECT_NEAR(h[1], 2.0 / 5.0, 1e-15);  // 0.9 and 5 (clamped)
}

TEST(MotionStats, SamplesOfHandMadeTracks) {
  MotionDef def;  // 0.4 s steps, swerve >= 15 deg
  // Person 0 walks +x at 1 m/s (0.4 m per step) then turns 90 deg left at x = 1.2; person 1 stands
  // 2 m away (a neighbour only).
  TrackSeries a;
  a.id = 0;
  for (const sim::Vec2& p :
       {sim::Vec2(0, 0), sim::Vec2(0.4, 0), sim::Vec2(0.8, 0), sim::Vec2(1.2, 0), sim::Vec2(1.2, 0.4)}) {
    a.position.push_back(p);
    a.present.push_back(1);
  }
  TrackSeries b;
  b.id = 1;
  b.mobile = false;
  for (int k = 0; k < 5; ++k) {
    b.position.push_back(a.position[static_cast<std::size_t>(k)] + sim::Vec2(0, -2));
    b.present.push_back(1);
  }
  // A wall surface at x = 2 (a box from x = 2 to 3).
  sim::Obstacle wall;
  wall.shape.type = sim::ShapeType::Box;
  wall.outline = {{2, -5}, {3, -5}, {3, 5}, {2, 5}};
  wall.bound_center = {2.5, 0};
  wall.bound_radius = 5.1;
  MotionSamples s;
  collect_motion({a, b}, {wall}, def, s);
  ASSERT_EQ(s.speed.size(), 4u);
  for (double v : s.speed) EXPECT_NEAR(v, 1.0, 1e-12);
  ASSERT_EQ(s.turning_deg.size(), 3u);
  EXPECT_NEAR(s.turning_deg[0], 0.0, 1e-12);
  EXPECT_NEAR(s.turning_deg[2], 90.0, 1e-12);
  ASSERT_EQ(s.swerve_obstacle_m.size(), 1u);  // the onset at (1.2, 0): 0.8 m from the wall
  EXPECT_NEAR(s.swerve_obstacle_m[0], 0.8, 1e-12);
  ASSERT_EQ(s.nn_distance.size(), 5u);  // only the mobile person's samples
  EXPECT_NEAR(s.nn_distance[0], 2.0, 1e-12);
}

TEST(MotionStats, RecordedTracksResampleOnACommonGrid) {
  sim::RecordedTrack t;
  t.id = 7;
  for (int k = 0; k <= 4; ++k) t.samples.push_back({0.2 * k, sim::Vec2(0.2 * k, 0), sim::Vec2(1, 0)});
  sim::RecordedTrack u;
  u.id = 8;
  u.samples.push_back({0.4, sim::Vec2(5, 5), sim::Vec2(0, 0)});
  const auto s = series_from_recorded({t, u}, MotionDef{});
  ASSERT_EQ(s.size(), 2u);
  ASSERT_EQ(s[0].position.size(), 3u);  // t = 0, 0.4, 0.8
  EXPECT_NEAR(s[0].position[1].x(), 0.4, 1e-12);
  EXPECT_EQ(s[1].present, (std::vector<std::uint8_t>{0, 1, 0}));
}

}  // namespace
}  // namespace crowdsight::eval
