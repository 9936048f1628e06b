// v2 (issue 11, persistence): a fused obstacle is output only while its last support is at most window_s
// old (PredictorDef::output_recent_support); it stays in candidates(), which the costmap draws, until the
// LiDAR sees its place free (retain_until_cleared; retention_s after that support without it).
#include <crowdsight/predictor/predictor.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace cp = crowdsight::predictor;

namespace {

/// No return within 3 m except a wall 0.8 m to the robot's left (rays 30-149 of 360): what lies behind it
/// is hidden, so persistent clearing never drops an obstacle there.
cp::Scan wall_scan() {
  cp::Scan s;
  s.angle_increment = 2.0 * std::numbers::pi / 360;
  s.range_max = 3.0;
  s.ranges.assign(360, 3.0f);
  for (int i = 30; i < 150; ++i) s.ranges[static_cast<std::size_t>(i)] = 0.8f;
  return s;
}

/// Person 3 walks +x from (-2, 1) at 1 m/s and turns left at 0.2 rad a frame from frame 10 (10 Hz), behind
/// the wall; from frame 30 on nobody is tracked, so nothing supports what the walk left.
std::vector<cp::Track> tracks_at(int frame) {
  if (frame >= 30) return {};
  const double heading = frame < 10 ? 0.0 : 0.2 * (frame - 10);
  Eigen::Vector2d pos(-2.0, 1.0);
  for (int k = 0; k <= frame; ++k) {
    const double h = k < 10 ? 0.0 : 0.2 * (k - 10);
    pos += 0.1 * Eigen::Vector2d(std::cos(h), std::sin(h));
  }
  return {{3, pos, {std::cos(heading), std::sin(heading)}}};
}

/// v2 for these tests. The walker circles with nothing to avoid, so every mark is their own motion, which v2
/// drops as they walk onto it (explain_supporter_overlap, predictor_v2_supporter_test): off here, where what
/// matters is what happens to marks once made.
cp::PredictorDef v2() {
  cp::PredictorDef d;
  d.explain_supporter_overlap = false;
  return d;
}

std::vector<std::uint64_t> ids(const std::vector<cp::Prediction>& ps) {
  std::vector<std::uint64_t> v;
  for (const auto& p : ps) v.push_back(p.id);
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

TEST(V2OutputRecentSupport, OutputIsTheConfirmedCandidatesSupportedWithinOneWindow) {
  const cp::PredictorDef def = v2();  // window_s 1 s, retention_s 3 s, confirm 2 / 2
  ASSERT_TRUE(def.output_recent_support);
  cp::Predictor predictor(def);
  const cp::Scan wall = wall_scan();
  double last_support = -1.0;  // the latest support of anything held
  int output_frames = 0, stale_frames = 0;
  for (int frame = 0; frame < 80; ++frame) {
    const double t = 0.1 * frame;
    const auto tracks = tracks_at(frame);
    const auto& out = predictor.update(t, cp::Pose2{0.0, 0.0, 0.0}, tracks, wall);
    // The rule, checked against every candidate: output = confirmed and last support <= window_s ago.
    std::vector<cp::Prediction> expected;
    long stale = 0;
    for (const auto& c : predictor.candidates()) {
      last_support = std::max(last_support, c.last_support);
      if (!c.confirmed) continue;
      if (t - c.last_support <= def.window_s)
        expected.push_back(c);
      else
        ++stale;
    }
    EXPECT_EQ(ids(out), ids(expected)) << "t = " << t;
    EXPECT_EQ(predictor.diagnostics().stages.stale, stale) << "t = " << t;
    output_frames += out.empty() ? 0 : 1;
    stale_frames += stale > 0 ? 1 : 0;
  }
  // The walk made confirmed obstacles, supported last at 2.9 s at the latest (the last tracked frame).
  EXPECT_GT(output_frames, 0);
  EXPECT_GT(stale_frames, 0);
  EXPECT_LE(last_support, 2.9 + 1e-9);
  // By hand: at 4.0 s (1.1 s after 2.9 s) nothing is output, while the costmap still holds them: behind the
  // wall nothing clears them, so they stay (retain_until_cleared) at 60 s; with retention_s (3 s) instead
  // they have expired at 6.0 s (3.1 s after their support).
  cp::Predictor p(def);
  for (int frame = 0; frame < 40; ++frame)
    p.update(0.1 * frame, cp::Pose2{0.0, 0.0, 0.0}, tracks_at(frame), wall);
  const auto& at_4 = p.update(4.0, cp::Pose2{0.0, 0.0, 0.0}, {}, wall);
  EXPECT_TRUE(at_4.empty());
  EXPECT_FALSE(p.candidates().empty());
  EXPECT_EQ(p.diagnostics().stages.stale,
            static_cast<long>(std::count_if(p.candidates().begin(), p.candidates().end(),
                                            [](const cp::Prediction& c) { return c.confirmed; })));
  const std::size_t held = p.candidates().size();
  p.update(60.0, cp::Pose2{0.0, 0.0, 0.0}, {}, wall);
  EXPECT_EQ(p.candidates().size(), held);
  EXPECT_TRUE(p.predictions().empty());
  cp::PredictorDef timed = def;
  timed.retain_until_cleared = false;
  cp::Predictor q(timed);
  for (int frame = 0; frame < 40; ++frame)
    q.update(0.1 * frame, cp::Pose2{0.0, 0.0, 0.0}, tracks_at(frame), wall);
  q.update(4.0, cp::Pose2{0.0, 0.0, 0.0}, {}, wall);
  EXPECT_EQ(q.candidates().size(), held);
  q.update(6.0, cp::Pose2{0.0, 0.0, 0.0}, {}, wall);
  EXPECT_TRUE(q.candidates().empty());
}

// retain_until_cleared: what the walk left behind the wall is held however old its support, and goes in
// the first frame whose scan sees its place free (persistent clearing; here: the wall is gone).
TEST(V2RetainUntilCleared, HeldWhileHiddenAndDroppedWhenTheLidarSeesItsPlaceFree) {
  const cp::PredictorDef def = v2();
  ASSERT_TRUE(def.retain_until_cleared);
  ASSERT_TRUE(def.persistent_clearing);
  cp::Predictor p(def);
  const cp::Scan wall = wall_scan();
  for (int frame = 0; frame < 40; ++frame)
    p.update(0.1 * frame, cp::Pose2{0.0, 0.0, 0.0}, tracks_at(frame), wall);
  ASSERT_FALSE(p.candidates().empty());
  const std::size_t held = p.candidates().size();
  for (double t : {10.0, 100.0, 1000.0}) {
    p.update(t, cp::Pose2{0.0, 0.0, 0.0}, {}, wall);
    EXPECT_EQ(p.candidates().size(), held) << "t = " << t;
    for (const auto& c : p.candidates()) EXPECT_NEAR(c.cost, def.cost_min, 1e-12) << "t = " << t;
  }
  // Every candidate lies within the LiDAR's 3 m (else no scan could clear it, and none would here).
  for (const auto& c : p.candidates()) ASSERT_LT(c.mean.norm(), 2.8);
  cp::Scan open = wall;
  open.ranges.assign(360, 3.0f);
  p.update(1000.1, cp::Pose2{0.0, 0.0, 0.0}, {}, open);
  EXPECT_TRUE(p.candidates().empty());
  EXPECT_GT(p.diagnostics().stages.persistent_cleared, 0);
}

TEST(V2OutputRecentSupport, OffOutputsEveryConfirmedCandidate) {
  cp::PredictorDef def = v2();
  def.output_recent_support = false;
  cp::Predictor predictor(def);
  const cp::Scan wall = wall_scan();
  for (int frame = 0; frame < 55; ++frame) {
    const double t = 0.1 * frame;
    const auto& out = predictor.update(t, cp::Pose2{0.0, 0.0, 0.0}, tracks_at(frame), wall);
    std::vector<cp::Prediction> confirmed;
    for (const auto& c : predictor.candidates())
      if (c.confirmed) confirmed.push_back(c);
    EXPECT_EQ(ids(out), ids(confirmed)) << "t = " << t;
    EXPECT_EQ(predictor.diagnostics().stages.stale, 0);
  }
  // 2.5 s after the walk's last support its obstacles are still output (retention_s 3 s).
  EXPECT_FALSE(predictor.predictions().empty());
}

TEST(V2OutputRecentSupport, PaperPresetAndDefaults) {
  EXPECT_TRUE(cp::PredictorDef{}.output_recent_support);
  EXPECT_FALSE(cp::PredictorDef::paper().output_recent_support);
  // Without corroboration the rule alone decides: candidates() holds more than predictions() once stale.
  cp::PredictorDef def = v2();
  def.confirm_min_people = 0;
  def.confirm_min_frames = 0;
  cp::Predictor predictor(def);
  const cp::Scan wall = wall_scan();
  for (int frame = 0; frame < 30; ++frame)
    predictor.update(0.1 * frame, cp::Pose2{0.0, 0.0, 0.0}, tracks_at(frame), wall);
  ASSERT_FALSE(predictor.predictions().empty());
  predictor.update(4.0, cp::Pose2{0.0, 0.0, 0.0}, {}, wall);
  EXPECT_TRUE(predictor.predictions().empty());
  EXPECT_FALSE(predictor.candidates().empty());
}
