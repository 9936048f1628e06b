// The whole pipeline through Predictor::update: end-to-end properties, bad input, ablation flags.
#include <crowdsight/predictor/predictor.hpp>

#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>
#include <limits>
#include <numbers>

#include "predictor_test_util.hpp"

using namespace crowdsight::predictor;
using Eigen::Vector2d;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

namespace {

/// Robot 2.2 m below a point obstacle at the origin, which hides behind an occluder 1.2 m away
/// (robot-frame bearings 70..110 deg); everything else is free to the 3 m range.
struct OccludedScene {
  Pose2 robot{0.0, -2.2, 0.0};
  Vector2d obstacle{0.0, 0.0};
  Scan scan = [] {
    Scan s = testutil::uniform_scan(360, 3.0);
    testutil::set_rays(s, 70 * kDeg, 110 * kDeg, 1.2);
    return s;
  }();
};

void expect_same(const std::vector<Prediction>& a, const std::vector<Prediction>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].mean, b[i].mean);
    EXPECT_EQ(a[i].cov, b[i].cov);
    EXPECT_EQ(a[i].fused_count, b[i].fused_count);
    EXPECT_EQ(a[i].supporting_tracks, b[i].supporting_tracks);
    EXPECT_EQ(a[i].cost, b[i].cost);
  }
}

/// Smallest distance from the obstacle of any fused (>= 2 estimates) prediction over the run.
double best_fused_distance(Predictor& pr, const OccludedScene& sc, double y0) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& f : testutil::swerving_walker({-4.0, y0}, sc.obstacle, 1.0, 8.0)) {
    const Track t{7, f.position, f.velocity};
    for (const Prediction& p : pr.update(f.time, sc.robot, std::span<const Track>(&t, 1), sc.scan)) {
      EXPECT_GE(p.cost, 0.1);
      EXPECT_LE(p.cost, 1.0);
      EXPECT_EQ(p.supporting_tracks, std::vector<int>{7});
      if (p.fused_count >= 2) best = std::min(best, (p.mean - sc.obstacle).norm());
    }
    for (const Estimate& e : pr.diagnostics().kept) EXPECT_GE(e.timestamp, f.time);
  }
  return best;
}

}  // namespace

TEST(Pipeline, SwervingWalkerRevealsTheHiddenObstacle) {
  const OccludedScene sc;
  for (double y0 : {0.15, 0.35}) {
    Predictor pr(PredictorDef::paper());
    EXPECT_LT(best_fused_distance(pr, sc, y0), 0.4) << "lateral offset " << y0;
  }
}

// v2 on the same walker: the person passes 0.15-0.35 m from the point obstacle, so explain-away of
// estimates near the (visible) walker would remove the closest ones (explain_visible is off by default);
// measured with the v2 defaults: 0.336 m / 0.595 m (the paper pipeline: < 0.4 m for both).
TEST(Pipeline, V2SwervingWalkerRevealsTheHiddenObstacle) {
  const OccludedScene sc;
  for (double y0 : {0.15, 0.35}) {
    Predictor pr;  // v2 defaults
    const double d = best_fused_distance(pr, sc, y0);
    std::printf("v2 lateral offset %.2f: best fused distance %.3f m\n", y0, d);
    EXPECT_LT(d, 0.65) << "lateral offset " << y0;
  }
}

TEST(Pipeline, StraightWalkerTriggersNothing) {
  const OccludedScene sc;
  Predictor pr(PredictorDef::paper());
  for (int f = 0; f < 80; ++f) {
    const Track t{1, Vector2d(-4.0 + 0.1 * f, 0.2), Vector2d(1.0, 0.0)};
    pr.update(0.1 * f, sc.robot, std::span<const Track>(&t, 1), sc.scan);
    EXPECT_EQ(pr.diagnostics().triggered_tracks, 0);
    EXPECT_TRUE(pr.diagnostics().raw.empty());
  }
  EXPECT_TRUE(pr.predictions().empty());
}

