// Stages 2 and 3: noisy estimates and their Gaussian shapes, hand-computed.
#include <crowdsight/predictor/gaussian_shape.hpp>
#include <crowdsight/predictor/noisy_estimates.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

using namespace crowdsight::predictor;
using Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;

TEST(GaussianShape, Thresh) {
  EXPECT_NEAR(shape_thresh(0.1), 0.15, 1e-12);
  EXPECT_NEAR(shape_thresh(0.19), 0.285, 1e-12);
  EXPECT_NEAR(shape_thresh(0.2), 0.3, 1e-12);
  EXPECT_NEAR(shape_thresh(1.4), 0.3, 1e-12);
  EXPECT_NEAR(shape_thresh(0.0, 1e-3), 1e-3, 1e-15);  // floor keeps C positive definite
}

TEST(GaussianShape, BaseCovarianceElongatedAlongDiagonal) {
  const Eigen::Matrix2d c = base_covariance(0.3);
  EXPECT_NEAR(c(0, 0), 0.3, 1e-12);
  EXPECT_NEAR(c(0, 1), 0.15, 1e-12);
  EXPECT_NEAR(c(1, 0), 0.15, 1e-12);
  EXPECT_NEAR(c(1, 1), 0.3, 1e-12);
  const Vector2d diag = Vector2d(1, 1).normalized();
  EXPECT_NEAR(diag.dot(c * diag), 0.45, 1e-12);  // major axis y = x, eigenvalue 1.5 t
}

TEST(GaussianShape, GradientAndRotationWorkedExample) {
  // v_{t-1} = (1, 0), v_t = (0.8, 0.6): m = 0.6 / -0.2 = -3; turn = atan2(0.6, 0.8).
  const double m = gradient_m({1, 0}, {0.8, 0.6});
  EXPECT_NEAR(m, -3.0, 1e-12);
  const double turn = 0.6435011087932844;
  const double th_front = rotation_angle(EstimateKind::Front, m, turn);
  EXPECT_NEAR(th_front, std::atan(-3.0) + kPi / 4 - turn, 1e-12);
  EXPECT_NEAR(th_front, -std::atan(2.0), 1e-9);  // -1.2490 + 0.7854 - 0.6435 = -1.1071
  EXPECT_NEAR(rotation_angle(EstimateKind::Side, m, turn), -1.2490457723982544 - kPi / 4, 1e-12);
  // R C R^T = 0.3 I + 0.15 [[-sin 2th, cos 2th], [cos 2th, sin 2th]]; tan th = -2 -> sin 2th = -0.8,
  // cos 2th = -0.6 -> [[0.42, -0.09], [-0.09, 0.18]].
  const Eigen::Matrix2d r = rotate_covariance(base_covariance(0.3), th_front);
  EXPECT_NEAR(r(0, 0), 0.42, 1e-9);
  EXPECT_NEAR(r(0, 1), -0.09, 1e-9);
  EXPECT_NEAR(r(1, 0), -0.09, 1e-9);
  EXPECT_NEAR(r(1, 1), 0.18, 1e-9);
}

TEST(GaussianShape, InfiniteGradientWhenVxUnchanged) {
  const double m = gradient_m({1, 0}, {1, 0.2});
  EXPECT_TRUE(std::isinf(m));
  EXPECT_NEAR(rotation_angle(EstimateKind::Side, m, 0.2), kPi / 4, 1e-12);  // atan(inf) - pi/4
  const Eigen::Matrix2d r = rotate_covariance(base_covariance(0.3), kPi / 4);
  EXPECT_TRUE(r.allFinite());
  EXPECT_NEAR(r(0, 1), 0.0, 1e-12);  // major axis now along y
  EXPECT_NEAR(r(1, 1), 0.45, 1e-12);
}

