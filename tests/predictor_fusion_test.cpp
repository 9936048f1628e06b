// Stage 5: Kalman fusion (scaler, correction, KD-tree gating, new obstacles, SPD property).
#include <crowdsight/predictor/kalman_fusion.hpp>

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

using namespace crowdsight::predictor;
using Eigen::Vector2d;

namespace {

Estimate side_estimate(Vector2d mean, double now, int track, double s = 0.3) {
  Estimate e;
  e.kind = EstimateKind::Side;
  e.mean = mean;
  e.cov << s, s / 2, s / 2, s;
  e.timestamp = now;
  e.created = now;
  e.source_track = track;
  return e;
}

/// A symmetric matrix is positive definite exactly when its Cholesky factorisation exists (an eigen solver
/// would say the same at ten times the compile time of this file).
template <typename M>
bool positive_definite(const M& m) {
  return Eigen::LLT<M>(m).info() == Eigen::Success;
}

// Deterministic pseudo-random numbers in [-1, 1) without std distributions (tests must not depend on the
// standard library's generators).
double wobble(int i) {
  return std::fmod(std::sin(i * 12.9898 + 78.233) * 43758.5453, 1.0);
}

}  // namespace

TEST(Fusion, TimestampScaleValues) {
  EXPECT_NEAR(timestamp_scale(0.0, 1.1, 0.3), 0.1, 1e-12);
  EXPECT_NEAR(timestamp_scale(1.0, 1.1, 0.3), 1.1 - std::exp(-0.3), 1e-12);  // 0.35918
  EXPECT_NEAR(timestamp_scale(2.0, 1.1, 0.3), 0.7988057880877979, 1e-12);
  EXPECT_NEAR(timestamp_scale(-2.0, 1.1, 0.3), 0.7988057880877979, 1e-12);
  EXPECT_NEAR(timestamp_scale(100.0, 1.1, 0.3), 1.1, 1e-12);
}

TEST(Fusion, MeasurementAndProcessNoise) {
  PredictorDef def;
  Estimate e = side_estimate({1, 2}, 5.0, 1);
  e.timestamp = 6.0;  // dt = 1 s -> scale 0.35918
  const FusionState z = measurement_of(e);
  EXPECT_DOUBLE_EQ(z(0), 6.0);
  EXPECT_DOUBLE_EQ(z(2), 0.15);
  EXPECT_DOUBLE_EQ(z(5), 1.0);
  EXPECT_DOUBLE_EQ(z(6), 2.0);
  const FusionCov r = measurement_noise(e, 5.0, def);
  const double s = 1.1 - std::exp(-0.3);
  EXPECT_NEAR(r(0, 0), s * 0.25, 1e-12);
  EXPECT_NEAR(r(1, 1), s * 0.01, 1e-12);
  EXPECT_NEAR(r(5, 5), s * 0.3, 1e-12);
  EXPECT_NEAR(r(5, 6), s * 0.15, 1e-12);
  EXPECT_NEAR(r(0, 5), 0.0, 1e-15);
  // Q = q * frame_dt * scale(max(ts - now, 0)) * I: ts 2 s ahead, 0.1 s frame.
  FusionState x = z;
  x(0) = 7.0;
  const FusionCov q = process_noise(x, 5.0, 0.1, def);
  EXPECT_NEAR(q(3, 3), 0.01 * 0.1 * 0.7988057880877979, 1e-12);
  x(0) = 1.0;  // long past: clamp dt at 0 -> scale 0.1
  EXPECT_NEAR(process_noise(x, 5.0, 0.1, def)(6, 6), 0.01 * 0.1 * 0.1, 1e-12);
}

TEST(Fusion, KalmanCorrectWorkedExample) {
  FusionState x = FusionState::Zero(), z = FusionState::Ones();
  FusionCov p = FusionCov::Identity(), r = 3.0 * FusionCov::Identity();
  ASSERT_TRUE(kalman_correct(x, p, z, r));
  // K = P (P + R)^-1 = 1/4: x = 0.25, P = (1 - 1/4) * 1 = 0.75.
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(x(i), 0.25, 1e-12);
    EXPECT_NEAR(p(i, i), 0.75, 1e-12);
  }
  FusionCov bad = -FusionCov::Identity() * 10;
  const FusionState before = x;
  EXPECT_FALSE(kalman_correct(x, p, z, bad));  // P + R not positive definite: untouched
  EXPECT_EQ(x, before);
}

