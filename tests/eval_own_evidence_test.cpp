// Hand-computed cases for the own-evidence rule of the hidden-space metric (eval/README.md section 10):
// a hidden person's cells, and their matched-recall peak (section 11), are scored without the obstacles
// their own swerve supports and without the LiDAR memory's cells their own returns last hit.
#include <crowdsight/eval/baseline.hpp>
#include <crowdsight/eval/batch.hpp>
#include <crowdsight/eval/metrics.hpp>
#include <crowdsight/eval/occupancy.hpp>

#include "eval_test_util.hpp"

#include <gtest/gtest.h>

#include <span>
#include <utility>
#include <vector>

using namespace crowdsight;

namespace {

/// Range 1 m: rays returning 1.0 hit nothing.
predictor::Scan scan360(float r, std::vector<std::pair<int, float>> rays = {}) {
  return eval::test::scan360(r, std::move(rays), 1.0);
}

/// The tiny world of eval_occupancy_test: range 1 m, 0.5 m cells, window origin (-1, -1), 5 x 5 cells;
/// with every ray returning 0.5 m the 8 outer cells within range (centres 0.79 m away) are hidden.
eval::EvalDef tiny_def() {
  eval::EvalDef def;
  def.max_range = 1.0;
  def.cell = 0.5;
  def.band_width = 0.5;
  return def;
}

sim::PersonState person_at(double x, double y) {
  sim::PersonState p;
  p.position = {x, y};
  return p;
}

// Window indices (row * 5 + column) of three hidden outer cells.
constexpr std::size_t kEast = 2 * 5 + 3;   // centre (0.75, 0.25)
constexpr std::size_t kWest = 1 * 5 + 0;   // centre (-0.75, -0.25)
constexpr std::size_t kSouth = 0 * 5 + 2;  // centre (0.25, -0.75)

}  // namespace

TEST(EvalOwnEvidence, APersonCellTakesTheMaxOverThePeopleCoveringItOfTheirOwnExcludedScore) {
  const eval::EvalDef def = tiny_def();
  sim::Frame f;
  f.lidar.scan = scan360(0.5f);
  // p0 east, p1 west, p2 south: each person_radius (0.2 m) disc holds exactly its cell's centre.
  f.people = {person_at(0.75, 0.25), person_at(-0.75, -0.25), person_at(0.25, -0.75)};
  f.person_visible = {false, false, false};
  eval::HiddenGrid g(def);
  g.build(f, {});
  const std::vector<std::uint8_t> scores(25, 100);
  std::vector<eval::PersonScores> own{{.person = 0, .scores = std::vector<std::uint8_t>(25, 30)},
                                      {.person = 1, .scores = std::vector<std::uint8_t>(25, 60)}};
  std::vector<std::uint8_t> out;
  g.exclude_own(scores, f, own, out);
  ASSERT_EQ(out.size(), 25u);
  EXPECT_EQ(out[kEast], 30);    // p0's cell: p0's own-excluded score
  EXPECT_EQ(out[kWest], 60);    // p1's cell: p1's
  EXPECT_EQ(out[kSouth], 100);  // p2 has no own evidence: the variant's score
  int untouched = 0;
  for (std::size_t i = 0; i < out.size(); ++i) untouched += out[i] == 100;
  EXPECT_EQ(untouched, 23);  // free, visible and out-of-range cells keep the score
  EXPECT_EQ(eval::find_person(own, 1), &own[1]);
  EXPECT_EQ(eval::find_person(own, 2), nullptr);

  // p3 at (0.8, 0.25) shares p0's cell (its centre is 0.05 m from p3): without own evidence of p3 the
  // cell is credited at the variant's score, max(30, 100); with p3's own-excluded 70, max(30, 70).
  f.people.push_back(person_at(0.8, 0.25));
  f.person_visible.push_back(false);
  g.build(f, {});
  g.exclude_own(scores, f, own, out);
  EXPECT_EQ(out[kEast], 100);
  own.push_back({.person = 3, .scores = std::vector<std::uint8_t>(25, 70)});
  g.exclude_own(scores, f, own, out);
  EXPECT_EQ(out[kEast], 70);
  g.exclude_own(scores, f, {}, out);  // nothing excluded: the scores themselves
  EXPECT_EQ(out, scores);
}

