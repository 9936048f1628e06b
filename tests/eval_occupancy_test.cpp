// Hand-computed cases for protocol v2: the shadow test, the location reading, the hidden-space
// occupancy metric (tiny worlds with known answers) and the seed bootstrap. eval/README.md 3, 10-13.
#include <crowdsight/eval/batch.hpp>
#include <crowdsight/eval/bootstrap.hpp>
#include <crowdsight/eval/classify.hpp>
#include <crowdsight/eval/occupancy.hpp>
#include <crowdsight/eval/shadow.hpp>

#include "eval_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace crowdsight;
using eval::CellTruth;
using eval::PredClass;

namespace {

constexpr double kPi = std::numbers::pi;

using eval::test::circle;
using eval::test::scan360;

}  // namespace

TEST(EvalShadow, BeyondTheReturnOfTheRayThroughThePoint) {
  const predictor::Pose2 robot{0, 0, 0};
  const auto s = scan360(3.0f, {{0, 1.0f}});  // ray 0 (+x) hits at 1 m, every other ray sees 3 m free
  EXPECT_EQ(eval::ray_through(robot, s, {2, 0}), 0);
  EXPECT_TRUE(eval::point_hidden(robot, s, {1.5, 0}));
  EXPECT_FALSE(eval::point_hidden(robot, s, {0.9, 0}));
  EXPECT_FALSE(eval::point_hidden(robot, s, {1.0, 0}));  // exactly at the return: visible
  EXPECT_FALSE(eval::point_hidden(robot, s, {2, 2}));    // a ray at range_max hit nothing
  EXPECT_TRUE(eval::point_hidden(robot, s, {3.1, 0}));   // beyond range
  // Bearing -0.4 deg rounds to ray 0, +359.6 deg as well (the circle closes).
  EXPECT_EQ(eval::ray_through(robot, s, {std::cos(-0.4 * kPi / 180), std::sin(-0.4 * kPi / 180)}), 0);
  EXPECT_EQ(eval::ray_through(robot, s, {std::cos(0.6 * kPi / 180), std::sin(0.6 * kPi / 180)}), 1);
  EXPECT_EQ(eval::ray_through(robot, s, {0, -1}), 270);
}

TEST(EvalShadow, UsesThePoseTheScanWasTakenFrom) {
  const predictor::Pose2 robot{1.0, 2.0, kPi / 2};  // ray 0 now looks along +y from (1, 2)
  const auto s = scan360(3.0f, {{0, 1.0f}});
  EXPECT_TRUE(eval::point_hidden(robot, s, {1.0, 3.5}));
  EXPECT_FALSE(eval::point_hidden(robot, s, {2.5, 2.0}));
}

TEST(EvalShadow, ANarrowScanSeesNothingBehindIt) {
  predictor::Scan s;
  s.angle_min = -kPi / 4;
  s.angle_increment = kPi / 180;
  s.range_max = 3.0;
  s.ranges.assign(91, 3.0f);  // -45 .. +45 deg
  const predictor::Pose2 robot{0, 0, 0};
  EXPECT_FALSE(eval::point_hidden(robot, s, {1, 0}));
  EXPECT_FALSE(eval::point_hidden(robot, s, {1, 0.99}));  // 44.7 deg
  EXPECT_TRUE(eval::point_hidden(robot, s, {-1, 0}));
  EXPECT_TRUE(eval::point_hidden(robot, s, {0, 1}));
  EXPECT_EQ(eval::ray_through(robot, s, {1, 0}), 45);
}

TEST(EvalClassifyV2, LocationReadingCountsPredictionsInTheShadow) {
  // Robot at the origin; a visible obstacle (seen) of radius 0.3 at (1.2, 0): ray 0 returns 0.9 m.
  std::vector<sim::Obstacle> obstacles{circle(0, 1.2, 0.0, 0.3)};
  sim::Frame f;
  f.lidar.scan = scan360(3.0f, {{0, 0.9f}, {359, 0.9f}, {1, 0.9f}});
  f.obstacle_seen = {true};
  predictor::Prediction p;
  p.mean = {1.6, 0.0};  // behind the obstacle, 0.1 m past its far surface
  const auto s = eval::score_prediction(f, obstacles, p, {});
  EXPECT_TRUE(s.shadow);
  EXPECT_EQ(s.cls, PredClass::Obstacle);         // strict: the nearest entity is seen
  EXPECT_EQ(s.cls_location, PredClass::Unseen);  // location: the mean lies where the LiDAR cannot see
  p.mean = {0.8, 0.0};                           // in front of it, in visible space
  const auto v = eval::score_prediction(f, obstacles, p, {});
  EXPECT_FALSE(v.shadow);
  EXPECT_EQ(v.cls_location, PredClass::Obstacle);
}

