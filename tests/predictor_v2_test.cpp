// Predictor v2 rules (issue 11), each with hand-computed cases: visible space (explain-away), visible causes
// of a swerve, recovery turns, the window's side radius, speed-relative reaction range, patch orientation,
// persistence against the current scan and the costmap footprint.
#include <crowdsight/predictor/costmap.hpp>
#include <crowdsight/predictor/noisy_estimates.hpp>
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/predictor/track_window.hpp>
#include <crowdsight/predictor/visible_space.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>
#include <vector>

namespace cp = crowdsight::predictor;
using Eigen::Vector2d;

namespace {

cp::Scan ring(float range) {
  cp::Scan s;
  s.angle_increment = 2.0 * std::numbers::pi / 360;
  s.range_max = 3.0;
  s.ranges.assign(360, range);
  return s;
}

}  // namespace

TEST(V2Preset, PaperTurnsEveryV2RuleOff) {
  const cp::PredictorDef p = cp::PredictorDef::paper();
  EXPECT_FALSE(p.explain_visible);
  EXPECT_FALSE(p.side_over_window);
  EXPECT_FALSE(p.explain_visible_cause);
  EXPECT_FALSE(p.ignore_recovery);
  EXPECT_FALSE(p.persistent_clearing);
  EXPECT_EQ(p.reaction_time_s, 0.0);
  EXPECT_EQ(p.shape_orientation, cp::ShapeOrientation::Paper);
  EXPECT_EQ(p.max_reaction_range_m, 1.0);
  EXPECT_EQ(p.sector_count, 72);
  const cp::PredictorDef v2;  // the defaults chosen by the benchmark (predictor/README.md)
  EXPECT_TRUE(v2.persistent_clearing);
  EXPECT_TRUE(v2.side_over_window);
  EXPECT_TRUE(v2.ignore_recovery);
}

TEST(V2Cause, AheadOnTheSideTurnedAwayFromOrOnThePath) {
  const Vector2d pos(0, 0), h(2, 0);  // heading +x (length irrelevant), turning left (+0.3 rad)
  EXPECT_TRUE(cp::explains_swerve(pos, h, 0.3, {1.0, -0.5}, 2.0, 0.4));    // ahead-right: turned away from it
  EXPECT_FALSE(cp::explains_swerve(pos, h, 0.3, {1.0, 0.6}, 2.0, 0.4));    // ahead-left: turned towards it
  EXPECT_TRUE(cp::explains_swerve(pos, h, 0.3, {1.0, 0.3}, 2.0, 0.4));     // on the path (|0.3| <= 0.4)
  EXPECT_FALSE(cp::explains_swerve(pos, h, 0.3, {-1.0, -0.2}, 2.0, 0.4));  // behind
  EXPECT_FALSE(cp::explains_swerve(pos, h, 0.3, {2.5, -0.1}, 2.0, 0.4));   // |rel| 2.50 > 2
  EXPECT_TRUE(cp::explains_swerve(pos, h, -0.3, {1.0, 0.6}, 2.0, 0.4));    // right turn, cause on the left
  EXPECT_FALSE(cp::explains_swerve(pos, Vector2d::Zero(), 0.3, {1.0, 0.0}, 2.0, 0.4));  // no heading
}

