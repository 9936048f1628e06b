// v2 (issue 11, self-explained estimates): a fused obstacle whose mean lies inside the footprint of one of
// its own supporters, tracked this frame, is dropped (PredictorDef::explain_supporter_overlap): the person
// who revealed it stands where it would be. Another person standing there does not drop it.
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/predictor/visible_space.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "predictor_test_util.hpp"

namespace cp = crowdsight::predictor;
using Eigen::Vector2d;

namespace {

cp::Prediction supported_by(std::vector<int> ids, Vector2d mean) {
  cp::Prediction p;
  p.mean = mean;
  p.supporting_tracks = std::move(ids);
  return p;
}

/// Robot 2.2 m below the origin, a wall 1.2 m ahead of it over bearings 70..110 deg hides the origin;
/// everything else is free to the 3 m range (as in predictor_pipeline_test).
cp::Scan occluded_scan() {
  cp::Scan s = cp::testutil::uniform_scan(360, 3.0);
  cp::testutil::set_rays(s, 70 * std::numbers::pi / 180, 110 * std::numbers::pi / 180, 1.2);
  return s;
}

}  // namespace

TEST(V2SupporterOverlap, SupporterWithinIsOneOfItsOwnTrackedSupportersInsideTheRadius) {
  const std::vector<cp::Track> tracks = {{3, {0.0, 0.0}, {1.0, 0.0}}, {5, {1.0, 0.0}, {1.0, 0.0}}};
  cp::VisibleSpace vis;
  vis.build(cp::testutil::uniform_scan(360, 3.0), cp::Pose2{}, tracks);
  EXPECT_TRUE(vis.supporter_within(supported_by({3}, {0.19, 0.0}), 0.2));  // 0.19 < 0.2
  EXPECT_FALSE(vis.supporter_within(supported_by({3}, {0.0, 0.2}), 0.2));  // 0.2 is not closer than 0.2
  EXPECT_FALSE(
      vis.supporter_within(supported_by({5}, {0.1, 0.0}), 0.2));  // 5 is 0.9 m away; 3 is no supporter
  EXPECT_FALSE(vis.supporter_within(supported_by({4}, {0.0, 0.0}), 0.2));       // 4 is not tracked
  EXPECT_TRUE(vis.supporter_within(supported_by({1, 2, 5}, {0.9, 0.1}), 0.2));  // 5 at 0.14 m
  EXPECT_FALSE(vis.supporter_within(supported_by({}, {0.0, 0.0}), 0.2));        // no supporter
  EXPECT_FALSE(vis.supporter_within(supported_by({3}, {0.0, 0.0}), 0.0));       // radius 0: nothing inside
  cp::VisibleSpace none;
  none.build(cp::testutil::uniform_scan(360, 3.0), cp::Pose2{}, {});
  EXPECT_FALSE(none.supporter_within(supported_by({3}, {0.0, 0.0}), 0.2));
}

TEST(V2SupporterOverlap, DroppedWhenItsSupporterStandsOnItNotWhenSomeoneElseDoes) {
  const cp::Scan scan = occluded_scan();
  const cp::Pose2 robot{0.0, -2.2, 0.0};
  cp::PredictorDef def;  // v2
  ASSERT_TRUE(def.explain_supporter_overlap);
  ASSERT_EQ(cp::PredictorDef::paper().explain_supporter_overlap, false);
  cp::Predictor p(def);
  // Person 7 walks past a hidden point at the origin (0.35 m beside their path) behind the wall; at 4.5 s
  // they are past it and their front obstacle near it is held (it goes a window after its support).
  double t = 0.0;
  for (const auto& f : cp::testutil::swerving_walker({-4.0, 0.35}, {0.0, 0.0}, 1.0, 4.5)) {
    t = f.time;
    const cp::Track tr{7, f.position, f.velocity};
    p.update(t, robot, std::span<const cp::Track>(&tr, 1), scan);
  }
  ASSERT_FALSE(p.candidates().empty());
  const cp::Prediction first = p.candidates().front();
  ASSERT_EQ(first.supporting_tracks, std::vector<int>{7});
  // By hand: person 7 standing at q drops exactly the held obstacles of theirs closer than 0.2 m to q.
  const auto expected_drops = [&](const Vector2d& q) {
    return std::count_if(p.candidates().begin(), p.candidates().end(), [&](const cp::Prediction& c) {
      return std::binary_search(c.supporting_tracks.begin(), c.supporting_tracks.end(), 7) &&
             (c.mean - q).norm() < def.explain_person_radius_m;
    });
  };
  const auto stand = [&](int id, const Vector2d& q) {
    t += 0.1;
    const cp::Track tr{id, q, {0.0, 0.0}};  // standing: never triggers, so nothing new is fused
    p.update(t, robot, std::span<const cp::Track>(&tr, 1), scan);
  };
  // Someone else (id 9) stands on it: nothing is dropped for that.
  const std::size_t held = p.candidates().size();
  stand(9, first.mean);
  EXPECT_EQ(p.diagnostics().stages.supporter_overlap, 0);
  ASSERT_EQ(p.candidates().size(), held);
  // Person 7 stands 0.21 m from it: outside their footprint (explain_person_radius_m = 0.2), so it stays.
  const Vector2d beside = first.mean + Vector2d(0.0, 0.21);
  const auto near_beside = expected_drops(beside);
  stand(7, beside);
  EXPECT_EQ(p.diagnostics().stages.supporter_overlap, near_beside);
  EXPECT_EQ(p.candidates().size(), held - static_cast<std::size_t>(near_beside));
  ASSERT_TRUE(std::any_of(p.candidates().begin(), p.candidates().end(),
                          [&](const cp::Prediction& c) { return c.id == first.id; }));
  // Person 7 stands on it: it goes, with every other obstacle of theirs within 0.2 m of them.
  const std::size_t before = p.candidates().size();
  const auto near_on = expected_drops(first.mean);
  ASSERT_GE(near_on, 1);
  stand(7, first.mean);
  EXPECT_EQ(p.diagnostics().stages.supporter_overlap, near_on);
  EXPECT_EQ(p.candidates().size(), before - static_cast<std::size_t>(near_on));
  for (const auto& c : p.candidates()) {
    EXPECT_NE(c.id, first.id);
    EXPECT_GE((c.mean - first.mean).norm(), def.explain_person_radius_m);
  }
}