TEST(EvalOccupancy, MetricsFromCountsByHand) {
  // positives: one at score 254, one at 0; negatives: one at 254, two at 0 (band 0, 2 frames, 0.1 m cells).
  eval::OccupancyCounts c(1);
  c.n[0][1][254] = 1;
  c.n[0][2][0] = 1;
  c.n[0][0][254] = 1;
  c.n[0][0][0] = 2;
  const auto m = eval::occupancy_metrics(c, eval::OccupancySplit::All, -1, 0.1, 2);
  // AP = 1/2 * 1/2 (t=254: tp 1, fp 1) + 1/2 * 2/5 (t=0: tp 2, fp 3) = 0.45
  EXPECT_NEAR(*m.ap, 0.45, 1e-12);
  // AUROC = [1 * (0 + 0.5 * 2) + 1 * (2 + 0.5 * 1)] / (2 * 3) = 3.5 / 6
  EXPECT_NEAR(*m.auroc, 3.5 / 6, 1e-12);
  EXPECT_NEAR(*m.brier, 2.0 / 5, 1e-12);  // (0 + 1 + 1 + 0 + 0) / 5
  EXPECT_NEAR(*m.precision, 0.5, 1e-12);
  EXPECT_NEAR(*m.recall, 0.5, 1e-12);
  EXPECT_NEAR(m.false_alarm_m2, 1 * 0.01 / 2, 1e-12);
  // Splits: static = the score-254 positive only; people = the score-0 positive only.
  EXPECT_NEAR(*eval::occupancy_metrics(c, eval::OccupancySplit::Static, -1, 0.1, 2).ap, 0.5, 1e-12);
  EXPECT_NEAR(*eval::occupancy_metrics(c, eval::OccupancySplit::People, -1, 0.1, 2).ap, 0.25, 1e-12);
  // The constant prior p = 2/5: AP = p, AUROC 1/2, Brier p(1-p), marks nothing at cost 127.
  const auto p = eval::prior_metrics(c, eval::OccupancySplit::All, -1, 0.1, 2);
  EXPECT_NEAR(*p.ap, 0.4, 1e-12);
  EXPECT_NEAR(*p.auroc, 0.5, 1e-12);
  EXPECT_NEAR(*p.brier, 0.24, 1e-12);
  EXPECT_FALSE(p.precision);
  EXPECT_EQ(*p.recall, 0.0);
  // Matched budget: no threshold in [1, 254] gets the false alarms below 0.005 m^2 -> 255 (nothing).
  EXPECT_EQ(eval::matched_threshold(c, 0.004, 0.1, 2), 255);
  EXPECT_EQ(eval::matched_threshold(c, 0.005, 0.1, 2), 1);
}