TEST(V2Visible, RayTestAndPeopleFootprint) {
  cp::Scan scan = ring(3.0f);  // 3.0 = range_max: nothing hit
  for (int i = 80; i <= 100; ++i) scan.ranges[static_cast<std::size_t>(i)] = 1.0f;  // a wall 1 m ahead-left
  const std::vector<cp::Track> tracks = {{7, {2.0, 2.0}, {1.0, 0.0}}};
  cp::VisibleSpace vis;
  vis.build(scan, cp::Pose2{0, 0, 0}, tracks);
  // Behind the wall: bearing 90 deg, d = 2; rays 88..92 (asin(0.1/2) = 2.9 deg) all end at 1 < 2 - 0.1.
  EXPECT_FALSE(vis.lidar_sees({0.0, 2.0}, 0.1, 0.1));
  // Free space: bearing 0, ray 0 reaches 3 >= 1.9.
  EXPECT_TRUE(vis.lidar_sees({2.0, 0.0}, 0.1, 0.1));
  // On the visible return: d = 1.05, ray ends at 1.0 >= 0.95.
  EXPECT_TRUE(vis.lidar_sees({0.0, 1.05}, 0.1, 0.1));
  // Beyond range: nothing is seen.
  EXPECT_FALSE(vis.lidar_sees({0.0, 3.5}, 0.1, 0.1));
  // A 1 m footprint at d = 2 spans +-30 deg: ray 60 (3 m) passes beside the wall.
  EXPECT_TRUE(vis.lidar_sees({0.0, 2.0}, 1.0, 0.1));
  // Yaw: the robot turned +90 deg, so world bearing 90 is robot bearing 0 (free).
  cp::VisibleSpace turned;
  turned.build(scan, cp::Pose2{0, 0, std::numbers::pi / 2}, tracks);
  EXPECT_TRUE(turned.lidar_sees({0.0, 2.0}, 0.1, 0.1));
  // People: within 0.5 m of (2, 2).
  EXPECT_EQ(vis.person_near({2.3, 2.3}, 0.5), 0);   // 0.42 m
  EXPECT_EQ(vis.person_near({2.4, 2.4}, 0.5), -1);  // 0.57 m
}

TEST(V2Visible, DegenerateScansDoNotOverflowTheRayIndex) {
  // Found by fuzz_predictor_update: a tiny increment made half/inc overflow a long (UBSan abort).
  cp::Scan scan = ring(3.0f);
  scan.angle_increment = 1e-300;
  cp::VisibleSpace vis;
  vis.build(scan, cp::Pose2{0, 0, 0}, {});
  // No ray index can be formed: conservatively "not seen" (nothing is explained away by it).
  EXPECT_FALSE(vis.lidar_sees({1.0, 0.5}, 0.2, 0.1));
  EXPECT_TRUE(vis.lidar_sees({1.0, 0.0}, 0.2, 0.1));  // exactly along ray 0, which is free
  scan = ring(1.0f);
  vis.build(scan, cp::Pose2{0, 0, 1e300}, {});  // a yaw no bearing arithmetic survives
  EXPECT_FALSE(vis.lidar_sees({2.0, 0.0}, 0.2, 0.1));
}

TEST(V2Recovery, TurningBackBelowThePeakDeviation) {
  cp::TrackWindow w;
  for (int i = 0; i < 4; ++i) {
    const double a = std::vector<double>{0.0, 0.2, 0.4, 0.3}[static_cast<std::size_t>(i)];
    w.push(0.1 * i, {0.1 * i, 0.0}, {std::cos(a), std::sin(a)}, 0.5);
  }
  // Deviation from +x: peak 0.4, now 0.3.
  EXPECT_TRUE(cp::is_recovery(w, {1.0, 0.0}, 0.05));   // 0.3 < 0.4 - 0.05
  EXPECT_FALSE(cp::is_recovery(w, {1.0, 0.0}, 0.15));  // 0.3 >= 0.25
  cp::TrackWindow away;                                // still turning away: now is the peak
  for (int i = 0; i < 3; ++i) away.push(0.1 * i, {0, 0}, {std::cos(0.2 * i), std::sin(0.2 * i)}, 0.5);
  EXPECT_FALSE(cp::is_recovery(away, {1.0, 0.0}, 0.0));
  // The reference is forgotten when the history restarts after a gap.
  away.set_reference({1.0, 0.0});
  EXPECT_TRUE(away.has_reference());
  away.push(5.0, {0, 0}, {1, 0}, 0.5);
  EXPECT_FALSE(away.has_reference());
}

TEST(V2Recovery, PeakIsReadAtTheReferenceStep) {
  // 20 Hz, deviations from the reference (1, 0): 0.1, 0.45 (one report's spike), 0.2, 0.25, 0.3. Read at the
  // 0.1 s step (t = 0, 0.1, 0.2) the peak is 0.3 = the current deviation: still turning away. Read per report
  // (step 0) the spike is the peak and 0.3 < 0.45 - 0.1: a turn back.
  for (const double step : {0.1, 0.0}) {
    cp::TrackWindow w;
    const double dev[] = {0.1, 0.45, 0.2, 0.25, 0.3};
    for (int i = 0; i < 5; ++i) w.push(0.05 * i, {0, 0}, {std::cos(dev[i]), std::sin(dev[i])}, 0.5, step);
    EXPECT_EQ(cp::is_recovery(w, {1.0, 0.0}, 0.1), step == 0.0) << step;
  }
}