TEST(EvalOwnEvidence, TheMemoryForgetsOnlyThePersonItsLastEndpointHit) {
  sim::Scenario sc;  // default bounds
  eval::LidarMemoryBaseline memory(sc.bounds, 1.0);
  predictor::Pose2 robot{0, 0, 0};
  // Ray 18 returns 0.79 m on person 5; every other ray sees 1 m of free space (range_max: no return).
  const auto scan = scan360(1.0f, {{18, 0.79f}});
  std::vector<sim::RayHit> hits(360);
  hits[18] = {sim::HitKind::Person, 5};
  // The remembered cell the return fell in carries person 5 as its evidence (Self and hidden recall,
  // eval/README.md sections 3-4); it is the only remembered cell.
  auto supporters = [&](const std::vector<predictor::Prediction>& preds) {
    EXPECT_EQ(preds.size(), 1u);
    return preds.empty() ? std::vector<int>{-2} : preds.front().supporting_tracks;
  };
  EXPECT_EQ(supporters(memory.update(0.0, robot, scan, hits)), std::vector<int>{5});
  predictor::CostmapDef w;
  w.resolution = 0.5;
  w.origin_x = -1;
  w.origin_y = -1;
  w.width = 5;
  w.height = 5;
  std::vector<std::uint8_t> s, other, mine;
  memory.scores(w, 0.0, s);  // at the scan's own time: age 0, freshness 254 (a planner's layer)
  EXPECT_EQ(s[kEast], 254);
  memory.scores(w, 0.0, s, -1, true);  // past returns only (the hidden-space score): the current one is not
  EXPECT_EQ(s[kEast], 0);
  memory.scores(w, 1.0, s, -1, true);  // 1 s later: round(254 (1 - 1/5)) = 203, past_only or not
  EXPECT_EQ(s[kEast], 203);
  memory.scores(w, 1.0, s);
  EXPECT_EQ(s[kEast], 203);
  memory.scores(w, 1.0, other, 4);  // another person's evidence excluded: the same
  EXPECT_EQ(other, s);
  memory.scores(w, 1.0, mine, 5);  // person 5's own returns excluded: nothing left
  EXPECT_EQ(mine[kEast], 0);
  // A later endpoint on a static obstacle in the same cell relabels it: it is no longer person 5's.
  hits[18] = {sim::HitKind::Obstacle, 0};
  EXPECT_EQ(supporters(memory.update(1.0, robot, scan, hits)), std::vector<int>{});
  memory.scores(w, 1.0, mine, 5);
  EXPECT_EQ(mine[kEast], 254);
}

namespace {

/// Two frames of the tiny world. Frame 0 (t = 0): person p0 at (0.75, 0.25) is tracked and ray 18 returns
/// 0.79 m on them (labelled p0 when `label_hits`). Frame 1 (t = 1 s): every ray returns 0.5 m; p0 has not
/// moved and is hidden; p1, tracked at (0.25, 0.25), is reacting to p0 (so p0's hidden interval is
/// eligible, section 4). The full predictor is handed one sharp prediction on p0's cell supported by
/// `supporter`; the memory still holds p0's cell from frame 0 (score 203).
eval::SeedResult two_frames(int supporter, bool label_hits, const std::vector<eval::Variant>& extra = {}) {
  const eval::EvalDef def = tiny_def();
  sim::Scenario sc;
  auto variants = eval::make_variants({}, false);
  variants.insert(variants.end(), extra.begin(), extra.end());
  variants[0].costmap.error_sigma_m = 0.0;         // keep the sharp prediction inside its cell
  variants[0].costmap.support_confidence = false;  // and at full cost (lethal)
  eval::SeedEvaluator ev(sc, {}, variants, def, 0);
  sim::Frame f0;
  f0.index = 0;
  f0.time = 0.0;
  f0.lidar.scan = scan360(0.5f, {{18, 0.79f}});
  f0.lidar.hits.assign(360, {});
  if (label_hits) f0.lidar.hits[18] = {sim::HitKind::Person, 0};
  f0.people = {person_at(0.75, 0.25), person_at(0.25, 0.25)};
  f0.person_visible = {true, true};
  ev.add_frame(f0);
  sim::Frame f1 = f0;
  f1.index = 1;
  f1.time = 1.0;
  f1.lidar.scan = scan360(0.5f);
  f1.lidar.hits.assign(360, {});
  f1.person_visible = {false, true};
  f1.people[1].reacting = true;
  f1.people[1].reacting_to_person = 0;
  predictor::Prediction p;
  p.id = 1;
  p.mean = {0.75, 0.25};
  p.cov = Eigen::Matrix2d::Identity() * 0.0025;  // 5 cm: the neighbouring cells are beyond 3 sigma
  p.cost = 1.0;
  p.supporting_tracks = {supporter};
  const std::vector<predictor::Prediction> full{p};
  for (std::size_t v = 0; v < variants.size(); ++v)
    ev.score(v, f1, v == 0 ? full : std::vector<predictor::Prediction>{});
  return ev.finish();
}

std::int64_t count(const eval::SeedResult& r, std::size_t v, eval::CellTruth truth, int s) {
  std::int64_t n = 0;
  for (const auto& band : r.stats[v].occupancy.n)
    n += band[static_cast<std::size_t>(truth)][static_cast<std::size_t>(s)];
  return n;
}

}  // namespace

