// Hidden recall and lead time on a scripted episode; sampling modes; percentages; quantiles; counted nouns.
#include <crowdsight/eval/batch.hpp>
#include <crowdsight/eval/counted.hpp>
#include <crowdsight/eval/metrics.hpp>
#include <crowdsight/eval/share_pct.hpp>

#include <gtest/gtest.h>

using namespace crowdsight;
using eval::PredClass;

namespace {

struct Script {
  std::vector<sim::Obstacle> obstacles;
  Script() {
    sim::Obstacle o;
    o.id = 0;
    o.shape.center = {2.0, 0.0};
    o.shape.radius = 0.3;  // surface 1.7 m from the robot: in range
    obstacles.push_back(o);
    o.id = 1;
    o.shape.center = {-2.0, 0.0};  // a second one, never seen
    obstacles.push_back(o);
  }
  // Person 0: the visible reactor at (1,1). Person 1: at (0,-2) (in range). Person 2: far away (5,5).
  sim::Frame frame(double t, bool obstacle_seen, bool p1_visible, int reacts_to_obstacle,
                   int reacts_to_person, bool reactor_visible = true) const {
    sim::Frame f;
    f.time = t;
    f.people.resize(3);
    f.people[0].position = {1.0, 1.0};
    f.people[1].position = {0.0, -2.0};
    f.people[2].position = {5.0, 5.0};
    f.people[0].reacting = reacts_to_obstacle >= 0 || reacts_to_person >= 0;
    f.people[0].reacting_to_obstacle = reacts_to_obstacle;
    f.people[0].reacting_to_person = reacts_to_person;
    f.person_visible = {reactor_visible, p1_visible, false};
    f.obstacle_seen = {obstacle_seen, false};
    return f;
  }
};

predictor::Prediction at(double x, double y, std::uint64_t id = 1) {
  predictor::Prediction p;
  p.id = id;
  p.mean = {x, y};
  p.supporting_tracks = {0};
  return p;
}

}  // namespace

TEST(EvalHiddenRecall, ScriptedEpisode) {
  Script s;
  eval::HiddenRecallTracker tr(s.obstacles, {});
  const std::vector<predictor::Prediction> none;
  const std::vector<predictor::Prediction> near_obstacle{at(1.6, 0.0)};        // 0.1 m from its surface
  const std::vector<predictor::Prediction> far_from_obstacle{at(-1.0, -1.0)};  // 0.41+ m from obstacle 1
  const std::vector<predictor::Prediction> near_p1{at(0.0, -1.5)};             // 0.3 m from person 1's disc
  // Obstacle 0 hidden from the start: reacted to at 0.1, predicted at 0.2, first seen at 0.5 -> lead 0.3 s.
  tr.observe(s.frame(0.0, false, true, -1, -1), none);
  tr.observe(s.frame(0.1, false, true, 0, -1), none);
  tr.observe(s.frame(0.2, false, true, -1, -1), near_obstacle);
  tr.observe(s.frame(0.3, false, true, -1, -1), none);
  tr.observe(s.frame(0.5, true, true, -1, -1), none);
  // Once seen, a static obstacle is known: hiding it again, reacting to it and predicting it count for
  // nothing.
  tr.observe(s.frame(0.6, false, true, 0, -1), near_obstacle);
  tr.observe(s.frame(0.8, true, true, -1, -1), none);
  // Obstacle 1 (never seen): a reaction by a person the robot does not see does not make it eligible ...
  tr.observe(s.frame(0.85, true, true, 1, -1, /*reactor_visible=*/false), none);
  // ... a visible one does; only a wrong prediction -> eligible, not recalled.
  tr.observe(s.frame(0.9, true, true, 1, -1), far_from_obstacle);
  tr.observe(s.frame(1.0, true, true, -1, -1), none);
  // Person 1 hidden from 1.1 on, reacted to, predicted, never seen again -> recalled but censored.
  // Person 2 (5,5) is out of range: reacting to it never counts.
  tr.observe(s.frame(1.1, true, false, -1, 1), near_p1);
  tr.observe(s.frame(1.2, true, false, -1, 2), none);
  tr.finish();
  const auto& st = tr.stats();
  EXPECT_EQ(st.eligible, 3);
  EXPECT_EQ(st.recalled, 2);
  EXPECT_EQ(st.censored, 1);
  ASSERT_EQ(st.lead_times.size(), 1u);
  EXPECT_NEAR(st.lead_times[0], 0.3, 1e-12);
  EXPECT_NEAR(*st.recall(), 2.0 / 3.0, 1e-12);
  EXPECT_EQ(st.eligible_obstacles, 2);
  EXPECT_EQ(st.recalled_obstacles, 1);
  EXPECT_NEAR(*st.recall_obstacles(), 0.5, 1e-12);
  EXPECT_NEAR(*st.recall_people(), 1.0, 1e-12);
}