TEST(V2Side, WindowRadiusPutsTheSideEstimateAtTheCentreOfTheArc) {
  // A walker on the unit circle at 1 m/s, 10 Hz, 1 s window: 10 chords of 2 sin(0.05) = 0.999583 m, net turn
  // 1.0 rad, radius = 0.999583 / 1.001 = 0.998585; at (1, 0) heading +y the centre is 0.998585 m to the left.
  cp::ReactionInput in;
  in.position = {1.0, 0.0};
  in.prev_position = {std::cos(-0.1), std::sin(-0.1)};
  in.velocity = {0.0, 1.0};
  in.prev_velocity = {std::sin(0.1), std::cos(0.1)};
  in.direction = in.velocity;
  in.path_length = 10 * 2 * std::sin(0.05);
  in.net_turn = 1.0;
  in.turn = 1.0;
  in.step_turn = 0.1;
  in.avg_speed = 1.0;
  cp::PredictorDef def;
  def.enable_front = false;
  def.max_reaction_range_m = 0.0;  // off
  std::vector<cp::Estimate> out;
  cp::noisy_estimates(in, def, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[0].mean.x(), 0.001415, 1e-6);
  EXPECT_NEAR(out[0].mean.y(), 0.0, 1e-12);
  EXPECT_NEAR(out[1].mean.x(), 1.998585, 1e-6);
  // The paper's one-step radius: d_S = 0.0999583, turn 0.1 -> 0.998585 as well on a circle, but at
  // 1.0 m reaction range (v2 uses 0.998585 <= 1.0 too): both agree on a perfect circle.
  def.side_over_window = false;
  def.max_reaction_range_m = 0.5;  // 0.9986 > 0.5: dropped
  out.clear();
  cp::noisy_estimates(in, def, out);
  EXPECT_TRUE(out.empty());
}

TEST(V2Range, RelativeToSpeed) {
  cp::ReactionInput in;
  in.avg_speed = 1.2;
  cp::PredictorDef def;
  def.reaction_time_s = 2.0;
  EXPECT_DOUBLE_EQ(cp::reaction_range(in, def), 2.4);
  def.reaction_time_s = 0.0;
  def.max_reaction_range_m = 1.0;
  EXPECT_DOUBLE_EQ(cp::reaction_range(in, def), 1.0);
  def.max_reaction_range_m = 0.0;
  EXPECT_EQ(cp::reaction_range(in, def), std::numeric_limits<double>::infinity());
}

TEST(V2Shape, MotionOrientationSideAlongFrontAcross) {
  // avg_speed 1 -> t = 0.3, C = [[0.3, 0.15], [0.15, 0.3]]: eigenvalues 0.45 (along +45 deg) and 0.15.
  cp::ReactionInput in;
  in.position = {0, 0};
  in.prev_position = {-0.1, 0.0};
  in.velocity = {1.0, 0.0};
  in.prev_velocity = {1.0, -0.3};
  in.direction = in.velocity;
  in.path_length = 1.0;
  in.net_turn = 0.5;
  in.turn = 0.5;
  in.step_turn = 0.29;
  in.avg_speed = 1.0;
  cp::PredictorDef def;
  def.max_reaction_range_m = 0.0;
  std::vector<cp::Estimate> out;
  cp::noisy_estimates(in, def, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].kind, cp::EstimateKind::Front);  // across the heading: major axis along y
  EXPECT_NEAR(out[0].cov(0, 0), 0.15, 1e-12);
  EXPECT_NEAR(out[0].cov(1, 1), 0.45, 1e-12);
  EXPECT_NEAR(out[0].cov(0, 1), 0.0, 1e-12);
  EXPECT_EQ(out[1].kind, cp::EstimateKind::Side);  // along the heading: major axis along x
  EXPECT_NEAR(out[1].cov(0, 0), 0.45, 1e-12);
  EXPECT_NEAR(out[1].cov(1, 1), 0.15, 1e-12);
}

