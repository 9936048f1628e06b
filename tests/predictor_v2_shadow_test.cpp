// Predictor v2 rules measured for issue 11 (all off by default, predictor/README.md), hand-computed cases:
// the own-shadow test (an estimate hidden by its own source person alone), retention by support (a single
// person's front obstacle expires after one window) and the choice of side estimates.
#include <crowdsight/predictor/kalman_fusion.hpp>
#include <crowdsight/predictor/noisy_estimates.hpp>
#include <crowdsight/predictor/visible_space.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace cp = crowdsight::predictor;
using Eigen::Vector2d;

namespace {

/// 360 rays of 1 deg from a robot at the origin (yaw 0), free to 3 m except ray 0 (bearing 0), which returns
/// at 0.8 m: the near surface of a person of radius 0.2 m centred at (1.0, 0).
cp::Scan person_ahead_scan() {
  cp::Scan s;
  s.angle_min = 0.0;
  s.angle_increment = 2.0 * 3.14159265358979323846 / 360;
  s.range_max = 3.0;
  s.ranges.assign(360, 3.0f);
  s.ranges[0] = 0.8f;
  return s;
}

}  // namespace

TEST(V2OwnShadow, HiddenByThePersonAloneAtTheRayEnd) {
  const cp::Scan scan = person_ahead_scan();
  const std::vector<cp::Track> tracks = {{7, {1.0, 0.0}, {0.0, 1.0}}};
  cp::VisibleSpace v;
  v.build(scan, cp::Pose2{0, 0, 0}, tracks);
  const Vector2d person(1.0, 0.0);
  // (1.6, 0): d = 1.6, ray 0 ends at 0.8 < 1.6 - 0.1, at (0.8, 0), 0.2 m from the person <= 0.3: hidden by
  // them.
  EXPECT_TRUE(v.hidden_by({1.6, 0.0}, person, 0.3, 0.1));
  // The same point is not hidden by someone standing at (2, 0): the ray ends 1.2 m from them.
  EXPECT_FALSE(v.hidden_by({1.6, 0.0}, {2.0, 0.0}, 0.3, 0.1));
  // (0.85, 0): 0.8 < 0.85 - 0.1 is false: at the return, not behind it.
  EXPECT_FALSE(v.hidden_by({0.85, 0.0}, person, 0.3, 0.1));
  // (1.6, 0.3): bearing 10.6 deg, nearest ray 11 ends at range_max: visible, hidden by nobody.
  EXPECT_FALSE(v.hidden_by({1.6, 0.3}, person, 0.3, 0.1));
  // Beyond range_max nothing is decided by the rays.
  EXPECT_FALSE(v.hidden_by({3.5, 0.0}, person, 0.3, 0.1));
}

TEST(V2RetentionBySupport, SinglePersonFrontObstacleExpiresAfterOneWindow) {
  cp::PredictorDef def;  // window_s 1 s, retention_s 3 s (retain_until_cleared is set per case below)
  def.confirm_min_people = 0;
  def.confirm_min_frames = 0;
  auto est = [](double x, int track, cp::EstimateKind kind) {
    cp::Estimate e;
    e.mean = {x, 0.0};
    e.cov = 0.01 * Eigen::Matrix2d::Identity();
    e.kind = kind;
    e.source_track = track;
    return e;
  };
  auto alive_at = [&](bool rule, double t, bool retain = false) {
    cp::PredictorDef d = def;
    d.single_support_window_retention = rule;
    d.retain_until_cleared = retain;
    cp::Fusion f;
    // t = 0: a front obstacle of person 1 at x = 0, a side obstacle of person 1 at x = 5, and a front
    // obstacle of persons 2 and 3 at x = 10 (0.1 m apart, one gate).
    std::vector<cp::Estimate> z = {est(0.0, 1, cp::EstimateKind::Front), est(5.0, 1, cp::EstimateKind::Side),
                                   est(10.0, 2, cp::EstimateKind::Front),
                                   est(10.1, 3, cp::EstimateKind::Front)};
    f.correct(z, 0.0, d);
    f.decay(t, d);
    std::vector<double> xs;
    for (const auto& p : f.predictions()) xs.push_back(std::round(p.mean.x()));
    return xs;
  };
  // 0.9 s after the last support: everything lives (0.9 <= window_s).
  EXPECT_EQ(alive_at(true, 0.9), (std::vector<double>{0.0, 5.0, 10.0}));
  // 1.1 s: the single person's front obstacle is gone (1.1 > window_s); the side one and the two-person one
  // keep retention_s = 3 s.
  EXPECT_EQ(alive_at(true, 1.1), (std::vector<double>{5.0, 10.0}));
  EXPECT_EQ(alive_at(false, 1.1), (std::vector<double>{0.0, 5.0, 10.0}));
  // 3.1 s: retention_s is over for all; with retain_until_cleared (v2's default) the side obstacle and the
  // two-person one stay however old they are, and one person's front obstacle still goes after a window.
  EXPECT_TRUE(alive_at(true, 3.1).empty());
  EXPECT_EQ(alive_at(true, 3.1, true), (std::vector<double>{5.0, 10.0}));
  EXPECT_EQ(alive_at(true, 1e5, true), (std::vector<double>{5.0, 10.0}));
  EXPECT_EQ(alive_at(true, 1.1, true), (std::vector<double>{5.0, 10.0}));
  EXPECT_TRUE(cp::PredictorDef{}.retain_until_cleared);
  EXPECT_FALSE(cp::PredictorDef::paper().retain_until_cleared);
  EXPECT_TRUE(cp::PredictorDef{}.single_support_window_retention);  // v2 default
  EXPECT_FALSE(cp::PredictorDef::paper().single_support_window_retention);
}

