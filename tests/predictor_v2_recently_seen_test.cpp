// v2 (issue 11, measured, off by default): a new estimate whose place one of the scans of the last window_s
// saw is dropped or fused alone (PredictorDef::recently_seen, RecentScans): what the LiDAR saw free a moment
// ago holds no static obstacle.
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/predictor/visible_space.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "predictor_test_util.hpp"

namespace cp = crowdsight::predictor;
using Eigen::Vector2d;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Robot at the origin; with `blocked`, rays over bearings -10..10 deg end at 0.5 m (a person in front),
/// everything else is free to the 3 m range.
cp::Scan scan(bool blocked) {
  cp::Scan s = cp::testutil::uniform_scan(360, 3.0);
  if (blocked) {
    cp::testutil::set_rays(s, 0.0, 10 * kDeg, 0.5);
    cp::testutil::set_rays(s, 350 * kDeg, 360 * kDeg, 0.5);
  }
  return s;
}

}  // namespace

TEST(V2RecentlySeen, RecentScansSeeWhatAnyKeptScanSawAndForgetAfterTheHorizon) {
  const cp::Pose2 robot{0.0, 0.0, 0.0};
  cp::RecentScans recent;
  const Vector2d behind(2.0, 0.0);  // behind the person of the blocked scan, free in the other
  EXPECT_FALSE(recent.any_sees(behind, 0.2, 0.1));  // nothing kept
  cp::Scan s = scan(false);
  recent.add(0.0, s, robot);
  s = scan(true);  // the caller's scan changes: the kept copy does not
  EXPECT_TRUE(recent.any_sees(behind, 0.2, 0.1));
  recent.add(0.1, s, robot);
  EXPECT_EQ(recent.size(), 2u);
  EXPECT_TRUE(recent.any_sees(behind, 0.2, 0.1));  // the first scan saw it
  recent.forget_older(1.0, 1.0, 0.0);              // 1.0 s old: not longer than the horizon, kept
  EXPECT_EQ(recent.size(), 2u);
  recent.forget_older(1.05, 1.0, 0.0);  // 1.05 s: forgotten; the blocked scan (0.95 s) stays
  EXPECT_EQ(recent.size(), 1u);
  EXPECT_FALSE(recent.any_sees(behind, 0.2, 0.1));      // the ray through it ends at 0.5 m
  EXPECT_TRUE(recent.any_sees({0.0, 2.0}, 0.2, 0.1));   // free to the side
  EXPECT_FALSE(recent.any_sees({3.5, 0.0}, 0.2, 0.1));  // beyond range_max: never seen
  // The scan is seen from where it was taken: from (3, 0) the point (2, 0) lies along the ray at 180 deg,
  // free, and (1, 0) beyond the blocked ray at 0 deg is not seen from the origin.
  recent.clear();
  EXPECT_EQ(recent.size(), 0u);
  recent.add(2.0, scan(true), cp::Pose2{3.0, 0.0, 0.0});
  EXPECT_TRUE(recent.any_sees(behind, 0.2, 0.1));
  recent.clear();
  recent.add(2.0, scan(true), robot);
  EXPECT_FALSE(recent.any_sees({1.0, 0.0}, 0.0, 0.0));
}

