// v2 (issue 11, "fusion loses recall"): hand-computed cases of
//  - the witness spread of a fused obstacle (Prediction::spread) and its drawing (CostmapDef::draw_spread);
//  - the freshest witnesses' occupancy time (PredictorDef::fresh_occupancy_time, measured, off by default).
#include <crowdsight/predictor/costmap.hpp>
#include <crowdsight/predictor/kalman_fusion.hpp>

#include <gtest/gtest.h>

#include <vector>

using namespace crowdsight::predictor;

namespace {

Estimate estimate(Eigen::Vector2d mean, double timestamp, double now, int track,
                  EstimateKind kind = EstimateKind::Side) {
  Estimate e;
  e.kind = kind;
  e.mean = mean;
  e.cov << 0.3, 0.15, 0.15, 0.3;
  e.timestamp = timestamp;
  e.created = now;
  e.source_track = track;
  return e;
}

/// Frame 0: one side estimate at (1, 1), occupancy time 0. Frame 0.1: the same person again, 2 cm away,
/// occupancy time 0.1 (a side estimate says "occupied now").
void two_frames(const PredictorDef& def, Fusion& f) {
  std::vector<Estimate> v = {estimate({1.0, 1.0}, 0.0, 0.0, 7)};
  f.predict(0.0, 0.0, def);
  f.correct(v, 0.0, def);
  f.decay(0.0, def);
  v = {estimate({1.02, 1.0}, 0.1, 0.1, 7)};
  f.predict(0.1, 0.1, def);
  f.correct(v, 0.1, def);
  f.decay(0.1, def);
}

}  // namespace

TEST(FreshOccupancyTime, SecondFrameByHand) {
  PredictorDef on;
  on.fresh_occupancy_time = true;
  PredictorDef off = on;
  off.fresh_occupancy_time = false;
  Fusion a, b;
  two_frames(off, a);
  two_frames(on, b);
  ASSERT_EQ(a.predictions().size(), 1u);
  ASSERT_EQ(b.predictions().size(), 1u);
  // Off (the paper's state): P_tt = scale(0) * 0.25 = 0.025 at birth, + Q = 0.01 * 0.1 * scale(0) = 1e-4
  // (the fused time 0 is already past at 0.1, so scale(max(0 - 0.1, 0)) = 0.1); R_tt = 0.025; the time
  // block is decoupled (P and R block-diagonal), so K = 0.0251 / 0.0501 and t = 0 + K * 0.1 = 0.0501.
  // Cost at 0.1: age 0.0499 s of cost_decay_s 2 s -> 1 - 0.9 * 0.0499 / 2.
  const double k = 0.0251 / 0.0501;
  EXPECT_NEAR(a.predictions()[0].timestamp, k * 0.1, 1e-12);
  EXPECT_NEAR(a.predictions()[0].cost, 1.0 - 0.9 * (0.1 - k * 0.1) / 2.0, 1e-12);
  // On: the freshest witness says "now": occupancy time 0.1, cost 1.
  EXPECT_DOUBLE_EQ(b.predictions()[0].timestamp, 0.1);
  EXPECT_DOUBLE_EQ(b.predictions()[0].cost, 1.0);
  // Everything else is the same filter: mean, covariance, support.
  EXPECT_EQ(a.predictions()[0].mean, b.predictions()[0].mean);
  EXPECT_EQ(a.predictions()[0].cov, b.predictions()[0].cov);
  EXPECT_EQ(a.states()[0], b.states()[0]);  // the Kalman state keeps the fused time
  EXPECT_EQ(b.predictions()[0].support_frames, 2);
}

TEST(FreshOccupancyTime, EarliestOfTheLatestFrameThenReset) {
  PredictorDef def;
  def.fresh_occupancy_time = true;
  def.single_support_window_retention = false;
  Fusion f;
  // Frame 1.0: two front estimates of two people 10 cm apart (one cluster): occupancy times 1.5 and 1.3.
  std::vector<Estimate> v = {estimate({2.0, 0.0}, 1.5, 1.0, 1, EstimateKind::Front),
                             estimate({2.1, 0.0}, 1.3, 1.0, 2, EstimateKind::Front)};
  f.predict(1.0, 0.1, def);
  f.correct(v, 1.0, def);
  f.decay(1.0, def);
  ASSERT_EQ(f.predictions().size(), 1u);
  EXPECT_DOUBLE_EQ(f.predictions()[0].timestamp, 1.3);  // the earliest of the frame
  // tau = 0.3 s of cost_horizon_s 3 s: 1 - 0.9 * 0.1.
  EXPECT_NEAR(f.predictions()[0].cost, 0.91, 1e-12);
  // Frame 1.1: nothing. The time stays, the cost follows the clock: tau = 0.2 s.
  f.predict(1.1, 0.1, def);
  f.correct({}, 1.1, def);
  f.decay(1.1, def);
  EXPECT_DOUBLE_EQ(f.predictions()[0].timestamp, 1.3);
  EXPECT_NEAR(f.predictions()[0].cost, 1.0 - 0.9 * 0.2 / 3.0, 1e-12);
  // Frame 1.2: a later occupancy time (2.0) from the next frame replaces it, though later than 1.3.
  v = {estimate({2.05, 0.0}, 2.0, 1.2, 1, EstimateKind::Front)};
  f.predict(1.2, 0.1, def);
  f.correct(v, 1.2, def);
  f.decay(1.2, def);
  ASSERT_EQ(f.predictions().size(), 1u);
  EXPECT_DOUBLE_EQ(f.predictions()[0].timestamp, 2.0);
  EXPECT_NEAR(f.predictions()[0].cost, 1.0 - 0.9 * 0.8 / 3.0, 1e-12);
}