TEST(V2Costmap, FootprintDiscAtFullCostThenTheUncertaintysFallOff) {
  cp::Prediction p;
  p.mean = {0.0, 0.0};
  p.cov = 0.0025 * Eigen::Matrix2d::Identity();  // sigma 5 cm
  p.cost = 1.0;
  cp::CostmapDef def;  // 0.05 m cells, origin -5: cell c has centre -4.975 + 0.05 c
  ASSERT_EQ(def.footprint_radius_m, 0.2);
  def.error_sigma_m = 0.0;         // the filter covariance alone (the error sigma: the next test)
  def.support_confidence = false;  // full cost (the confidence law: predictor_cost_test)
  const std::vector<cp::Prediction> ps{p};
  const cp::Costmap m = cp::rasterize(ps, def);
  EXPECT_EQ(m.at(102, 100), cp::kCostLethal);  // (0.125, 0.025): inside the 0.2 m disc, value 1
  EXPECT_EQ(m.at(105, 100), 79);  // (0.275, 0.025): 0.07614 beyond the disc, exp(-0.5 * 2.3186) = 0.3137
  EXPECT_EQ(m.at(106, 100), 11);  // (0.325, 0.025): m^2 = 6.346, exp(-3.173) = 0.0419
  def.footprint_radius_m = 0.0;   // the pre-v2 point Gaussian
  const cp::Costmap point = cp::rasterize(ps, def);
  EXPECT_EQ(point.at(102, 100), 10);  // m^2 = 6.5, exp(-3.25) = 0.0388
  EXPECT_EQ(point.at(105, 100), 0);   // m^2 = 30.5 > 9: beyond the cutoff
}

TEST(V2Costmap, ErrorSigmaWidensTheFallOffBeyondTheDisc) {
  cp::Prediction p;
  p.mean = {0.0, 0.0};
  p.cov = 0.0025 * Eigen::Matrix2d::Identity();  // sigma 5 cm
  p.cost = 1.0;
  cp::CostmapDef def;  // the defaults: 0.2 m disc, error sigma 0.1 m -> S = (0.0025 + 0.01) I = 0.0125 I
  ASSERT_EQ(def.error_sigma_m, 0.1);
  def.support_confidence = false;  // full cost (the confidence law: predictor_cost_test)
  const cp::Costmap m = cp::rasterize(std::vector<cp::Prediction>{p}, def);
  EXPECT_EQ(m.at(102, 100), cp::kCostLethal);  // (0.125, 0.025): inside the disc
  EXPECT_EQ(m.at(105, 100), 200);  // 0.07613 beyond the disc: m^2 = 0.4637, exp(-0.2319) = 0.7931 -> 200
  EXPECT_EQ(m.at(106, 100), 134);  // 0.12596 beyond: m^2 = 1.2693, exp(-0.6346) = 0.5301 -> 134
  EXPECT_EQ(m.at(108, 100), 33);   // (0.425, 0.025), 0.22573 beyond: m^2 = 4.0765, exp(-2.0382) = 0.1303
  def.error_sigma_m = -1.0;        // negative or non-finite: no added error, as error_sigma_m = 0
  EXPECT_EQ(cp::rasterize(std::vector<cp::Prediction>{p}, def).at(105, 100), 79);
}

namespace {

/// Runs the README example's walker (person 3 swerves left behind a wall 0.8 m to the robot's left) and
/// returns the predictions after frame 29, then after one more frame whose scan sees everything free.
struct WalkerRun {
  std::size_t before = 0, after = 0, raw = 0;
};

WalkerRun walker(const cp::PredictorDef& def, std::vector<cp::Track> extra = {}) {
  cp::Predictor predictor(def);
  cp::Scan scan = ring(3.0f);
  for (int i = 30; i < 150; ++i) scan.ranges[static_cast<std::size_t>(i)] = 0.8f;
  WalkerRun r;
  std::vector<cp::Track> tracks;
  for (int frame = 0; frame < 30; ++frame) {
    const double t = 0.1 * frame;
    const double heading = frame < 10 ? 0.0 : 0.2 * (frame - 10);
    tracks = {{3, {-2.0 + 0.1 * frame, 1.0}, {std::cos(heading), std::sin(heading)}}};
    for (cp::Track x : extra) {
      x.position += 0.1 * frame * x.velocity;
      tracks.push_back(x);
    }
    predictor.update(t, cp::Pose2{0.0, 0.0, 0.0}, tracks, scan);
    r.raw += predictor.diagnostics().raw.size();
  }
  r.before = predictor.predictions().size();
  predictor.update(3.0, cp::Pose2{0.0, 0.0, 0.0}, tracks, ring(3.0f));  // the wall is gone: all free
  r.after = predictor.predictions().size();
  return r;
}

}  // namespace