TEST(Fusion, PointIndexMatchesBruteForce) {
  std::vector<Vector2d> pts;
  for (int i = 0; i < 200; ++i) pts.emplace_back(5 * wobble(i), 5 * wobble(i + 1000));
  PointIndex idx;
  idx.build(pts);
  std::vector<int> hits;
  for (int q = 0; q < 50; ++q) {
    const Vector2d c(5 * wobble(q + 5000), 5 * wobble(q + 7000));
    int best = -1;
    double bd = 1e9;
    std::size_t inside = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double d = (pts[i] - c).norm();
      if (d <= 1.0) ++inside;
      if (d <= 1.0 && d < bd) bd = d, best = static_cast<int>(i);
    }
    EXPECT_EQ(idx.nearest_within(c, 1.0), best);
    idx.within(c, 1.0, hits);  // radius is metres: the squared-radius API of nanoflann 1.4 is hidden
    EXPECT_EQ(hits.size(), inside);
  }
  idx.build({});
  EXPECT_EQ(idx.nearest_within({0, 0}, 10.0), -1);
}

TEST(Fusion, AgreeingEstimatesShrinkTheTrace) {
  PredictorDef def;
  Fusion f;
  std::vector<Estimate> e = {side_estimate({1, 1}, 0.0, 4)};
  f.correct(e, 0.0, def);
  ASSERT_EQ(f.predictions().size(), 1u);
  const double tr1 = f.predictions()[0].cov.trace();
  EXPECT_NEAR(tr1, 0.1 * 0.6, 1e-12);  // P_pos = scale(0) * C, trace 0.1 * (0.3 + 0.3)
  e = {side_estimate({1.1, 1}, 0.1, 2)};
  f.predict(0.1, 0.1, def);
  f.correct(e, 0.1, def);
  ASSERT_EQ(f.predictions().size(), 1u);
  const Prediction& p = f.predictions()[0];
  EXPECT_LT(p.cov.trace(), tr1);
  // P, R share eigenvectors (P = 0.1 C + 1e-4 I, R = 0.1 C; eigenvalues of 0.1 C: 0.045, 0.015):
  // P+ = P R / (P + R) per eigenvalue = 0.0451*0.045/0.0901 + 0.0151*0.015/0.0301 = 0.030050.
  EXPECT_NEAR(p.cov.trace(), 0.0451 * 0.045 / 0.0901 + 0.0151 * 0.015 / 0.0301, 1e-9);
  EXPECT_NEAR(p.mean.x(), 1.05, 1e-3);  // equal weights
  EXPECT_EQ(p.fused_count, 2);
  EXPECT_EQ(p.supporting_tracks, (std::vector<int>{2, 4}));
  EXPECT_EQ(p.id, 1u);
  EXPECT_EQ(p.kind, EstimateKind::Side);
}

TEST(Fusion, GatingNewObstaclesAndStableIds) {
  PredictorDef def;  // gate 1 m
  Fusion f;
  std::vector<Estimate> e = {side_estimate({0, 0}, 0.0, 1), side_estimate({5, 0}, 0.0, 2),
                             side_estimate({0.5, 0}, 0.0, 3)};  // third clusters with the first
  f.correct(e, 0.0, def);
  ASSERT_EQ(f.predictions().size(), 2u);
  EXPECT_EQ(f.predictions()[0].id, 1u);
  EXPECT_EQ(f.predictions()[0].fused_count, 2);
  EXPECT_EQ(f.predictions()[1].id, 2u);
  e = {side_estimate({5.8, 0}, 1.0, 9), side_estimate({10, 0}, 1.0, 9)};
  f.correct(e, 1.0, def);
  ASSERT_EQ(f.predictions().size(), 3u);
  EXPECT_EQ(f.predictions()[1].fused_count, 2);  // 0.8 m from obstacle 2: gated in
  EXPECT_EQ(f.predictions()[2].id, 3u);          // 10 m: new obstacle, next id
  // Fusion disabled: every estimate is its own prediction.
  def.enable_fusion = false;
  Fusion g;
  g.correct(e, 1.0, def);
  g.correct(e, 1.1, def);
  EXPECT_EQ(g.predictions().size(), 4u);
}

