// FrameDiagnostics' stage counts (what each stage removed this frame): they add up to what reaches
// fusion every frame, and each rule's count moves only when the rule is on, on hand-built cases.
#include <crowdsight/predictor/predictor.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace cp = crowdsight::predictor;

namespace {

cp::Scan ring(float range, int rays = 360) {
  cp::Scan s;
  s.angle_increment = 2.0 * std::numbers::pi / rays;
  s.range_max = 3.0;
  s.ranges.assign(static_cast<std::size_t>(rays), range);
  return s;
}

/// Person 3 at frame k of the walk below (straight, then turning left at 0.2 rad a frame from frame 10).
cp::Track walker_at(int frame) {
  const double heading = frame < 10 ? 0.0 : 0.2 * (frame - 10);
  return {3, {-2.0 + 0.1 * frame, 1.0}, {std::cos(heading), std::sin(heading)}};
}

/// The scan with a wall 0.8 m to the robot's left (rays 30-149) and nothing else within 3 m.
cp::Scan wall_scan() {
  cp::Scan s = ring(3.0f);
  for (int i = 30; i < 150; ++i) s.ranges[static_cast<std::size_t>(i)] = 0.8f;
  return s;
}

/// The README example's walker: person 3 walks +x from (-2, 1) and turns left at 0.2 rad a frame from frame
/// 10, behind a wall 0.8 m to the robot's left (rays 30-149). With `back`, they turn right again from
/// frame 20 (back toward their first heading: a recovery). `extra` tracks move with their velocity.
struct Totals {
  long triggered = 0, recovery = 0, causes = 0, raw = 0, sector = 0, visible = 0, shadow = 0, kept = 0;
  long expired = 0, persistent = 0, supporter = 0, recent = 0, alone = 0;
};

Totals walk(const cp::PredictorDef& def, bool back = false, std::vector<cp::Track> extra = {},
            int frames = 30) {
  cp::Predictor predictor(def);
  const cp::Scan scan = wall_scan();
  Totals t;
  Eigen::Vector2d pos(-2.0, 1.0);
  for (int frame = 0; frame < frames; ++frame) {
    const double heading = frame < 10            ? 0.0
                           : !back || frame < 20 ? 0.2 * (frame - 10)
                                                 : 2.0 - 0.2 * (frame - 20);
    const Eigen::Vector2d v(std::cos(heading), std::sin(heading));
    pos += 0.1 * v;
    std::vector<cp::Track> tracks = {{3, pos, v}};
    for (cp::Track x : extra) {
      x.position += 0.1 * frame * x.velocity;
      tracks.push_back(x);
    }
    const auto& out = predictor.update(0.1 * frame, cp::Pose2{0.0, 0.0, 0.0}, tracks, scan);
    const cp::FrameDiagnostics& d = predictor.diagnostics();
    // Every frame: what reaches fusion is what was made minus what the four estimate stages removed,
    // and what is held but not output is the unconfirmed and the stale (confirmed, no recent support).
    EXPECT_EQ(static_cast<int>(d.raw.size()) - d.stages.sector_cleared - d.stages.explained_visible -
                  d.stages.own_shadow - d.stages.recently_seen,
              static_cast<int>(d.kept.size()))
        << frame;
    EXPECT_EQ(d.stages.unconfirmed + d.stages.stale,
              static_cast<int>(predictor.candidates().size() - out.size()))
        << frame;
    EXPECT_LE(d.stages.recovery_turns + d.stages.visible_causes, d.triggered_tracks) << frame;
    t.triggered += d.triggered_tracks;
    t.recovery += d.stages.recovery_turns;
    t.causes += d.stages.visible_causes;
    t.raw += static_cast<long>(d.raw.size());
    t.sector += d.stages.sector_cleared;
    t.visible += d.stages.explained_visible;
    t.shadow += d.stages.own_shadow;
    t.recent += d.stages.recently_seen;
    t.alone += d.stages.fused_alone;
    t.kept += static_cast<long>(d.kept.size());
    t.expired += d.stages.expired;
    t.persistent += d.stages.persistent_cleared;
    t.supporter += d.stages.supporter_overlap;
  }
  return t;
}

}  // namespace