TEST(EvalOccupancy, MatchedRecallInterpolatesBetweenOperatingPointsByHand) {
  // Free cells: 2 at score 254, 2 at 200; one positive at 254. 1 frame, 0.1 m cells (0.01 m^2 each):
  // FA(255) = 0, FA(201..254) = 0.02, FA(1..200) = 0.04 m^2 per frame.
  eval::OccupancyCounts c(1);
  c.n[0][0][254] = 2;
  c.n[0][0][200] = 2;
  c.n[0][1][254] = 1;
  const std::vector<std::uint8_t> peaks{254, 254, 200, 0};
  const std::vector<char> obstacle{1, 0, 1, 0};
  // Budget 0.01: only "nothing" (t = 255) fits; the randomized point mixes in t = 254 with probability
  // (0.01 - 0) / (0.02 - 0) = 0.5: expected recall (0 + 0.5 * 2) / 4 = 0.25 (was 0: ties punished).
  auto p = eval::matched_point(c, 0.01, 0.1, 1);
  EXPECT_EQ(p.threshold, 255);
  EXPECT_NEAR(p.mix, 0.5, 1e-12);
  EXPECT_NEAR(*eval::matched_recall(peaks, {}, p), 0.25, 1e-12);
  EXPECT_NEAR(*eval::matched_recall(peaks, obstacle, p), 0.25, 1e-12);  // (0.5 + 0) / 2
  // Budget 0.03: t = 201 (FA 0.02), mix (0.03 - 0.02) / (0.04 - 0.02) = 0.5 of the score-200 level:
  // (2 + 0.5) / 4 = 0.625; obstacles (1 + 0.5) / 2 = 0.75. The expected area is the budget.
  p = eval::matched_point(c, 0.03, 0.1, 1);
  EXPECT_EQ(p.threshold, 201);
  EXPECT_NEAR(p.mix, 0.5, 1e-12);
  EXPECT_NEAR(*eval::matched_recall(peaks, {}, p), 0.625, 1e-12);
  EXPECT_NEAR(*eval::matched_recall(peaks, obstacle, p), 0.75, 1e-12);
  EXPECT_NEAR(eval::false_alarm_area(c, p.threshold, 0.1, 1) +
                  p.mix * (eval::false_alarm_area(c, p.threshold - 1, 0.1, 1) -
                           eval::false_alarm_area(c, p.threshold, 0.1, 1)),
              0.03, 1e-12);
  // Budget exactly on an operating point (0.02): no mixing, recall 2 / 4.
  p = eval::matched_point(c, 0.02, 0.1, 1);
  EXPECT_EQ(p.threshold, 201);
  EXPECT_EQ(p.mix, 0.0);
  EXPECT_NEAR(*eval::matched_recall(peaks, {}, p), 0.5, 1e-12);
  // Budget above every operating point: t = 1, nothing to mix (score 0 is "no mark"), 3 / 4.
  p = eval::matched_point(c, 0.05, 0.1, 1);
  EXPECT_EQ(p.threshold, 1);
  EXPECT_EQ(p.mix, 0.0);
  EXPECT_NEAR(*eval::matched_recall(peaks, {}, p), 0.75, 1e-12);
  EXPECT_FALSE(eval::matched_recall(peaks, std::vector<char>{0, 0, 0, 0}, p));
}

TEST(EvalOccupancy, PerfectAndInvertedScorers) {
  eval::OccupancyCounts c(1);
  c.n[0][1][200] = 3;
  c.n[0][0][10] = 7;
  EXPECT_NEAR(*eval::occupancy_metrics(c, eval::OccupancySplit::All, -1, 0.1, 1).ap, 1.0, 1e-12);
  EXPECT_NEAR(*eval::occupancy_metrics(c, eval::OccupancySplit::All, -1, 0.1, 1).auroc, 1.0, 1e-12);
  eval::OccupancyCounts d(1);
  d.n[0][1][10] = 3;
  d.n[0][0][200] = 7;
  EXPECT_NEAR(*eval::occupancy_metrics(d, eval::OccupancySplit::All, -1, 0.1, 1).auroc, 0.0, 1e-12);
  // Inverted: the positives come last, at the base rate 3/10.
  EXPECT_NEAR(*eval::occupancy_metrics(d, eval::OccupancySplit::All, -1, 0.1, 1).ap, 0.3, 1e-12);
}

TEST(EvalOccupancy, HiddenGridOnATinyWorld) {
  // Range 1 m, 0.5 m cells: the window spans cells -2..2 in x and y (origin -1, 5 x 5). Cell centres
  // within 1 m: the 4 inner ones (0.354 m) and 8 at 0.791 m. Every ray returns 0.5 m, so the 8 outer
  // cells are hidden, the 4 inner ones visible.
  eval::EvalDef def;
  def.max_range = 1.0;
  def.cell = 0.5;
  def.band_width = 0.5;
  std::vector<sim::Obstacle> obstacles{circle(0, 0.75, 0.25, 0.1), circle(1, -0.25, 0.75, 0.1)};
  sim::Frame f;
  f.lidar.scan = scan360(0.5f, {}, 1.0);
  f.obstacle_seen = {false, true};  // obstacle 1 is seen: its cell is known, left out
  sim::PersonState ps;
  ps.position = {-0.75, -0.25};
  f.people = {ps};
  f.person_visible = {false};
  eval::HiddenGrid g(def);
  g.build(f, obstacles);
  EXPECT_EQ(g.window().width, 5);
  EXPECT_DOUBLE_EQ(g.window().origin_x, -1.0);
  ASSERT_EQ(g.cells().size(), 7u);  // 8 hidden, minus the seen obstacle's cell
  int statics = 0, people = 0, free = 0;
  for (const auto& c : g.cells()) {
    EXPECT_EQ(c.band, 1);
    statics += c.truth == CellTruth::Static;
    people += c.truth == CellTruth::Person;
    free += c.truth == CellTruth::Free;
  }
  EXPECT_EQ(statics, 1);
  EXPECT_EQ(people, 1);
  EXPECT_EQ(free, 5);
  // A sharp prediction on the hidden obstacle: the costmap marks its cell lethal.
  predictor::Prediction p;
  p.mean = {0.75, 0.25};
  p.cov = Eigen::Matrix2d::Identity() * 0.01;
  p.cost = 1.0;
  predictor::Costmap map;
  predictor::CostmapDef window = g.window();
  window.support_confidence = false;  // full cost: this test is about the grid, not the confidence law
  predictor::rasterize_into(std::vector{p}, window, map);
  eval::OccupancyCounts counts(eval::band_count(def));
  g.accumulate(map.cells, counts);
  EXPECT_EQ(counts.n[1][1][254], 1);
  EXPECT_EQ(counts.n[1][2][0], 1);
  EXPECT_EQ(g.peak(map.cells, f, obstacles, {eval::EntityKind::Obstacle, 0}), 254);
  EXPECT_EQ(g.peak(map.cells, f, obstacles, {eval::EntityKind::Person, 0}), 0);
}