// Gating indexes only the obstacles the frame's estimates can reach (within the gate of their bounding box):
// over a large memory the result is the rule's, brute force — each estimate fuses into the nearest
// start-of-frame mean within gate_radius_m (the edge included), or starts a new obstacle.
TEST(Fusion, GatingAgainstALargeMemoryIsTheNearestWithinTheGate) {
  PredictorDef def;  // gate 1 m
  Fusion f;
  std::vector<Estimate> held;
  for (int i = 0; i < 400; ++i)  // a 2 x 1.5 m lattice, 80 x 5: no two within the gate
    held.push_back(side_estimate({2.0 * (i % 80), 1.5 * (i / 80)}, 0.0, i));
  f.correct(held, 0.0, def);
  ASSERT_EQ(f.predictions().size(), 400u);
  std::vector<Vector2d> start;
  for (const auto& p : f.predictions()) start.push_back(p.mean);
  std::vector<Estimate> z;
  for (int k = 0; k < 60; ++k)  // around x = 100..130, some within the gate of an obstacle, some not
    z.push_back(
        side_estimate({100.0 + 0.5 * k + 0.3 * wobble(k), 3.0 + 1.2 * wobble(k + 100)}, 1.0, 1000 + k));
  z.push_back(
      side_estimate({20.0, 7.0}, 1.0, 2000));  // exactly 1 m from (20, 6), the top row: inside the gate
  f.correct(z, 1.0, def);
  std::vector<int> expected(400, 1);
  int new_obstacles = 0;
  for (const Estimate& e : z) {
    int best = -1;
    double best_d2 = def.gate_radius_m * def.gate_radius_m;
    for (int i = 0; i < 400; ++i) {
      const double d2 = (start[static_cast<std::size_t>(i)] - e.mean).squaredNorm();
      if (d2 <= best_d2 && (best < 0 || d2 < (start[static_cast<std::size_t>(best)] - e.mean).squaredNorm()))
        best = i, best_d2 = d2;
    }
    if (best >= 0)
      ++expected[static_cast<std::size_t>(best)];
    else
      ++new_obstacles;
  }
  ASSERT_GT(new_obstacles, 0);
  for (int i = 0; i < 400; ++i)
    EXPECT_EQ(f.predictions()[static_cast<std::size_t>(i)].fused_count, expected[static_cast<std::size_t>(i)])
        << "obstacle " << i;
  EXPECT_EQ(f.predictions()[10 + 4 * 80].fused_count, 2);  // (20, 6), from the estimate at the gate's edge
  EXPECT_GT(f.predictions().size(), 400u);                 // the unmatched ones cluster into new obstacles
}

TEST(Fusion, CovariancesStaySymmetricPositiveDefinite) {
  PredictorDef def;
  Fusion f;
  for (int frame = 0; frame < 300; ++frame) {
    const double now = 0.1 * frame;
    f.predict(now, 0.1, def);
    std::vector<Estimate> e;
    for (int k = 0; k < 6; ++k) {
      const int i = frame * 6 + k;
      Estimate x = side_estimate({2 * wobble(i), 2 * wobble(i + 99991)}, now, k,
                                 0.05 + 0.3 * std::fabs(wobble(i + 3)));
      if (k % 2) {
        x.kind = EstimateKind::Front;
        x.timestamp = now + 3 * std::fabs(wobble(i + 5));
        const double a = 3.1 * wobble(i + 7);
        Eigen::Matrix2d rot;
        rot << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
        x.cov = rot * x.cov * rot.transpose();
      }
      e.push_back(x);
    }
    f.correct(e, now, def);
    f.decay(now, def);
    for (std::size_t j = 0; j < f.predictions().size(); ++j) {
      const FusionCov& p = f.covariances()[j];
      ASSERT_LT((p - p.transpose()).cwiseAbs().maxCoeff(), 1e-12);
      ASSERT_TRUE(positive_definite(p)) << "frame " << frame;
      const Prediction& pr = f.predictions()[j];
      ASSERT_TRUE(positive_definite(pr.cov));
      ASSERT_DOUBLE_EQ(pr.cov(0, 1), pr.cov(1, 0));
    }
  }
  EXPECT_FALSE(f.predictions().empty());
}