TEST(V2Pipeline, PersistentClearingDropsWhatTheScanNowSeesFree) {
  cp::PredictorDef paper = cp::PredictorDef::paper();
  const WalkerRun a = walker(paper);
  ASSERT_GT(a.before, 0u);
  EXPECT_EQ(a.after, a.before);  // the paper keeps them until retention expires
  cp::PredictorDef v2 = paper;
  v2.persistent_clearing = true;
  const WalkerRun b = walker(v2);
  ASSERT_GT(b.before, 0u);
  EXPECT_EQ(b.after, 0u);  // every prediction lies within 3 m, in space the new scan sees free
}

TEST(V2Pipeline, SwerveExplainedByAVisiblePersonYieldsNothing) {
  // Person 3 walks +x and turns left; person 9 stays 0.8 m ahead and 0.3 m to the right of them
  // (same velocity), so the swerve has a visible cause.
  cp::PredictorDef base = cp::PredictorDef::paper();
  base.explain_visible_cause = false;
  const std::vector<cp::Track> ahead = {{9, {-1.2, 0.7}, {1.0, 0.0}}};
  const WalkerRun without = walker(base, ahead);
  ASSERT_GT(without.raw, 0u);
  base.explain_visible_cause = true;
  const WalkerRun with = walker(base, ahead);
  EXPECT_LT(with.raw, without.raw);
}

TEST(V2Rate, TwentyHertzTrackerTriggersAtTheReferenceStep) {
  // A person circling at 1 m/s on a 0.5 m radius turns 0.2 rad per 0.1 s. Per report at 20 Hz that is
  // 0.1 rad per report: above the 0.05 mean but below the 0.15 max threshold, so the paper's per-report
  // reading never fires. Read at the 0.1 s step, 20 Hz fires exactly when 10 Hz does: from t = 0.2 s (two
  // steps in the window) on.
  const auto fired_from = [](int rate_hz, double step) {
    cp::PredictorDef def;
    def.reference_step_s = step;
    cp::Predictor pred(def);
    cp::Scan scan;
    scan.angle_increment = 2.0 * std::numbers::pi / 360;
    scan.range_max = 3.0;
    scan.ranges.assign(360, std::numeric_limits<float>::infinity());
    double first = -1.0;
    int frames = 0, fired = 0;
    for (int k = 0; k <= rate_hz; ++k) {  // 1 s
      const double t = static_cast<double>(k) / rate_hz, a = 2.0 * t;
      const cp::Track tr{5, {2.0 + 0.5 * std::sin(a), 0.5 - 0.5 * std::cos(a)}, {std::cos(a), std::sin(a)}};
      pred.update(t, cp::Pose2{0, 0, 0}, std::span<const cp::Track>(&tr, 1), scan);
      const bool f = pred.diagnostics().triggered_tracks == 1;
      if (f && first < 0) first = t;
      if (first >= 0) ++frames, fired += f;
    }
    return std::make_tuple(first, fired, frames);
  };
  const auto [t10, f10, n10] = fired_from(10, 0.1);
  const auto [t20, f20, n20] = fired_from(20, 0.1);
  EXPECT_NEAR(t10, 0.2, 1e-9);
  EXPECT_NEAR(t20, 0.2, 1e-9);
  EXPECT_EQ(f10, n10);  // every frame from then on
  EXPECT_EQ(f20, n20);
  EXPECT_LT(std::get<0>(fired_from(20, 0.0)), 0.0);  // per report: never
}