TEST(FreshOccupancyTime, PresetsAndNoFusion) {
  EXPECT_FALSE(PredictorDef{}.fresh_occupancy_time);  // measured: no AP gain (predictor/README.md)
  EXPECT_FALSE(PredictorDef::paper().fresh_occupancy_time);
  // Without fusion every estimate is its own obstacle: its time is its own either way.
  PredictorDef def;
  def.fresh_occupancy_time = true;
  def.enable_fusion = false;
  Fusion f;
  std::vector<Estimate> v = {estimate({1.0, 1.0}, 0.7, 0.5, 3, EstimateKind::Front)};
  f.correct(v, 0.5, def);
  f.decay(0.5, def);
  ASSERT_EQ(f.predictions().size(), 1u);
  EXPECT_DOUBLE_EQ(f.predictions()[0].timestamp, 0.7);
}

TEST(WitnessSpread, TwoEstimatesByHandAndDrawn) {
  PredictorDef def;
  Fusion f;
  // One frame, two people, side estimates (occupancy now: scale(0) = 0.1) 0.2 m apart on the x axis.
  std::vector<Estimate> v = {estimate({0.0, 0.0}, 0.0, 0.0, 1), estimate({0.2, 0.0}, 0.0, 0.0, 2)};
  f.correct(v, 0.0, def);
  f.decay(0.0, def);
  ASSERT_EQ(f.predictions().size(), 1u);
  const Prediction& p = f.predictions()[0];
  // P = R = 0.1 * C at birth, K = P (P + R)^-1 = I/2: mean (0.1, 0), P = R/2 (Joseph form).
  EXPECT_NEAR(p.mean.x(), 0.1, 1e-12);
  EXPECT_NEAR(p.mean.y(), 0.0, 1e-12);
  EXPECT_NEAR(p.cov(0, 0), 0.015, 1e-12);
  EXPECT_NEAR(p.cov(0, 1), 0.0075, 1e-12);
  // Spread about the mean: ((-0.1)^2 + 0.1^2) / 2 = 0.01 along x, 0 across.
  EXPECT_NEAR(p.spread(0, 0), 0.01, 1e-12);
  EXPECT_NEAR(p.spread(0, 1), 0.0, 1e-12);
  EXPECT_NEAR(p.spread(1, 1), 0.0, 1e-12);
  // Drawn: a cell 0.45 m from the mean along x, footprint 0.2 m -> d = (0.25, 0); no error sigma, no
  // confidence, cost 1. Off: S = P, d^T S^-1 d = 0.0625 * 0.015 / 0.00016875 = 5.556, value 0.0622 -> 16.
  // On: S = P + spread = [[0.025, 0.0075], [0.0075, 0.015]], 0.0625 * 0.015 / 0.00031875 = 2.941, value
  // 0.2298 -> 58.
  CostmapDef grid;
  grid.resolution = 0.1;
  grid.width = 10;
  grid.height = 1;
  grid.origin_x = 0.0;    // cell 5's centre x = 0.55 = mean + 0.45
  grid.origin_y = -0.05;  // row 0's centre y = 0
  grid.error_sigma_m = 0.0;
  grid.support_confidence = false;
  ASSERT_DOUBLE_EQ(p.cost, 1.0);
  grid.draw_spread = false;
  EXPECT_EQ(rasterize(f.predictions(), grid).at(5, 0), 16);
  grid.draw_spread = true;  // the default
  EXPECT_TRUE(CostmapDef{}.draw_spread);
  EXPECT_EQ(rasterize(f.predictions(), grid).at(5, 0), 58);
  // One estimate: no spread.
  Fusion g;
  v = {estimate({3.0, 4.0}, 0.0, 0.0, 1)};
  g.correct(v, 0.0, def);
  EXPECT_EQ(g.predictions()[0].spread, Eigen::Matrix2d::Zero());
}

TEST(WitnessSpread, FollowsTheMeanAcrossFrames) {
  // Far from the origin (no cancellation): three frames of one person at x = 100, 100.3, 100.6 (y = 50);
  // spread = (1/3) sum (z_k - mean)^2 about the fused mean, whatever the filter's mean is.
  PredictorDef def;
  def.single_support_window_retention = false;
  Fusion f;
  const double xs[3] = {100.0, 100.3, 100.6};
  for (int k = 0; k < 3; ++k) {
    const double now = 0.1 * k;
    std::vector<Estimate> v = {estimate({xs[k], 50.0}, now, now, 1)};
    f.predict(now, k == 0 ? 0.0 : 0.1, def);
    f.correct(v, now, def);
    f.decay(now, def);
  }
  ASSERT_EQ(f.predictions().size(), 1u);
  const Prediction& p = f.predictions()[0];
  double sxx = 0.0;
  for (double x : xs) sxx += (x - p.mean.x()) * (x - p.mean.x());
  EXPECT_NEAR(p.spread(0, 0), sxx / 3.0, 1e-9);
  EXPECT_NEAR(p.spread(1, 1), (50.0 - p.mean.y()) * (50.0 - p.mean.y()), 1e-9);
  EXPECT_GT(p.spread(0, 0), 0.06);  // >= the sample variance 0.06 of the three x's
}