TEST(NoisyEstimates, FormulaValues) {
  EXPECT_NEAR(front_relative_position(0.5, 0.3, 1e-3), 0.5 / (0.30933624960962325 + 1e-3), 1e-12);
  EXPECT_NEAR(front_relative_position(0.5, -0.3, 1e-3), 0.5 / (0.30933624960962325 - 1e-3), 1e-12);
  EXPECT_NEAR(side_radius(0.1, 0.1, 1e-3), 0.9900990099009901, 1e-12);
}

TEST(NoisyEstimates, WorkedExampleFrontAndSides) {
  PredictorDef def = PredictorDef::paper();  // the paper's formulas (v2 rules: predictor_v2_test)
  def.obstacle_clearance_m = 0.5;            // the hand-computed values below use 0.5 m
  def.max_reaction_range_m = 0.0;  // these check the paper's formulas; the range cap has its own test
  ReactionInput in;
  in.track_id = 5;
  in.now = 10.0;
  in.position = {2, 1};
  in.prev_position = {1.9, 1};
  in.velocity = {1, 0};
  in.prev_velocity = {1, 0};
  in.direction = {1, 0};  // alpha = 0
  in.turn = 0.3;
  in.step_turn = 0.1;
  in.avg_speed = 1.0;
  std::vector<Estimate> out;
  noisy_estimates(in, def, out);
  ASSERT_EQ(out.size(), 3u);
  const Estimate& f = out[0];
  EXPECT_EQ(f.kind, EstimateKind::Front);
  EXPECT_NEAR(f.mean.x(), 2.0 + 1.6111556436895713, 1e-9);
  EXPECT_NEAR(f.mean.y(), 1.0, 1e-12);
  EXPECT_NEAR(f.timestamp, 10.0 + 1.6111556436895713, 1e-9);  // relative_position / avg_speed
  EXPECT_EQ(f.source_track, 5);
  EXPECT_DOUBLE_EQ(f.created, 10.0);
  // Sides: radius = 0.1 / 0.101, beta = atan(-1 / 0.001).
  EXPECT_EQ(out[1].kind, EstimateKind::Side);
  EXPECT_NEAR(out[1].mean.x(), 2.0009900985148517, 1e-9);
  EXPECT_NEAR(out[1].mean.y(), 0.009901485148143596, 1e-9);
  EXPECT_NEAR(out[2].mean.x(), 1.9990099014851481, 1e-9);
  EXPECT_NEAR(out[2].mean.y(), 1.9900985148518564, 1e-9);
  EXPECT_DOUBLE_EQ(out[1].timestamp, 10.0);  // side: immediate
  // m = inf (vx unchanged): side theta = pi/4, front theta = pi/2 + pi/4 - 0.1.
  EXPECT_TRUE(out[1].cov.isApprox(rotate_covariance(base_covariance(0.3), kPi / 4), 1e-12));
  EXPECT_TRUE(f.cov.isApprox(rotate_covariance(base_covariance(0.3), 3 * kPi / 4 - 0.1), 1e-12));
}