TEST(EvalOwnEvidence, AHiddenPersonIsNotFoundByTheirOwnSwerveOrTheMemorysTrailOfThem) {
  const std::size_t full = 0, lidar = 2, comb = 3;
  const auto names = eval::make_variants({}, false);
  ASSERT_EQ(names[lidar].name, "lidar_only");
  ASSERT_EQ(names[comb].name, "combined");
  using eval::CellTruth;
  // Another person's swerve (p1) put the mark on p0, and the memory's return was not p0's (unlabelled):
  // p0's one hidden cell is credited by every variant, and p0's interval peaks at those scores.
  const auto credited = two_frames(1, false);
  EXPECT_EQ(count(credited, full, CellTruth::Person, 254), 1);
  EXPECT_EQ(count(credited, lidar, CellTruth::Person, 203), 1);
  EXPECT_EQ(count(credited, comb, CellTruth::Person, 254), 1);
  ASSERT_EQ(credited.stats[full].recall.intervals.size(), 1u);
  EXPECT_EQ(credited.stats[full].recall.intervals[0].peak, 254);
  EXPECT_EQ(credited.stats[lidar].recall.intervals[0].peak, 203);
  EXPECT_EQ(credited.stats[full].recall.recalled, 1);

  // p0's own swerve supports the mark and the memory's return was p0's: nothing is left on p0's cell.
  const auto own = two_frames(0, true);
  for (const std::size_t v : {full, lidar, comb}) {
    SCOPED_TRACE(names[v].name);
    EXPECT_EQ(count(own, v, CellTruth::Person, 0), 1);
    ASSERT_EQ(own.stats[v].recall.intervals.size(), 1u);
    EXPECT_EQ(own.stats[v].recall.intervals[0].peak, 0);
    EXPECT_EQ(own.stats[v].recall.recalled, 0);
    // Free cells are untouched: 6 hidden free cells in frame 1, 6 in frame 0 (p0's cell known then).
    EXPECT_EQ(count(own, v, CellTruth::Free, 0), count(credited, v, CellTruth::Free, 0));
  }
  // Each source alone: combined keeps the other's score.
  const auto mark_own = two_frames(0, false);
  EXPECT_EQ(count(mark_own, full, CellTruth::Person, 0), 1);
  EXPECT_EQ(count(mark_own, lidar, CellTruth::Person, 203), 1);
  EXPECT_EQ(count(mark_own, comb, CellTruth::Person, 203), 1);
  const auto trail_own = two_frames(1, true);
  EXPECT_EQ(count(trail_own, full, CellTruth::Person, 254), 1);
  EXPECT_EQ(count(trail_own, lidar, CellTruth::Person, 0), 1);
  EXPECT_EQ(count(trail_own, comb, CellTruth::Person, 254), 1);
}

TEST(EvalOwnEvidence, ACombinedVariantsCombineSeesEachSourcesOwnExcludedScores) {
  // Variant::combine replaces the per-cell max (crowdsight-diag-combine pairs the two scores with it): it is
  // handed the same own-excluded scores as the max, so "take the first" scores as full and "take the
  // second" as lidar_only, in every case of the test above.
  const std::size_t full = 0, lidar = 2, comb = 3;
  auto variants = eval::make_variants({}, false);
  ASSERT_EQ(variants[comb].name, "combined");
  eval::Variant first = variants[comb], second = variants[comb];
  first.name = "first";
  first.combine = [](std::span<const std::uint8_t> a, std::span<const std::uint8_t>,
                     std::vector<std::uint8_t>& out) { out.assign(a.begin(), a.end()); };
  second.name = "second";
  second.combine = [](std::span<const std::uint8_t>, std::span<const std::uint8_t> b,
                      std::vector<std::uint8_t>& out) { out.assign(b.begin(), b.end()); };
  const std::size_t n = variants.size();
  for (const int supporter : {0, 1})
    for (const bool label_hits : {false, true}) {
      SCOPED_TRACE(testing::Message() << "supporter " << supporter << ", labelled " << label_hits);
      const auto r = two_frames(supporter, label_hits, {first, second});
      ASSERT_EQ(r.stats.size(), n + 2);
      EXPECT_TRUE(r.stats[n].occupancy == r.stats[full].occupancy);
      EXPECT_TRUE(r.stats[n + 1].occupancy == r.stats[lidar].occupancy);
      if (supporter == 1 && !label_hits) {  // 254 against 203 on p0's cell: the two can be told apart
        EXPECT_FALSE(r.stats[n].occupancy == r.stats[n + 1].occupancy);
      }
    }
}