TEST(EvalHiddenRecall, APersonIsNotRecalledByTheirOwnSwerve) {
  Script s;
  // Person 1 hidden from 0.0 on, reacted to by visible person 0 at 0.0 (eligible), sighted at 0.3.
  eval::HiddenRecallTracker own(s.obstacles, {});
  eval::HiddenRecallTracker other(s.obstacles, {});
  auto on_p1 = at(0.0, -1.9);  // inside person 1's disc
  auto by_p1 = on_p1;
  by_p1.supporting_tracks = {1};  // produced by person 1's own swerve
  auto by_both = on_p1;
  by_both.supporting_tracks = {1, 0};
  const std::vector<predictor::Prediction> self_only{by_p1, by_both};
  const std::vector<predictor::Prediction> cross{on_p1};
  for (double t : {0.0, 0.1, 0.2}) {
    own.observe(s.frame(t, true, false, -1, t == 0.0 ? 1 : -1), self_only);
    other.observe(s.frame(t, true, false, -1, t == 0.0 ? 1 : -1), t == 0.2 ? cross : self_only);
  }
  own.observe(s.frame(0.3, true, true, -1, -1), {});
  other.observe(s.frame(0.3, true, true, -1, -1), {});
  own.finish();
  other.finish();
  // Marks supported by person 1 (alone or with others) never recall person 1 ...
  EXPECT_EQ(own.stats().eligible, 1);
  EXPECT_EQ(own.stats().recalled, 0);
  // ... a mark that person 0 alone made does, at 0.2 s: lead 0.1 s.
  EXPECT_EQ(other.stats().recalled, 1);
  ASSERT_EQ(other.stats().lead_times.size(), 1u);
  EXPECT_NEAR(other.stats().lead_times[0], 0.1, 1e-12);
}

TEST(EvalHiddenRecall, NothingEligibleGivesNoRecall) {
  Script s;
  eval::HiddenRecallTracker tr(s.obstacles, {});
  tr.observe(s.frame(0.0, true, true, -1, -1), {});
  tr.finish();
  EXPECT_FALSE(tr.stats().recall().has_value());
}

TEST(EvalSampling, FirstConfirmationCountsEachObstacleOnce) {
  Script s;
  sim::Scenario sc;
  auto variants = eval::make_variants({}, false);
  ASSERT_EQ(variants.size(), 6u);
  EXPECT_EQ(variants[0].name, "full");
  EXPECT_EQ(variants[1].name, "paper");  // issue 11: the paper's pipeline beside v2, even without ablations
  EXPECT_EQ(variants[1].costmap.footprint_radius_m, 0.0);
  EXPECT_EQ(variants[2].name, "lidar_only");
  EXPECT_EQ(variants[3].name, "combined");  // full beside the LiDAR memory (eval/README.md 1)
  EXPECT_TRUE(variants[3].combined);
  EXPECT_EQ(variants[4].name, "reaction_oracle");  // the ceiling of people-as-sensors (eval/README.md 10)
  EXPECT_EQ(variants[5].name, "reaction_oracle_window");
  eval::SeedEvaluator ev(sc, s.obstacles, variants, {}, 7);
  const std::vector<predictor::Prediction> a{at(1.6, 0.0, 11)};
  const std::vector<predictor::Prediction> ab{at(1.6, 0.0, 11), at(4.0, 0.0, 12)};
  ev.score(0, s.frame(0.0, false, true, -1, -1), a);
  ev.score(0, s.frame(0.1, true, true, -1, -1), ab);
  ev.score(0, s.frame(0.2, true, true, -1, -1), ab);
  const auto r = ev.finish();
  EXPECT_EQ(r.seed, 7u);
  const auto& first = r.stats[0].table[0];
  const auto& frame = r.stats[0].table[1];
  EXPECT_EQ(first.in_range(), 1);  // id 11 once, first seen while hidden -> Unseen
  EXPECT_EQ(first.counts[3][static_cast<int>(PredClass::Unseen)], 1);
  EXPECT_EQ(first.beyond(), 1);  // id 12 at 4 m
  EXPECT_EQ(frame.in_range(), 3);
  EXPECT_EQ(frame.counts[3][static_cast<int>(PredClass::Obstacle)], 2);
  EXPECT_EQ(frame.beyond(), 2);
  EXPECT_EQ(r.records.size(), 2u + 5u);
  EXPECT_NEAR(*frame.pct(3, PredClass::Unseen) + *frame.pct(3, PredClass::Obstacle), 100.0, 1e-12);
  EXPECT_FALSE(frame.pct(0, PredClass::Agent).has_value());
}

