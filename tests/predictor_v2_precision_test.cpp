// Predictor v2 precision rules (issue 11), hand-computed cases: corroboration (an obstacle is output only
// once two people, or one person over several frames, support it).
#include <crowdsight/predictor/kalman_fusion.hpp>
#include <crowdsight/predictor/predictor.hpp>

#include <gtest/gtest.h>

#include <vector>

namespace cp = crowdsight::predictor;
using Eigen::Vector2d;

namespace {

cp::Estimate est(double x, double y, int track, double now) {
  cp::Estimate e;
  e.mean = {x, y};
  e.cov = 0.01 * Eigen::Matrix2d::Identity();
  e.timestamp = now;
  e.created = now;
  e.kind = cp::EstimateKind::Side;
  e.source_track = track;
  return e;
}

cp::PredictorDef corroborating(int people, int frames) {
  cp::PredictorDef d;
  d.confirm_min_people = people;
  d.confirm_min_frames = frames;
  return d;
}

}  // namespace

TEST(V2Corroboration, RuleOnPeopleOrFrames) {
  cp::Prediction p;
  p.supporting_tracks = {4};
  p.support_frames = 2;
  EXPECT_TRUE(cp::corroborated(p, corroborating(0, 0)));   // off: everything confirmed (the paper)
  EXPECT_FALSE(cp::corroborated(p, corroborating(2, 3)));  // 1 person < 2, 2 frames < 3
  EXPECT_TRUE(cp::corroborated(p, corroborating(2, 2)));   // 2 frames >= 2
  EXPECT_FALSE(cp::corroborated(p, corroborating(2, 0)));  // frames condition off
  p.supporting_tracks = {4, 7};
  EXPECT_TRUE(cp::corroborated(p, corroborating(2, 3)));   // 2 people
  EXPECT_FALSE(cp::corroborated(p, corroborating(0, 3)));  // people condition off, 2 frames < 3
  p.supporting_tracks = {4};
  cp::PredictorDef no_fusion = corroborating(2, 3);
  no_fusion.enable_fusion = false;  // every estimate is its own prediction: nothing to corroborate it
  EXPECT_TRUE(cp::corroborated(p, no_fusion));
}

TEST(V2Corroboration, FusionCountsDistinctFramesAndPeopleAndStaysConfirmed) {
  const cp::PredictorDef def = corroborating(2, 3);
  cp::Fusion f;
  // Frame t = 0: person 1 gives two estimates 0.1 m apart: one obstacle, one frame, one person.
  std::vector<cp::Estimate> z = {est(1.0, 0.0, 1, 0.0), est(1.1, 0.0, 1, 0.0)};
  f.correct(z, 0.0, def);
  ASSERT_EQ(f.predictions().size(), 1u);
  EXPECT_EQ(f.predictions()[0].fused_count, 2);
  EXPECT_EQ(f.predictions()[0].support_frames, 1);
  EXPECT_FALSE(f.predictions()[0].confirmed);
  // t = 0.1: person 1 again (within the 1 m gate): 2 frames, still one person -> not confirmed.
  z = {est(1.0, 0.1, 1, 0.1)};
  f.correct(z, 0.1, def);
  EXPECT_EQ(f.predictions()[0].support_frames, 2);
  EXPECT_FALSE(f.predictions()[0].confirmed);
  // t = 0.2: third frame -> confirmed by one person's consistent reaction.
  z = {est(1.0, 0.0, 1, 0.2)};
  f.correct(z, 0.2, def);
  EXPECT_EQ(f.predictions()[0].support_frames, 3);
  EXPECT_TRUE(f.predictions()[0].confirmed);

  // A second obstacle 5 m away, person 2 at t = 0.2, then person 3 at t = 0.3: two people -> confirmed.
  z = {est(6.0, 0.0, 2, 0.2)};
  f.correct(z, 0.2, def);
  ASSERT_EQ(f.predictions().size(), 2u);
  EXPECT_FALSE(f.predictions()[1].confirmed);
  z = {est(6.2, 0.0, 3, 0.3)};
  f.correct(z, 0.3, def);
  EXPECT_EQ(f.predictions()[1].supporting_tracks, (std::vector<int>{2, 3}));
  EXPECT_EQ(f.predictions()[1].support_frames, 2);
  EXPECT_TRUE(f.predictions()[1].confirmed);
}

TEST(V2Corroboration, SupportFramesAreCountedOneReferenceStepApart) {
  // One person's estimates of one obstacle at 20 Hz, t = 0, 0.05, ..., 0.2. With the 0.1 s reference step a
  // frame counts when it is >= 0.1 s after the last counted one (t = 0, 0.1, 0.2): 1 1 2 2 3, the count a
  // 10 Hz tracker gives over the same 0.2 s; with step 0 every distinct frame counts: 1 2 3 4 5.
  for (const double step : {0.1, 0.0}) {
    SCOPED_TRACE(step);
    cp::PredictorDef def = corroborating(2, 3);
    def.reference_step_s = step;
    cp::Fusion f;
    std::vector<int> frames;
    for (int k = 0; k <= 4; ++k) {
      const double now = 0.05 * k;
      std::vector<cp::Estimate> z = {est(1.0, 0.0, 1, now)};
      f.correct(z, now, def);
      ASSERT_EQ(f.predictions().size(), 1u);
      frames.push_back(f.predictions()[0].support_frames);
    }
    EXPECT_EQ(frames, step > 0 ? (std::vector<int>{1, 1, 2, 2, 3}) : (std::vector<int>{1, 2, 3, 4, 5}));
    EXPECT_TRUE(f.predictions()[0].confirmed);  // 3 frames either way by t = 0.2 (step 0: at t = 0.1)
  }
}

