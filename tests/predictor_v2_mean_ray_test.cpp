// Persistent clearing by the mean's own ray (PredictorDef::persistent_clearing_mean_ray, issue 11 / ETH):
// a prediction whose own ray is blocked before it stays, even when rays beside it (within the footprint)
// pass beyond it; one whose own ray reaches it goes, as with the footprint test.
#include <crowdsight/predictor/predictor.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace cp = crowdsight::predictor;

namespace {

constexpr int kRays = 360;  // 1 degree per ray, angle_min 0, robot at the origin with yaw 0

cp::Scan ring(float range) {
  cp::Scan s;
  s.angle_increment = 2.0 * std::numbers::pi / kRays;
  s.range_max = 3.0;
  s.ranges.assign(kRays, range);
  return s;
}

int ray_of(const Eigen::Vector2d& p) {
  const double deg = std::atan2(p.y(), p.x()) * 180.0 / std::numbers::pi;
  return ((static_cast<int>(std::lround(deg)) % kRays) + kRays) % kRays;
}

/// A person walks +x at y = 1 m and turns left from frame 10 (0.2 rad per 0.1 s) while a wall 0.8 m from the
/// robot hides everything beyond it; the predictions of frame 29 are returned in `before`, the ones left
/// after a last frame (t = 3 s, no tracks, `last_scan` or the wall) in `after`.
struct Frames {
  std::vector<cp::Prediction> before, after;
};

Frames run(bool mean_ray, const cp::Scan* last_scan) {
  cp::PredictorDef def = cp::PredictorDef::paper();
  def.persistent_clearing = true;
  def.persistent_clearing_mean_ray = mean_ray;
  cp::Predictor predictor(def);
  const cp::Scan wall = ring(0.8f);
  std::vector<cp::Track> tracks;
  for (int frame = 0; frame < 30; ++frame) {
    const double heading = frame < 10 ? 0.0 : 0.2 * (frame - 10);
    tracks = {{3, {-2.0 + 0.1 * frame, 1.0}, {std::cos(heading), std::sin(heading)}}};
    predictor.update(0.1 * frame, cp::Pose2{0.0, 0.0, 0.0}, tracks, wall);
  }
  Frames r;
  r.before = predictor.predictions();
  // No tracks in the last frame: no new estimate moves a mean before the clearing test.
  predictor.update(3.0, cp::Pose2{0.0, 0.0, 0.0}, {}, last_scan != nullptr ? *last_scan : wall);
  r.after = predictor.predictions();
  return r;
}

bool has(const std::vector<cp::Prediction>& v, std::uint64_t id) {
  for (const auto& p : v)
    if (p.id == id) return true;
  return false;
}

}  // namespace

TEST(V2MeanRay, OffInThePaperAndV2Presets) {
  EXPECT_FALSE(cp::PredictorDef{}.persistent_clearing_mean_ray);
  EXPECT_FALSE(cp::PredictorDef::paper().persistent_clearing_mean_ray);
}

TEST(V2MeanRay, RaysBesideTheMeanDoNotClearIt) {
  const Frames probe = run(false, nullptr);
  // Behind the 0.8 m wall neither test sees anything 0.9 m or farther: both runs agree up to frame 29.
  const Frames probe2 = run(true, nullptr);
  ASSERT_EQ(probe.before.size(), probe2.before.size());
  for (std::size_t i = 0; i < probe.before.size(); ++i) {
    ASSERT_EQ(probe.before[i].id, probe2.before[i].id);
    ASSERT_EQ(probe.before[i].mean, probe2.before[i].mean);
  }
  // A prediction 1-2.9 m away (behind the wall, within range).
  const cp::Prediction* target = nullptr;
  for (const auto& p : probe.before)
    if (p.mean.norm() > 1.0 && p.mean.norm() < 2.9) target = &p;
  ASSERT_NE(target, nullptr);
  const int k = ray_of(target->mean);
  // Last scan: the wall stays on the mean's ray k; rays k-1 and k+1 (1 degree off: 1.7-5.1 cm beside the
  // mean at 1-2.9 m, inside the 0.2 m footprint whose half-angle is asin(0.2 / d) >= 4 degrees) now see free
  // to 3 m, beyond d - 0.1.
  cp::Scan beside = ring(0.8f);
  beside.ranges[static_cast<std::size_t>((k + 1) % kRays)] = 3.0f;
  beside.ranges[static_cast<std::size_t>((k + kRays - 1) % kRays)] = 3.0f;
  const std::uint64_t id = target->id;
  EXPECT_FALSE(has(run(false, &beside).after, id));  // footprint test: a ray beside it is free
  EXPECT_TRUE(has(run(true, &beside).after, id));    // mean ray: its own ray ends at 0.8 m < d
  // Last scan: the mean's own ray reaches it (ends at 3 m >= d): cleared by both tests.
  cp::Scan own = ring(0.8f);
  own.ranges[static_cast<std::size_t>(k)] = 3.0f;
  EXPECT_FALSE(has(run(false, &own).after, id));
  EXPECT_FALSE(has(run(true, &own).after, id));
  // The mean's own ray ends exactly at the mean's distance: visible (a return at the mean), cleared.
  cp::Scan at = ring(0.8f);
  at.ranges[static_cast<std::size_t>(k)] = static_cast<float>(target->mean.norm()) + 1e-4f;
  EXPECT_FALSE(has(run(true, &at).after, id));
}