TEST(V2SideEstimates, TurnedAwayKeepsTheMirrorOfTheTurnCentre) {
  // Person at the origin heading +x, left turn of 0.5 rad over a 0.5 m window path: radius = 0.5 / (0.5 +
  // 1e-3) = 0.998 m (<= max_reaction_range_m 1 m). Centre of curvature (turned toward, left) (0, 0.998), its
  // mirror (turned away from, right) (0, -0.998).
  cp::ReactionInput in;
  in.track_id = 4;
  in.position = {0.0, 0.0};
  in.prev_position = {-0.1, 0.0};
  in.velocity = {1.0, 0.0};
  in.prev_velocity = {1.0, 0.0};
  in.direction = {1.0, 0.0};
  in.avg_speed = 1.0;
  in.net_turn = 0.5;
  in.turn = 0.5;
  in.path_length = 0.5;
  auto side_ys = [&](cp::SideEstimates which) {
    cp::PredictorDef d;
    d.enable_front = false;
    d.side_estimates = which;
    std::vector<cp::Estimate> out;
    cp::noisy_estimates(in, d, out);
    std::vector<double> ys;
    for (const auto& e : out) {
      EXPECT_NEAR(e.mean.x(), 0.0, 1e-12);
      ys.push_back(e.mean.y());
    }
    return ys;
  };
  const double r = 0.5 / (0.5 + 1e-3);
  const auto both = side_ys(cp::SideEstimates::Both);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_NEAR(both[0], r, 1e-12);
  EXPECT_NEAR(both[1], -r, 1e-12);
  const auto away = side_ys(cp::SideEstimates::TurnedAway);
  ASSERT_EQ(away.size(), 1u);
  EXPECT_NEAR(away[0], -r, 1e-12);
  const auto centre = side_ys(cp::SideEstimates::TurnCentre);
  ASSERT_EQ(centre.size(), 1u);
  EXPECT_NEAR(centre[0], r, 1e-12);
  EXPECT_EQ(cp::PredictorDef{}.side_estimates, cp::SideEstimates::Both);
}

// A 270-deg LiDAR (ray 0 at -135 deg, 1 deg per ray) on a robot facing 2.5 rad. The point 200 deg past ray 0
// lies at world bearing 2.5 - 135 deg + 200 deg = 3.63 rad, which atan2 gives as -2.65 rad: unwrapped, its
// ray index came out negative and the point was "not seen", so clearing and the explain-away rules missed
// it.
TEST(VisibleSpace, PartialScanFindsItsRaysWhateverTheYaw) {
  const double deg = std::numbers::pi / 180.0, yaw = 2.5;
  cp::Scan scan;
  scan.angle_min = -135 * deg;
  scan.angle_increment = deg;
  scan.range_max = 3.0;
  scan.ranges.assign(270, 3.0f);
  const std::vector<cp::Track> none;
  cp::VisibleSpace v;
  const auto at = [&](double world_bearing) {
    return Vector2d(1.5 * std::cos(world_bearing), 1.5 * std::sin(world_bearing));
  };
  const Vector2d p = at(yaw + scan.angle_min + 200 * deg);
  v.build(scan, cp::Pose2{0, 0, yaw}, none);
  EXPECT_TRUE(v.lidar_sees(p, 0.0, 0.1));
  scan.ranges[200] = 1.0f;  // p's ray ends before it
  EXPECT_FALSE(v.lidar_sees(p, 0.0, 0.1));
  // Behind the robot, in the 90-deg gap, no ray looks: not seen (and not hidden by anyone).
  const Vector2d behind = at(yaw + std::numbers::pi);
  EXPECT_FALSE(v.lidar_sees(behind, 0.0, 0.1));
  EXPECT_FALSE(v.hidden_by(behind, Vector2d(0.0, 0.0), 10.0, 0.1));
  // A clockwise scan (ray 0 at +135 deg, -1 deg per ray): ray 60 looks at +75 deg, world 2.5 + 75 deg.
  scan.angle_min = 135 * deg;
  scan.angle_increment = -deg;
  scan.ranges.assign(270, 3.0f);
  const Vector2d q = at(yaw + 75 * deg);
  v.build(scan, cp::Pose2{0, 0, yaw}, none);
  EXPECT_TRUE(v.lidar_sees(q, 0.0, 0.1));
  scan.ranges[60] = 1.0f;
  EXPECT_FALSE(v.lidar_sees(q, 0.0, 0.1));
}