// The predictor: a person walks +x at 1 m/s along y = 1, turning left at 0.2 rad a frame from frame 10,
// past a robot at the origin whose scan is free for the first 10 frames, then has a wall 0.8 m to its left
// (rays 30..149 deg) hiding the space behind it. Estimates made behind the wall within one window of the
// free scans are dropped; a window later the same places are kept again (as without the rule).
TEST(V2RecentlySeen, EstimatesWhereAScanOfTheLastWindowSawAreDropped) {
  const auto run = [](bool rule, bool free_first, std::vector<long>& dropped, std::vector<long>& kept,
                      cp::RecentlySeen mode = cp::RecentlySeen::Drop, std::vector<long>* alone = nullptr) {
    cp::PredictorDef def = cp::PredictorDef::paper();
    def.recently_seen = rule ? mode : cp::RecentlySeen::Fuse;
    cp::Predictor p(def);
    cp::Scan wall = cp::testutil::uniform_scan(360, 3.0);
    cp::testutil::set_rays(wall, 30 * kDeg, 150 * kDeg, 0.8);
    Vector2d pos(-2.0, 1.0);
    for (int frame = 0; frame < 40; ++frame) {
      const double heading = frame < 10 ? 0.0 : 0.2 * (frame - 10);
      const Vector2d v(std::cos(heading), std::sin(heading));
      pos += 0.1 * v;
      const std::vector<cp::Track> tracks = {{3, pos, v}};
      p.update(0.1 * frame, cp::Pose2{0.0, 0.0, 0.0}, tracks,
               free_first && frame < 10 ? cp::testutil::uniform_scan(360, 3.0) : wall);
      const cp::FrameDiagnostics& d = p.diagnostics();
      EXPECT_EQ(static_cast<long>(d.raw.size()) - d.stages.sector_cleared - d.stages.recently_seen,
                static_cast<long>(d.kept.size()));
      dropped.push_back(d.stages.recently_seen);
      kept.push_back(static_cast<long>(d.kept.size()));
      if (alone) alone->push_back(d.stages.fused_alone);
    }
  };
  std::vector<long> off_drop, off_kept, wall_drop, wall_kept, free_drop, free_kept;
  run(false, true, off_drop, off_kept);
  run(true, false, wall_drop, wall_kept);  // the wall in every scan
  run(true, true, free_drop, free_kept);   // free for the first second
  long behind_wall = 0;
  for (int f = 0; f < 40; ++f) {
    EXPECT_EQ(off_drop[static_cast<std::size_t>(f)], 0) << f;  // off: never counts
    // Behind the wall the early free scans saw: dropped at least as often as with the wall throughout.
    if (f >= 10 && f <= 19) {
      EXPECT_GE(free_drop[static_cast<std::size_t>(f)], wall_drop[static_cast<std::size_t>(f)]) << f;
      behind_wall += free_drop[static_cast<std::size_t>(f)] - wall_drop[static_cast<std::size_t>(f)];
    }
    // From frame 20 (t = 2.0 s) the newest free scan (t = 0.9 s) is more than a window old: the same.
    if (f >= 20) {
      EXPECT_EQ(free_drop[static_cast<std::size_t>(f)], wall_drop[static_cast<std::size_t>(f)]) << f;
      EXPECT_EQ(free_kept[static_cast<std::size_t>(f)], wall_kept[static_cast<std::size_t>(f)]) << f;
    }
  }
  EXPECT_GT(behind_wall, 0);  // some estimates behind the wall were in the free scans' view
  long kept_with_wall = 0, kept_without_rule = 0;
  for (int f = 20; f < 40; ++f) {
    kept_with_wall += wall_kept[static_cast<std::size_t>(f)];
    kept_without_rule += off_kept[static_cast<std::size_t>(f)];
  }
  EXPECT_GT(kept_with_wall, 0);                  // behind the wall, unseen for a window: kept
  EXPECT_LE(kept_with_wall, kept_without_rule);  // the rule only removes
  // Alone: what Drop drops reaches fusion instead, each as an obstacle of its own; nothing is dropped.
  std::vector<long> alone_drop, alone_kept, alone;
  run(true, true, alone_drop, alone_kept, cp::RecentlySeen::Alone, &alone);
  EXPECT_EQ(alone, free_drop);
  EXPECT_EQ(alone_kept, off_kept);
  for (long d : alone_drop) EXPECT_EQ(d, 0);
}

// sort_out, the one step the predictor and crowdsight-diag-triggers' replica share: Fuse touches nothing and
// keeps no scan; Drop and Alone take out what an earlier scan saw (Alone keeps it aside), then keep the scan.
TEST(V2RecentlySeen, SortOutByHand) {
  const cp::Pose2 robot{0.0, 0.0, 0.0};
  cp::Estimate seen, hidden;
  seen.mean = {2.0, 0.0};    // free in the first scan, behind the person in the second
  hidden.mean = {0.0, 3.5};  // beyond range_max: never seen
  for (const auto mode : {cp::RecentlySeen::Fuse, cp::RecentlySeen::Drop, cp::RecentlySeen::Alone}) {
    cp::PredictorDef def;
    def.recently_seen = mode;
    cp::RecentScans recent;
    std::vector<cp::Estimate> est, alone;
    EXPECT_EQ(recent.sort_out(est, alone, 0.0, scan(false), robot, true, def), 0u);
    est = {seen, hidden};
    const std::size_t n = recent.sort_out(est, alone, 0.1, scan(true), robot, true, def);
    if (mode == cp::RecentlySeen::Fuse) {
      EXPECT_EQ(n, 0u);
      EXPECT_EQ(est.size(), 2u);
      EXPECT_EQ(recent.size(), 0u);
      continue;
    }
    EXPECT_EQ(n, 1u);
    ASSERT_EQ(est.size(), 1u);
    EXPECT_EQ(est[0].mean, hidden.mean);
    EXPECT_EQ(alone.size(), mode == cp::RecentlySeen::Alone ? 1u : 0u);
    EXPECT_EQ(recent.size(), 2u);
    EXPECT_EQ(recent.sort_out(est, alone, 0.2, scan(true), robot, false, def), 0u);  // an unusable scan
    EXPECT_EQ(recent.size(), 2u);                                                    // is not kept
  }
}