TEST(EvalBootstrap, HandCheckedIntervals) {
  // A constant metric has a zero-width interval.
  const auto c = eval::bootstrap_ci(10, [](std::span<const int>) { return std::optional<double>(3.0); });
  ASSERT_TRUE(c);
  EXPECT_EQ((*c)[0], 3.0);
  EXPECT_EQ((*c)[1], 3.0);
  // Two seeds with values 0 and 1, metric = weighted mean: replicate means are 0, 0.5 or 1, each
  // extreme with probability 1/4, so the 2.5 % and 97.5 % quantiles are 0 and 1.
  auto mean = [](std::span<const int> w) { return std::optional<double>(w[1] / 2.0); };
  const auto m = eval::bootstrap_ci(2, mean);
  ASSERT_TRUE(m);
  EXPECT_EQ((*m)[0], 0.0);
  EXPECT_EQ((*m)[1], 1.0);
  // Weights always sum to the number of seeds; the same seed gives the same interval.
  eval::bootstrap_ci(7, [](std::span<const int> w) {
    int n = 0;
    for (int x : w) n += x;
    EXPECT_EQ(n, 7);
    return std::optional<double>(0.0);
  });
  auto frac = [](std::span<const int> w) { return std::optional<double>(w[0] / 20.0); };
  EXPECT_EQ(eval::bootstrap_ci(20, frac), eval::bootstrap_ci(20, frac));
  // Undefined in most replicates -> no interval.
  EXPECT_FALSE(eval::bootstrap_ci(3, [](std::span<const int>) { return std::optional<double>(); }));
}

TEST(EvalOccupancy, PeakCountsOnlyEvaluatedCells) {
  // The tiny world of HiddenGridOnATinyWorld. The inner cell (0.25, 0.25) is visible, and its centre is
  // 0.4 m from hidden obstacle 0's surface: a mark there costs no false-alarm budget (only evaluated
  // cells are counted), so it must not count as covering the hidden obstacle either (README 11).
  eval::EvalDef def;
  def.max_range = 1.0;
  def.cell = 0.5;
  def.band_width = 0.5;
  std::vector<sim::Obstacle> obstacles{circle(0, 0.75, 0.25, 0.1)};
  sim::Frame f;
  f.lidar.scan = scan360(0.5f, {}, 1.0);
  f.obstacle_seen = {false};
  eval::HiddenGrid g(def);
  g.build(f, obstacles);
  std::vector<std::uint8_t> scores(25, 0);
  scores[2 * 5 + 2] = 200;  // row 2 (y 0.25), column 2 (x 0.25): visible
  EXPECT_EQ(g.peak(scores, f, obstacles, {eval::EntityKind::Obstacle, 0}), 0);
  scores[2 * 5 + 3] = 90;  // column 3 (x 0.75): the hidden obstacle's own cell
  EXPECT_EQ(g.peak(scores, f, obstacles, {eval::EntityKind::Obstacle, 0}), 90);
}