TEST(Pipeline, BadFramesAndTracksDoNotCorruptState) {
  const OccludedScene sc;
  Predictor clean, dirty;
  const auto walk = testutil::swerving_walker({-4.0, 0.25}, sc.obstacle, 1.0, 8.0);
  std::size_t compared = 0;
  for (const auto& f : walk) {
    const Track t{7, f.position, f.velocity};
    clean.update(f.time, sc.robot, std::span<const Track>(&t, 1), sc.scan);
    // Same frame plus invalid tracks: NaN / inf positions and velocities, and a duplicated id.
    std::vector<Track> tracks = {t,
                                 {99, {kNaN, 0}, {1, 0}},
                                 {98, {0, 0}, {std::numeric_limits<double>::infinity(), 0}},
                                 {50, {1, 1}, {1, 0}},
                                 {50, {2, 2}, {1, 0}}};
    dirty.update(f.time, sc.robot, tracks, sc.scan);
    EXPECT_EQ(dirty.diagnostics().skipped_tracks, (std::vector<int>{50, 98, 99}));
    EXPECT_FALSE(dirty.diagnostics().frame_rejected);
    // Then frames that must be rejected outright: time going backwards, repeated, NaN; NaN pose.
    const auto before = dirty.predictions();
    for (double bad_time : {f.time - 0.05, f.time, kNaN}) {
      dirty.update(bad_time, sc.robot, std::span<const Track>(&t, 1), sc.scan);
      EXPECT_TRUE(dirty.diagnostics().frame_rejected);
      EXPECT_TRUE(dirty.diagnostics().raw.empty());
    }
    dirty.update(f.time + 0.01, Pose2{kNaN, 0, 0}, std::span<const Track>(&t, 1), sc.scan);
    EXPECT_TRUE(dirty.diagnostics().frame_rejected);
    expect_same(dirty.predictions(), before);
    expect_same(dirty.predictions(), clean.predictions());
    compared += clean.predictions().size();
  }
  EXPECT_GT(compared, 0u);  // the comparison saw predictions
}

TEST(Pipeline, UnusableScansDropTheFramesEstimates) {
  const OccludedScene sc;
  Predictor pr(PredictorDef::paper());
  Scan empty = sc.scan;
  empty.ranges.clear();
  Scan short_scan = sc.scan;
  short_scan.ranges.resize(180);
  Scan bad_geometry = sc.scan;
  bad_geometry.angle_increment = kNaN;
  int rejected = 0, raw = 0;
  const auto walk = testutil::swerving_walker({-4.0, 0.25}, sc.obstacle, 1.0, 8.0);
  for (std::size_t i = 0; i < walk.size(); ++i) {
    const auto& f = walk[i];
    const Track t{7, f.position, f.velocity};
    const Scan& s = i == 0 ? sc.scan : (i % 3 == 0 ? empty : (i % 3 == 1 ? short_scan : bad_geometry));
    pr.update(f.time, sc.robot, std::span<const Track>(&t, 1), s);
    if (i == 0) continue;
    EXPECT_TRUE(pr.diagnostics().scan_rejected);
    EXPECT_TRUE(pr.diagnostics().kept.empty());
    rejected += pr.diagnostics().scan_rejected;
    raw += static_cast<int>(pr.diagnostics().raw.size());
  }
  EXPECT_EQ(rejected, static_cast<int>(walk.size()) - 1);
  EXPECT_GT(raw, 0);  // the trigger still fired; clearing could not validate
  EXPECT_TRUE(pr.predictions().empty());
  // A fixed expected ray count rejects a first scan of another size too.
  PredictorDef def = PredictorDef::paper();  // the paper's formulas (v2 rules: predictor_v2_test)
  def.scan_rays = 720;
  Predictor fixed(def);
  const Track t{7, {0, 0}, {1, 0}};
  fixed.update(0.0, sc.robot, std::span<const Track>(&t, 1), sc.scan);
  EXPECT_TRUE(fixed.diagnostics().scan_rejected);
}

// Learning the scan size (scan_rays 0): a short first sweep does not refuse every later full one (the
// library walkthrough's node got 0 predictions after one 300-ray sweep), while one odd sweep is refused.
// diagnostics() says why a scan was refused.
TEST(Pipeline, LearnedScanSizeFollowsTheSensor) {
  const OccludedScene sc;
  Scan short_scan = sc.scan;
  short_scan.ranges.resize(300);
  Scan odd = sc.scan;
  odd.ranges.resize(359);
  Scan empty = sc.scan;
  empty.ranges.clear();
  Predictor pr(PredictorDef::paper());
  const Track t{7, {-4.0, 0.25}, {1.0, 0.0}};
  const std::vector<std::pair<const Scan*, ScanStatus>> frames{
      {&short_scan, ScanStatus::Ok},      // the first usable sweep sets the size: 300
      {&sc.scan, ScanStatus::WrongSize},  // 360 once: refused
      {&sc.scan, ScanStatus::Ok},         // 360 twice in a row: learned
      {&sc.scan, ScanStatus::Ok},        {&odd, ScanStatus::WrongSize},  // one odd sweep: refused
      {&sc.scan, ScanStatus::Ok},  // and the learned 360 is still accepted
      {&empty, ScanStatus::Empty},       {&sc.scan, ScanStatus::Ok}};
  for (std::size_t i = 0; i < frames.size(); ++i) {
    pr.update(0.1 * static_cast<double>(i), sc.robot, std::span<const Track>(&t, 1), *frames[i].first);
    EXPECT_EQ(pr.diagnostics().scan_status, frames[i].second) << "frame " << i;
    EXPECT_EQ(pr.diagnostics().scan_rejected, frames[i].second != ScanStatus::Ok) << "frame " << i;
  }
}