TEST(V2Corroboration, PredictorOutputsOnlyConfirmedObstacles) {
  // One person circling at 1 m/s on a 0.5 m radius (0.2 rad per 0.1 s step: both trigger thresholds,
  // 0.05 and 0.15 rad/step, are exceeded every frame), clearing off so every estimate is kept. The side
  // estimate at the circle's centre gets support every frame from this one person.
  auto run = [](const cp::PredictorDef& def, std::vector<std::size_t>& out_sizes, std::vector<bool>& all_ok) {
    cp::Predictor pred(def);
    cp::Scan scan;
    scan.angle_increment = 2.0 * 3.14159265358979323846 / 360;
    scan.range_max = 3.0;
    scan.ranges.assign(360, 0.3f);  // everything beyond 0.3 m is behind a return: nothing is seen
    const double w = 2.0;           // rad/s
    for (int k = 0; k <= 15; ++k) {
      const double t = 0.1 * k;
      const double a = w * t;
      const cp::Track tr{5, {2.0 + 0.5 * std::sin(a), 0.5 - 0.5 * std::cos(a)}, {std::cos(a), std::sin(a)}};
      const auto& preds = pred.update(t, cp::Pose2{0, 0, 0}, std::span<const cp::Track>(&tr, 1), scan);
      out_sizes.push_back(preds.size());
      bool ok = true;
      for (const auto& p : preds) ok = ok && p.confirmed;
      all_ok.push_back(ok);
    }
  };
  cp::PredictorDef off;
  off.enable_clearing = false;
  off.persistent_clearing = false;
  off.ignore_recovery = false;
  off.confirm_min_people = 0;  // output at birth
  off.confirm_min_frames = 0;
  std::vector<std::size_t> n_off, n_on;
  std::vector<bool> ok_off, ok_on;
  run(off, n_off, ok_off);
  cp::PredictorDef on = off;
  on.confirm_min_people = 2;
  on.confirm_min_frames = 3;
  run(on, n_on, ok_on);
  ASSERT_EQ(n_off.size(), n_on.size());
  // The first frame with any prediction: without corroboration it is output at once; with it, two frames
  // later (the third frame of support from the one person).
  std::size_t first_off = n_off.size(), first_on = n_on.size();
  for (std::size_t i = 0; i < n_off.size(); ++i)
    if (n_off[i] > 0 && first_off == n_off.size()) first_off = i;
  for (std::size_t i = 0; i < n_on.size(); ++i)
    if (n_on[i] > 0 && first_on == n_on.size()) first_on = i;
  ASSERT_LT(first_off, n_off.size());
  EXPECT_EQ(first_on, first_off + 2);
  for (std::size_t i = 0; i < n_on.size(); ++i) {
    EXPECT_LE(n_on[i], n_off[i]);
    EXPECT_TRUE(ok_on[i]);
  }
}

TEST(V2Corroboration, PaperPresetOutputsAtBirthV2Corroborates) {
  EXPECT_EQ(cp::PredictorDef::paper().confirm_min_people, 0);
  EXPECT_EQ(cp::PredictorDef::paper().confirm_min_frames, 0);
  EXPECT_FALSE(cp::PredictorDef::paper().explain_robot_cause);
  const cp::PredictorDef v2;  // chosen by the benchmark (predictor/README.md, v2 choices table)
  EXPECT_EQ(v2.confirm_min_people, 2);
  EXPECT_EQ(v2.confirm_min_frames, 2);
  EXPECT_FALSE(v2.explain_robot_cause);
}

TEST(V2RobotCause, RobotAheadOnTheSideTurnedAwayFromSilencesTheSwerve) {
  // Person 3 starts at (-1.5, 0) heading +x and turns left at 0.2 rad per 0.1 s step (radius 0.5 m, 1 m/s),
  // 0.8 s, so the window's start stays the first sample. The paper preset's pipeline, every other v2 rule
  // off; raw estimates (before clearing) are counted. Robot at (0, -0.3): from the window's start it is
  // rel = (1.5, -0.3), |rel| = 1.53 <= cause_range_m 2, ahead (1.5 > 0), on the right (h x rel = -0.3 < 0)
  // of a left turn: the swerve is explained by the robot every frame.
  auto raw_count = [](bool robot_cause, double robot_y) {
    cp::PredictorDef d = cp::PredictorDef::paper();
    d.explain_robot_cause = robot_cause;
    cp::Predictor pred(d);
    cp::Scan scan;
    scan.angle_increment = 2.0 * 3.14159265358979323846 / 360;
    scan.range_max = 3.0;
    scan.ranges.assign(360, 3.0f);
    std::size_t raw = 0;
    for (int k = 0; k <= 8; ++k) {
      const double t = 0.1 * k, a = 2.0 * t;
      const cp::Track tr{3, {-1.5 + 0.5 * std::sin(a), 0.5 - 0.5 * std::cos(a)}, {std::cos(a), std::sin(a)}};
      pred.update(t, cp::Pose2{0, robot_y, 0}, std::span<const cp::Track>(&tr, 1), scan);
      raw += pred.diagnostics().raw.size();
    }
    return raw;
  };
  const std::size_t off = raw_count(false, -0.3);
  ASSERT_GT(off, 0u);
  EXPECT_EQ(raw_count(true, -0.3), 0u);   // explained by the robot
  EXPECT_EQ(raw_count(true, -5.0), off);  // robot 5 m away: |rel| > 2, nothing explained
}