// The statistical gate (PredictorDef::gate_mahalanobis), by hand. Every estimate here has C = [[0.3, 0.15],
// [0.15, 0.3]] (eigenvalues 0.45 along (1, 1)/sqrt2 and 0.15 along (1, -1)/sqrt2) at its own time, so
// R = scale(0) C = 0.1 C; a fresh obstacle has P = R, so S = P + R = 0.2 C: variances 0.09 (major) and 0.03
// (minor) m^2. The 99 % gate of 2 dof is d^2 <= -2 ln 0.01 = 9.2103: 0.9105 m along the major axis, 0.5257 m
// along the minor one.
TEST(Fusion, MahalanobisGateByHand) {
  const Vector2d major = Vector2d(1, 1).normalized(), minor = Vector2d(1, -1).normalized();
  EXPECT_NEAR(mahalanobis2(0.7 * major, 0.2 * Eigen::Matrix2d{{0.3, 0.15}, {0.15, 0.3}}), 0.49 / 0.09, 1e-12);
  EXPECT_NEAR(mahalanobis2(0.7 * minor, 0.2 * Eigen::Matrix2d{{0.3, 0.15}, {0.15, 0.3}}), 0.49 / 0.03, 1e-12);
  EXPECT_EQ(mahalanobis2(major, Eigen::Matrix2d::Zero()), std::numeric_limits<double>::infinity());
  PredictorDef def;
  def.gate_mahalanobis = true;  // gate_probability 0.99, candidates within gate_radius_m = 1 m
  for (const bool along_major : {true, false}) {
    const Vector2d step = 0.7 * (along_major ? major : minor);  // d^2 = 5.44 (in) / 16.3 (out)
    Fusion f;
    std::vector<Estimate> e = {side_estimate({0, 0}, 0.0, 1)};
    f.correct(e, 0.0, def);
    e = {side_estimate(step, 0.1, 2)};
    f.correct(e, 0.1, def);
    EXPECT_EQ(f.predictions().size(), along_major ? 1u : 2u) << "against an obstacle, major " << along_major;
    Fusion g;  // the same pair in one frame: the greedy clustering applies the same test (R_seed + R)
    e = {side_estimate({0, 0}, 0.0, 1), side_estimate(step, 0.0, 2)};
    g.correct(e, 0.0, def);
    EXPECT_EQ(g.predictions().size(), along_major ? 1u : 2u) << "clustering, major " << along_major;
    PredictorDef euclid;  // off: both pairs are within the 1 m radius and fuse
    Fusion h;
    h.correct(e, 0.0, euclid);
    EXPECT_EQ(h.predictions().size(), 1u);
  }
  // At 0.9 m along the major axis d^2 = 9.0 (in); at 0.92 m 9.40 (out).
  for (const auto& [dist, fused] : {std::pair{0.9, true}, std::pair{0.92, false}}) {
    Fusion f;
    std::vector<Estimate> e = {side_estimate({0, 0}, 0.0, 1)};
    f.correct(e, 0.0, def);
    e = {side_estimate(dist * major, 0.1, 2)};
    f.correct(e, 0.1, def);
    EXPECT_EQ(f.predictions().size(), fused ? 1u : 2u) << dist;
  }
}

// The nearest obstacle in Mahalanobis distance wins, not the nearest mean: A lies 0.5 m off the estimate
// along the minor axis (d^2 = 8.33), B 0.6 m off along the major axis (d^2 = 4.0). A and B are 12.3 apart in
// d^2, so they are two obstacles.
TEST(Fusion, MahalanobisGatePicksTheStatisticallyNearest) {
  const Vector2d major = Vector2d(1, 1).normalized(), minor = Vector2d(1, -1).normalized();
  const Vector2d a = 0.5 * minor, b = -0.6 * major;
  for (const bool statistical : {true, false}) {
    PredictorDef def;
    def.gate_mahalanobis = statistical;
    Fusion f;
    std::vector<Estimate> e = {side_estimate(a, 0.0, 1)};
    f.correct(e, 0.0, def);
    e = {side_estimate(b, 0.1, 2)};
    f.correct(e, 0.1, def);
    if (!statistical) {
      EXPECT_EQ(f.predictions().size(), 1u);  // 0.78 m apart: one obstacle under the 1 m radius
      continue;
    }
    ASSERT_EQ(f.predictions().size(), 2u);
    e = {side_estimate({0, 0}, 0.2, 3)};
    f.correct(e, 0.2, def);
    EXPECT_EQ(f.predictions()[0].fused_count, 1);  // A, the nearer mean
    EXPECT_EQ(f.predictions()[1].fused_count, 2);  // B
  }
}

// PredictorDef::recently_seen Alone: add_alone makes each estimate an obstacle of its own, even next to an
// obstacle (or another alone estimate) within the gate, and touches no other obstacle.
TEST(Fusion, AddAloneMakesOneObstacleEach) {
  PredictorDef def;  // gate 1 m, corroboration 2 people / 2 frames
  Fusion f;
  std::vector<Estimate> e = {side_estimate({0, 0}, 0.0, 1)};
  f.correct(e, 0.0, def);
  e = {side_estimate({0.3, 0}, 0.1, 2)};
  f.correct(e, 0.1, def);  // within the gate: fused
  ASSERT_EQ(f.predictions().size(), 1u);
  const Vector2d before = f.predictions()[0].mean;
  e = {side_estimate({0.1, 0}, 0.1, 3), side_estimate({0.2, 0}, 0.1, 4)};
  f.add_alone(e, 0.1, def);
  ASSERT_EQ(f.predictions().size(), 3u);
  EXPECT_EQ(f.predictions()[0].fused_count, 2);
  EXPECT_EQ(f.predictions()[0].mean, before);
  for (std::size_t i = 1; i < 3; ++i) {
    EXPECT_EQ(f.predictions()[i].fused_count, 1);
    EXPECT_EQ(f.predictions()[i].mean, e[i - 1].mean);
    EXPECT_FALSE(f.predictions()[i].confirmed);  // one person, one frame
  }
  // A later frame's estimate may still be gated into one of them, as into any obstacle.
  e = {side_estimate({0.12, 0}, 0.2, 5)};
  f.correct(e, 0.2, def);
  EXPECT_EQ(f.predictions()[1].fused_count, 2);
}