TEST(EvalSeedFile, RoundTripAndRejectsDamage) {
  Script s;
  sim::Scenario sc;
  eval::SeedEvaluator ev(sc, s.obstacles, eval::make_variants({}, true), {}, 3);
  ev.score(0, s.frame(0.1, false, true, 0, -1), std::vector{at(1.6, 0.0, 5)});
  ev.score(0, s.frame(0.2, true, true, -1, -1), std::vector{at(1.6, 0.0, 5)});
  const auto r = ev.finish();
  const std::string text = eval::serialize_seed(r, "cfg1", {});
  const auto back = eval::parse_seed(text, "cfg1", 3, {});
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(eval::serialize_seed(*back, "cfg1", {}), text);  // byte-identical
  EXPECT_EQ(back->variants.size(), 11u);
  EXPECT_EQ(back->stats[0].recall.lead_times.size(), 1u);
  EXPECT_FALSE(eval::parse_seed(text, "cfg2", 3, {}));                             // other config
  EXPECT_FALSE(eval::parse_seed(text, "cfg1", 4, {}));                             // other seed
  EXPECT_FALSE(eval::parse_seed(text.substr(0, text.size() / 2), "cfg1", 3, {}));  // truncated
  std::string flipped = text;
  flipped[text.size() / 3] = flipped[text.size() / 3] == '1' ? '2' : '1';
  EXPECT_FALSE(eval::parse_seed(flipped, "cfg1", 3, {}));  // checksum
  EXPECT_FALSE(eval::parse_seed("", "cfg1", 3, {}));
}

TEST(EvalMetrics, Quantiles) {
  EXPECT_FALSE(eval::quantile({}, 0.5).has_value());
  EXPECT_DOUBLE_EQ(*eval::quantile({3.0, 1.0, 2.0}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(*eval::quantile({1.0, 2.0, 3.0, 4.0}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(*eval::quantile({1.0, 2.0, 3.0, 4.0}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(*eval::quantile({1.0, 2.0, 3.0, 4.0}, 1.0), 4.0);
}

TEST(SharePct, FromCountsWithTheRoundedShareOnlyAsFallback) {
  using crowdsight::eval::BandCounts;
  using crowdsight::eval::share_of_bands;
  using crowdsight::eval::share_pct;
  EXPECT_DOUBLE_EQ(*share_pct(3, 8), 37.5);
  EXPECT_FALSE(share_pct(3, 0).has_value());  // no predictions: no share (not 0 %, not NaN)
  EXPECT_FALSE(share_pct(std::nullopt, 8).has_value());
  // Bands 1 of 4 and 2 of 6 incorrect: 3 / 10 = 30 %, not the mean of the bands' shares (29.2 %).
  const std::vector<BandCounts> bands{
      {4.0, 1.0}, {6.0, 2.0}, {0.0, std::nullopt}};  // an empty band may omit k
  EXPECT_DOUBLE_EQ(*share_of_bands(bands), 30.0);
  // A band with predictions but no class count is an older summary: no share from counts at all.
  const std::vector<BandCounts> old{{4.0, 1.0}, {6.0, std::nullopt}};
  EXPECT_FALSE(share_of_bands(old).has_value());
  EXPECT_FALSE(share_of_bands({}).has_value());
  const std::vector<BandCounts> empty{{0.0, 0.0}};
  EXPECT_FALSE(share_of_bands(empty).has_value());
}

TEST(Counted, NounAgreesWithTheCount) {
  EXPECT_EQ(eval::counted(0, "seed", "seeds"), "0 seeds");
  EXPECT_EQ(eval::counted(1, "seed", "seeds"), "1 seed");
  EXPECT_EQ(eval::counted(std::size_t{2}, "directory", "directories"), "2 directories");
  EXPECT_EQ(eval::counted(std::int64_t{-1}, "pose", "poses"), "-1 poses");
  EXPECT_EQ(eval::counted(1, "more was", "more were") + " Self", "1 more was Self");
}