TEST(FrameDiagnostics, EachRuleCountsOnlyWhenOn) {
  const cp::PredictorDef paper = cp::PredictorDef::paper();
  const Totals p = walk(paper);
  ASSERT_GT(p.triggered, 0);
  ASSERT_GT(p.raw, 0);
  EXPECT_GT(p.kept, 0);
  // The paper's pipeline has none of the v2 rules.
  EXPECT_EQ(p.recovery + p.causes + p.visible + p.shadow + p.persistent + p.supporter + p.recent + p.alone,
            0);
  // Recovery: the turn back toward the first heading is counted, and only with ignore_recovery.
  EXPECT_EQ(walk(paper, true).recovery, 0);
  cp::PredictorDef rec = paper;
  rec.ignore_recovery = true;
  const Totals r = walk(rec, true);
  EXPECT_GT(r.recovery, 0);
  EXPECT_LT(r.raw, walk(paper, true).raw);
  // A visible cause: person 9 stays 0.8 m ahead of person 3, 0.3 m to their right.
  const std::vector<cp::Track> ahead = {{9, {-1.2, 0.7}, {1.0, 0.0}}};
  EXPECT_EQ(walk(paper, false, ahead).causes, 0);
  cp::PredictorDef cause = paper;
  cause.explain_visible_cause = true;
  EXPECT_GT(walk(cause, false, ahead).causes, 0);
  // Explain-away in visible space: some estimates lie in the scan's free space beyond the wall's rays.
  cp::PredictorDef vis = paper;
  vis.explain_visible = true;
  const Totals v = walk(vis);
  EXPECT_GT(v.visible, 0);
  EXPECT_EQ(v.kept, p.kept - v.visible);  // the same estimates reach this stage; it removes these
  // Supporter overlap: person 3 circles with nothing to avoid and walks onto the marks their turn made.
  cp::PredictorDef sup = paper;
  sup.explain_supporter_overlap = true;
  EXPECT_GT(walk(sup).supporter, 0);
  // Recently seen: the wall scan of every earlier frame sees what it sees now, so from the second frame on
  // the estimates in its free space go, as with explain_visible's ray test.
  cp::PredictorDef recent = paper;
  recent.recently_seen = cp::RecentlySeen::Drop;
  const Totals rs = walk(recent);
  EXPECT_GT(rs.recent, 0);
  EXPECT_EQ(rs.kept, p.kept - rs.recent);
  // Alone: the same estimates reach fusion, each as an obstacle of its own, and are counted as such.
  recent.recently_seen = cp::RecentlySeen::Alone;
  const Totals ra = walk(recent);
  EXPECT_EQ(ra.recent, 0);
  EXPECT_EQ(ra.alone, rs.recent);
  EXPECT_EQ(ra.kept, p.kept);
}

TEST(FrameDiagnostics, ARejectedScanClearsEveryEstimate) {
  cp::Predictor predictor(cp::PredictorDef::paper());
  long raw = 0;
  for (int frame = 0; frame < 30; ++frame) {
    const std::vector<cp::Track> tracks = {walker_at(frame)};
    predictor.update(0.1 * frame, cp::Pose2{0.0, 0.0, 0.0}, tracks, cp::Scan{});  // empty: unusable
    const cp::FrameDiagnostics& d = predictor.diagnostics();
    EXPECT_TRUE(d.scan_rejected);
    EXPECT_EQ(d.stages.sector_cleared, static_cast<int>(d.raw.size())) << frame;
    EXPECT_TRUE(d.kept.empty());
    raw += static_cast<long>(d.raw.size());
  }
  EXPECT_GT(raw, 0);
  EXPECT_TRUE(predictor.candidates().empty());
}

TEST(FrameDiagnostics, PersistentClearingAndExpiryCountWhatTheyDrop) {
  cp::PredictorDef def = cp::PredictorDef::paper();
  def.persistent_clearing = true;
  cp::Predictor predictor(def);
  const cp::Scan wall = wall_scan();
  std::vector<cp::Track> tracks;
  for (int frame = 0; frame < 30; ++frame) {
    tracks = {walker_at(frame)};
    predictor.update(0.1 * frame, cp::Pose2{0.0, 0.0, 0.0}, tracks, wall);
  }
  const std::size_t held = predictor.candidates().size();
  ASSERT_GT(held, 0u);
  // The wall is gone: the scan sees everything free, so every obstacle the decay left is cleared.
  predictor.update(3.0, cp::Pose2{0.0, 0.0, 0.0}, tracks, ring(3.0f));
  const cp::FrameDiagnostics& d = predictor.diagnostics();
  EXPECT_TRUE(d.kept.empty());
  EXPECT_EQ(static_cast<std::size_t>(d.stages.expired + d.stages.persistent_cleared), held);
  EXPECT_GT(d.stages.persistent_cleared, 0);
  EXPECT_TRUE(predictor.candidates().empty());
  // With no tracks, nothing supports them: all expire retention_s after their last support.
  cp::Predictor p2(cp::PredictorDef::paper());
  for (int frame = 0; frame < 30; ++frame) {
    tracks = {walker_at(frame)};
    p2.update(0.1 * frame, cp::Pose2{0.0, 0.0, 0.0}, tracks, wall);
  }
  const std::size_t n = p2.candidates().size();
  ASSERT_GT(n, 0u);
  long expired = 0;
  for (int frame = 30; frame < 80; ++frame) {
    p2.update(0.1 * frame, cp::Pose2{0.0, 0.0, 0.0}, {}, wall);
    expired += p2.diagnostics().stages.expired;
  }
  EXPECT_EQ(static_cast<std::size_t>(expired), n);
  EXPECT_TRUE(p2.candidates().empty());
}