TEST(NoisyEstimates, AlphaIsQuadrantCorrect) {
  PredictorDef def = PredictorDef::paper();  // the paper's formulas (v2 rules: predictor_v2_test)
  def.max_reaction_range_m = 0.0;  // these check the paper's formulas; the range cap has its own test
  def.enable_side = false;
  ReactionInput in;
  in.position = {0, 0};
  in.prev_position = {0.1, 0};
  in.velocity = in.prev_velocity = in.direction = {-1, 0};  // walking towards -x
  in.turn = in.step_turn = 0.3;
  in.avg_speed = 1.0;
  std::vector<Estimate> out;
  noisy_estimates(in, def, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_LT(out[0].mean.x(), -1.0);  // in front of the person, not behind
}

TEST(NoisyEstimates, AblationFlagsAndNonFiniteGuard) {
  PredictorDef def = PredictorDef::paper();  // the paper's formulas (v2 rules: predictor_v2_test)
  def.max_reaction_range_m = 0.0;  // these check the paper's formulas; the range cap has its own test
  ReactionInput in;
  in.position = {0, 0};
  in.prev_position = {-0.1, 0};
  in.velocity = in.prev_velocity = in.direction = {1, 0};
  in.turn = in.step_turn = 0.2;
  in.avg_speed = 1.0;
  std::vector<Estimate> out;
  def.enable_front = false;
  noisy_estimates(in, def, out);
  EXPECT_EQ(out.size(), 2u);
  out.clear();
  def.enable_front = true;
  def.enable_side = false;
  noisy_estimates(in, def, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, EstimateKind::Front);
  // turning angle == -epsilon: radius = d / 0 -> not finite -> no side estimates.
  out.clear();
  def.enable_side = true;
  def.enable_front = false;
  in.step_turn = -def.epsilon;
  noisy_estimates(in, def, out);
  EXPECT_TRUE(out.empty());
}

TEST(NoisyEstimates, ShapesArePositiveDefinite) {
  PredictorDef def = PredictorDef::paper();  // the paper's formulas (v2 rules: predictor_v2_test)
  def.max_reaction_range_m = 0.0;  // these check the paper's formulas; the range cap has its own test
  for (int k = 0; k < 36; ++k) {
    const double a = k * kPi / 18;
    ReactionInput in;
    in.position = {1, 1};
    in.prev_position = in.position - 0.1 * Vector2d(std::cos(a - 0.2), std::sin(a - 0.2));
    in.prev_velocity = Vector2d(std::cos(a - 0.2), std::sin(a - 0.2));
    in.velocity = in.direction = Vector2d(std::cos(a), std::sin(a));
    in.turn = in.step_turn = 0.2;
    in.avg_speed = 0.05 + 0.05 * (k % 5);
    std::vector<Estimate> out;
    noisy_estimates(in, def, out);
    ASSERT_EQ(out.size(), 3u);
    for (const Estimate& e : out) {
      EXPECT_NEAR((e.cov - e.cov.transpose()).norm(), 0.0, 1e-15);
      // A symmetric 2x2 is positive definite exactly when its corner and its determinant are.
      EXPECT_GT(e.cov(0, 0), 0.0);
      EXPECT_GT(e.cov(0, 0) * e.cov(1, 1) - e.cov(0, 1) * e.cov(1, 0), 0.0);
    }
  }
}

TEST(NoisyEstimates, ReactionRangeDropsFarFrontAndWideSideEstimates) {
  // Front distance = 0.4 / (tan(0.2) + 1e-3) = 1.964 m; side radius = 0.1 / (0.2 + 1e-3) = 0.4975 m.
  PredictorDef def = PredictorDef::paper();  // the paper's formulas (v2 rules: predictor_v2_test)
  def.obstacle_clearance_m = 0.4;
  ReactionInput in;
  in.position = {0, 0};
  in.prev_position = {-0.1, 0};
  in.velocity = in.prev_velocity = in.direction = {1, 0};
  in.turn = in.step_turn = 0.2;
  in.avg_speed = 1.0;
  std::vector<Estimate> out;
  def.max_reaction_range_m = 0.0;  // off: front + 2 sides
  noisy_estimates(in, def, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_NEAR(out[0].mean.x(), 0.4 / (std::tan(0.2) + 1e-3), 1e-9);
  out.clear();
  def.max_reaction_range_m = 1.0;  // front 1.97 m > 1 m dropped, sides 0.50 m kept
  noisy_estimates(in, def, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].kind, EstimateKind::Side);
  EXPECT_NEAR(out[0].mean.norm(), 0.1 / 0.201, 1e-9);
  out.clear();
  def.max_reaction_range_m = 0.45;  // side radius 0.4975 m > 0.45 m: everything dropped
  noisy_estimates(in, def, out);
  EXPECT_TRUE(out.empty());
  out.clear();
  def.max_reaction_range_m = 2.0;  // both within range
  noisy_estimates(in, def, out);
  EXPECT_EQ(out.size(), 3u);
}