TEST(EvalOccupancy, CombinedIsTheCellMaxOfPredictorAndMemory) {
  std::vector<std::uint8_t> out;
  eval::combine_scores(std::vector<std::uint8_t>{0, 200, 10, 0}, std::vector<std::uint8_t>{50, 100, 254, 0},
                       out);
  EXPECT_EQ(out, (std::vector<std::uint8_t>{50, 200, 254, 0}));
  EXPECT_THROW(eval::combine_scores(std::vector<std::uint8_t>{1}, std::vector<std::uint8_t>{1, 2}, out),
               std::invalid_argument);

  // Two frames of the tiny world (1 m range, 0.5 m cells, 8 hidden outer cells when every ray returns
  // 0.5 m). A hidden static obstacle o0 sits in the outer cell (-0.75, -0.25) throughout.
  // Frame 0 (t = 0): ray 18 (18 deg) returns 0.79 m on person p0 at (0.75, 0.25), who is tracked, so
  //   their cell is known and left out: 7 evaluated cells, o0's positive and 6 free, all scored 0 by
  //   every variant (the memory's hit falls in p0's cell; the predictor has no tracks, no output).
  // Frame 1 (t = 1 s): every ray returns 0.5 m; p0 has not moved and is now hidden. 8 evaluated cells:
  //   o0 (static), p0 (person), 6 free. The full predictor is handed one sharp prediction on o0 (its
  //   cell 254); the memory still holds p0's cell, last hit 1 s ago: round(254 (1 - 1/5)) = 203.
  eval::EvalDef def;
  def.max_range = 1.0;
  def.cell = 0.5;
  def.band_width = 0.5;
  sim::Scenario sc;
  std::vector<sim::Obstacle> obstacles{circle(0, -0.75, -0.25, 0.1)};
  auto variants = eval::make_variants({}, false);
  variants[0].costmap.error_sigma_m = 0.0;         // keep the sharp prediction inside its cell
  variants[0].costmap.support_confidence = false;  // and at full cost (lethal)
  const std::size_t lidar = 2, comb = 3;
  ASSERT_EQ(variants[comb].name, "combined");
  ASSERT_EQ(variants[lidar].name, "lidar_only");
  eval::SeedEvaluator ev(sc, obstacles, variants, def, 0);
  sim::PersonState ps;
  ps.position = {0.75, 0.25};
  sim::Frame f0;
  f0.index = 0;
  f0.time = 0.0;
  f0.lidar.scan = scan360(0.5f, {{18, 0.79f}}, 1.0);
  f0.people = {ps};
  f0.person_visible = {true};
  f0.obstacle_seen = {false};
  ev.add_frame(f0);
  sim::Frame f1 = f0;
  f1.index = 1;
  f1.time = 1.0;
  f1.lidar.scan = scan360(0.5f, {}, 1.0);
  f1.person_visible = {false};
  predictor::Prediction p;
  p.id = 1;
  p.mean = {-0.75, -0.25};
  p.cov = Eigen::Matrix2d::Identity() * 0.0025;  // 5 cm: the neighbouring cells are beyond 3 sigma
  p.cost = 1.0;
  const std::vector<predictor::Prediction> full{p};
  for (std::size_t v = 0; v < variants.size(); ++v)
    ev.score(v, f1, v == 0 ? full : std::vector<predictor::Prediction>{});
  const auto r = ev.finish();
  auto total = [&](std::size_t v, int truth, int s) {
    std::int64_t n = 0;
    for (const auto& band : r.stats[v].occupancy.n)
      n += band[static_cast<std::size_t>(truth)][static_cast<std::size_t>(s)];
    return n;
  };
  // full: o0 at 254 in frame 1, o0 (frame 0) and p0 at 0, 12 free at 0.
  EXPECT_EQ(total(0, 1, 254), 1);
  EXPECT_EQ(total(lidar, 2, 203), 1);
  EXPECT_EQ(total(comb, 1, 254), 1);
  EXPECT_EQ(total(comb, 2, 203), 1);
  EXPECT_EQ(total(comb, 1, 0), 1);
  EXPECT_EQ(total(comb, 0, 0), 12);
  auto ap = [&](std::size_t v) {
    return *eval::occupancy_metrics(r.stats[v].occupancy, eval::OccupancySplit::All, -1, 0.5, 2).ap;
  };
  // P = 3, N = 12. full: 1/3 * 1 (t = 254) + 2/3 * 3/15 (t = 0) = 7/15; lidar_only the same with its hit
  // at 203; combined: 1/3 * 1 + 1/3 * 1 (t = 203: 2 tp, 0 fp) + 1/3 * 3/15 = 11/15.
  EXPECT_NEAR(ap(0), 7.0 / 15, 1e-12);
  EXPECT_NEAR(ap(lidar), 7.0 / 15, 1e-12);
  EXPECT_NEAR(ap(comb), 11.0 / 15, 1e-12);
}