// 0 (a driver's "no return") and rays below range_min are not returns: they neither count in a sector's
// mean range nor make a cleared sector; a ray at range_min is a return.
TEST(Pipeline, ZeroAndShortRaysAreNotReturns) {
  Scan s = testutil::uniform_scan(8, 2.0);
  s.range_min = 0.5;
  s.ranges[1] = 0.0f;
  s.ranges[2] = 0.3f;
  s.ranges[3] = 0.5f;
  EXPECT_TRUE(s.is_return(0));
  EXPECT_FALSE(s.is_return(1));
  EXPECT_FALSE(s.is_return(2));
  EXPECT_TRUE(s.is_return(3));
  s.ranges[4] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(s.is_return(4));
  SectorThresholds st;
  compute_sector_thresholds(s, 8, st);
  EXPECT_EQ(st.ray_count[1], 0);
  EXPECT_EQ(st.ray_count[2], 0);
  EXPECT_EQ(st.ray_count[3], 1);
  EXPECT_DOUBLE_EQ(st.ray[3], 0.5);
}

TEST(Pipeline, AblationFlags) {
  const OccludedScene sc;
  auto run = [&](PredictorDef def, auto&& check) {
    Predictor pr(def);
    for (const auto& f : testutil::swerving_walker({-4.0, 0.25}, sc.obstacle, 1.0, 8.0)) {
      const Track t{7, f.position, f.velocity};
      pr.update(f.time, sc.robot, std::span<const Track>(&t, 1), sc.scan);
      check(pr);
    }
    return pr.predictions().size();
  };
  PredictorDef def = PredictorDef::paper();  // the paper's formulas (v2 rules: predictor_v2_test)
  std::size_t raw_total = 0, kept_total = 0;
  run(def, [&](const Predictor& p) {
    raw_total += p.diagnostics().raw.size();
    kept_total += p.diagnostics().kept.size();
  });
  EXPECT_LT(kept_total, raw_total);  // clearing removes some
  def.enable_clearing = false;
  run(def, [](const Predictor& p) { EXPECT_EQ(p.diagnostics().kept.size(), p.diagnostics().raw.size()); });
  def = PredictorDef::paper();
  def.enable_front = false;
  run(def, [](const Predictor& p) {
    for (const Estimate& e : p.diagnostics().raw) EXPECT_EQ(e.kind, EstimateKind::Side);
  });
  def = PredictorDef::paper();
  def.enable_side = false;
  run(def, [](const Predictor& p) {
    for (const Estimate& e : p.diagnostics().raw) EXPECT_EQ(e.kind, EstimateKind::Front);
  });
  def = PredictorDef::paper();
  def.enable_fusion = false;
  run(def, [](const Predictor& p) {
    for (const Prediction& x : p.predictions()) EXPECT_EQ(x.fused_count, 1);
  });
  def = PredictorDef::paper();
  def.enable_decay = false;
  def.enable_clearing = false;
  std::size_t max_seen = 0;
  const std::size_t final_n = run(def, [&](const Predictor& p) {
    max_seen = std::max(max_seen, p.predictions().size());
    for (const Prediction& x : p.predictions()) EXPECT_DOUBLE_EQ(x.cost, 1.0);
  });
  EXPECT_GT(final_n, 0u);
  EXPECT_EQ(final_n, max_seen);  // nothing ever expires
}

TEST(Pipeline, ResetForgetsEverything) {
  const OccludedScene sc;
  Predictor pr(PredictorDef::paper());
  double last = 0.0;
  for (const auto& f : testutil::swerving_walker({-4.0, 0.25}, sc.obstacle, 1.0, 4.5)) {
    const Track t{7, f.position, f.velocity};
    pr.update(f.time, sc.robot, std::span<const Track>(&t, 1), sc.scan);
    last = f.time;
  }
  ASSERT_FALSE(pr.predictions().empty());
  pr.reset();
  EXPECT_TRUE(pr.predictions().empty());
  const Track t{7, {0, 0}, {1, 0}};
  pr.update(0.0, sc.robot, std::span<const Track>(&t, 1), sc.scan);  // time may restart after reset
  EXPECT_FALSE(pr.diagnostics().frame_rejected);
  EXPECT_GT(last, 0.0);
}
