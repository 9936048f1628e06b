// The predictor under a moving robot (issue 12): predictions live in the world frame, whatever the robot
// does, and each frame's clearing uses that frame's scan with the pose it was taken at.
#include <crowdsight/predictor/predictor.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "predictor_test_util.hpp"

using namespace crowdsight::predictor;
using Eigen::Vector2d;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const Vector2d kObstacle(0.0, 0.0);

/// Runs the swerving walker past kObstacle; pose(k) and scan(k, pose) give frame k's robot pose and scan.
/// Returns every frame's predictions; `nearest_kept` = the smallest distance from kObstacle of an estimate
/// that survived clearing in any frame.
template <class PoseFn, class ScanFn>
std::vector<std::vector<Prediction>> run(Predictor& pr, PoseFn pose, ScanFn scan,
                                         double* nearest_kept = nullptr) {
  const auto frames = testutil::swerving_walker({-4.0, 0.2}, kObstacle, 1.0, 8.0);
  double best = std::numeric_limits<double>::infinity();
  std::vector<std::vector<Prediction>> out;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const auto& f = frames[k];
    const Track t{3, f.position, f.velocity};
    const Pose2 p = pose(static_cast<int>(k));
    out.push_back(pr.update(f.time, p, std::span<const Track>(&t, 1), scan(static_cast<int>(k), p)));
    for (const Estimate& e : pr.diagnostics().kept) best = std::min(best, (e.mean - kObstacle).norm());
  }
  if (nearest_kept) *nearest_kept = best;
  return out;
}

/// A scan blocked 5 cm from the robot in every direction except, when `free_bearing` is finite, a
/// +-15 deg sector around that robot-frame bearing, which sees nothing up to range_max.
Scan scan_free_towards(double free_bearing, double range_max = 6.0) {
  Scan s = testutil::uniform_scan(360, 0.05, range_max);
  if (std::isfinite(free_bearing)) {
    for (double shift : {-2 * std::numbers::pi, 0.0, 2 * std::numbers::pi})
      testutil::set_rays(s, free_bearing + shift - 15 * kDeg, free_bearing + shift + 15 * kDeg, range_max);
  }
  return s;
}

double bearing_to_obstacle(const Pose2& p) {
  const double b = std::atan2(kObstacle.y() - p.y, kObstacle.x() - p.x) - p.yaw;
  return std::atan2(std::sin(b), std::cos(b));  // wrapped to (-pi, pi]
}

}  // namespace

TEST(PredictorMotion, PredictionsStayPutInTheWorldFrameWhileTheRobotMovesAndTurns) {
  // With every ray blocked right at the robot nothing is ever cleared, so the robot's pose must not
  // matter at all: the same walker gives the same world-frame predictions for a parked robot and for one
  // that drives 1 m sideways while spinning through more than a full turn.
  const double no_free = std::numeric_limits<double>::infinity();
  Predictor parked, moving;
  const auto a = run(
      parked,
      [](int) {
        return Pose2{0.0, -1.5, 0.0};
      },
      [&](int, const Pose2&) { return scan_free_towards(no_free); });
  const auto b = run(
      moving,
      [](int k) {
        return Pose2{-0.5 + 0.0125 * k, -1.5, 0.1 * k};
      },
      [&](int, const Pose2&) { return scan_free_towards(no_free); });
  ASSERT_EQ(a.size(), b.size());
  std::size_t total = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].size(), b[k].size()) << "frame " << k;
    total += a[k].size();
    for (std::size_t i = 0; i < a[k].size(); ++i) {
      EXPECT_EQ(a[k][i].mean, b[k][i].mean);
      EXPECT_EQ(a[k][i].cov, b[k][i].cov);
      EXPECT_EQ(a[k][i].fused_count, b[k][i].fused_count);
      EXPECT_EQ(a[k][i].cost, b[k][i].cost);
    }
  }
  EXPECT_GT(total, 0u);
}

TEST(PredictorMotion, ClearingUsesTheScanOfThePoseItWasTakenAt) {
  // The robot spins 0.5 rad per frame 2.2 m from the hidden obstacle. Each scan sees free space only
  // towards the obstacle *from the pose it was taken at*: the predictor, pairing each scan with that
  // pose, clears everything near the obstacle.
  auto pose = [](int k) { return Pose2{0.0, -2.2, 0.5 * k}; };
  // The paper preset: v2's persistent clearing would also clear with later scans and blur the contrast.
  Predictor matched(PredictorDef::paper());
  double near_matched = 0;
  run(
      matched, pose, [](int, const Pose2& p) { return scan_free_towards(bearing_to_obstacle(p)); },
      &near_matched);
  EXPECT_GT(near_matched, 0.5) << "an estimate next to the obstacle survived a scan that sees it free";
  // The same scans paired with the previous frame's pose (a one-frame lag: the free sector points
  // 29 deg away from the obstacle) do not clear it: estimates next to the obstacle survive.
  Predictor lagged(PredictorDef::paper());
  double near_lagged = 0;
  run(
      lagged, pose, [&](int k, const Pose2&) { return scan_free_towards(bearing_to_obstacle(pose(k - 1))); },
      &near_lagged);
  EXPECT_LT(near_lagged, 0.3);
}
