// The ceiling of people-as-sensors (eval/README.md section 10, `reaction_oracle`): hand-built frames.
#include <crowdsight/eval/batch.hpp>
#include <crowdsight/eval/reaction_oracle.hpp>

#include "eval_test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

using namespace crowdsight;

namespace {

using eval::test::circle;

sim::PersonState person(int id, double x, double y, int to_obstacle = -1, int to_person = -1) {
  sim::PersonState p;
  p.id = id;
  p.position = {x, y};
  p.reacting = to_obstacle >= 0 || to_person >= 0;
  p.reacting_to_obstacle = to_obstacle;
  p.reacting_to_person = to_person;
  return p;
}

// 0.1 m cells over [0, 4] x [-1, 1]: cell centres at 0.05 + 0.1 k.
predictor::CostmapDef window() {
  predictor::CostmapDef w;
  w.resolution = 0.1;
  w.width = 40;
  w.height = 20;
  w.origin_x = 0.0;
  w.origin_y = -1.0;
  return w;
}

int marked(const std::vector<std::uint8_t>& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), std::uint8_t{254}));
}

std::vector<std::uint64_t> ids(const std::vector<predictor::Prediction>& ps) {
  std::vector<std::uint64_t> v;
  for (const auto& p : ps) v.push_back(p.id);
  return v;
}

// o0 (r 0.12 at a cell centre: that cell and its 4 neighbours, 0.1 m away, are inside: 5 cells), o1 (the
// same), o2 a boundary wall (not scored). p0 tracked; p1, p2 hidden. person_radius 0.15: a person at a cell
// centre covers it, its 4 neighbours (0.1 m) and 4 diagonals (0.141 m): 9 cells.
struct World {
  std::vector<sim::Obstacle> obstacles{circle(0, 1.05, 0.05, 0.12), circle(1, 3.05, 0.05, 0.12),
                                       circle(2, 2.05, -0.55, 0.12, true)};
  eval::EvalDef def;
  World() { def.person_radius = 0.15; }
  // t = 0: p0 (tracked) swerves from o0, p2 (hidden) from o1. t = 0.5: p0 swerves from the wall o2 and from
  // p1. t = 1.4: nobody swerves, p1 has moved 0.2 m. t = 1.5: the same.
  std::vector<sim::Frame> frames() const {
    std::vector<sim::Frame> f(4);
    const double times[] = {0.0, 0.5, 1.4, 1.5};
    for (std::size_t k = 0; k < f.size(); ++k) {
      f[k].index = static_cast<std::int64_t>(k);
      f[k].time = times[k];
      f[k].person_visible = {true, false, false};
      f[k].obstacle_seen = {false, false, false};
      const double p1x = k >= 2 ? 2.25 : 2.05;
      f[k].people = {person(0, 0.55, 0.05), person(1, p1x, 0.55), person(2, 3.55, 0.05)};
    }
    f[0].people[0] = person(0, 0.55, 0.05, 0);
    f[0].people[2] = person(2, 3.55, 0.05, 1);
    f[1].people[0] = person(0, 0.55, 0.05, 2, 1);
    return f;
  }
};

}  // namespace

TEST(EvalReactionOracle, RevealsWhatTrackedPeopleSwerveFromAndRemembersStaticObstacles) {
  const World w;
  eval::ReactionOracle oracle(w.obstacles, w.def, {.window_s = 1.0});
  std::vector<std::uint8_t> s;
  const auto f = w.frames();
  // t = 0: o0 (group 0 -> id 1); o1's swerver is not tracked: nothing.
  auto p = oracle.update(f[0]);
  EXPECT_EQ(ids(p), (std::vector<std::uint64_t>{1}));
  EXPECT_EQ(p[0].mean, Eigen::Vector2d(1.05, 0.05));
  EXPECT_EQ(p[0].supporting_tracks, std::vector<int>{0});
  EXPECT_EQ(p[0].cost, 1.0);
  oracle.scores(window(), f[0], s);
  EXPECT_EQ(marked(s), 5);
  EXPECT_EQ(s[10 * 40 + 10], 254);  // o0's own cell (1.05, 0.05)
  // t = 0.5: the wall is no scored entity; p1 (person 1 -> id 2 * 1 + 2 = 4) joins: 5 + 9 cells.
  p = oracle.update(f[1]);
  EXPECT_EQ(ids(p), (std::vector<std::uint64_t>{1, 4}));
  oracle.scores(window(), f[1], s);
  EXPECT_EQ(marked(s), 14);
  // t = 1.4: p1's reaction is 0.9 s old (< 1 s): drawn where p1 is now.
  p = oracle.update(f[2]);
  ASSERT_EQ(ids(p), (std::vector<std::uint64_t>{1, 4}));
  EXPECT_EQ(p[1].mean, Eigen::Vector2d(2.25, 0.55));
  oracle.scores(window(), f[2], s);
  EXPECT_EQ(marked(s), 14);
  EXPECT_EQ(s[15 * 40 + 22], 254);  // p1's cell now
  EXPECT_EQ(s[15 * 40 + 19], 0);    // p1's cell at t = 0.5, 0.2 m behind: outside the 0.15 m disc now
  // t = 1.5: 1 s since the swerve round p1: forgotten; o0 stays (static, remembered since t = 0).
  p = oracle.update(f[3]);
  ASSERT_EQ(ids(p), (std::vector<std::uint64_t>{1}));
  EXPECT_EQ(p[0].first_seen, 0.0);
  oracle.scores(window(), f[3], s);
  EXPECT_EQ(marked(s), 5);
}

TEST(EvalReactionOracle, WindowMemoryForgetsStaticObstaclesLikePeople) {
  const World w;
  eval::ReactionOracle oracle(w.obstacles, w.def,
                              {.window_s = 1.0, .memory = eval::ReactionOracle::Memory::Window});
  std::vector<std::uint8_t> s;
  const auto f = w.frames();
  EXPECT_EQ(ids(oracle.update(f[0])), (std::vector<std::uint64_t>{1}));
  EXPECT_EQ(ids(oracle.update(f[1])), (std::vector<std::uint64_t>{1, 4}));
  EXPECT_EQ(ids(oracle.update(f[2])), (std::vector<std::uint64_t>{4}));  // o0's swerve is 1.4 s old
  oracle.scores(window(), f[2], s);
  EXPECT_EQ(marked(s), 9);
  EXPECT_TRUE(oracle.update(f[3]).empty());
  oracle.scores(window(), f[3], s);
  EXPECT_EQ(marked(s), 0);
}

TEST(EvalReactionOracle, WindowMemoryCanHoldStaticObstaclesLongerThanPeople) {
  // static_hold_s 2 s (crowdsight-diag-ceiling: the predictor's retention): o0's swerve at t = 0 holds it to
  // t < 2, p1 still goes 1 s after the swerve round them.
  const World w;
  eval::ReactionOracle oracle(
      w.obstacles, w.def,
      {.window_s = 1.0, .memory = eval::ReactionOracle::Memory::Window, .static_hold_s = 2.0});
  const auto f = w.frames();
  EXPECT_EQ(ids(oracle.update(f[0])), (std::vector<std::uint64_t>{1}));
  EXPECT_EQ(ids(oracle.update(f[1])), (std::vector<std::uint64_t>{1, 4}));
  EXPECT_EQ(ids(oracle.update(f[2])), (std::vector<std::uint64_t>{1, 4}));
  EXPECT_EQ(ids(oracle.update(f[3])), (std::vector<std::uint64_t>{1}));
  sim::Frame later = f[3];
  later.time = 2.0;
  EXPECT_TRUE(oracle.update(later).empty());
}

TEST(EvalReactionOracle, OnlyTheGivenWitnessesCount) {
  // The filter of crowdsight-diag-ceiling: p0's swerves do not count when p0 is not a witness.
  // p2 is a witness but not tracked: still nothing.
  const World w;
  const auto f = w.frames();
  eval::ReactionOracle without(w.obstacles, w.def, {.window_s = 1.0});
  const std::vector<char> not_p0{0, 1, 1};
  EXPECT_TRUE(without.update(f[0], not_p0).empty());
  EXPECT_TRUE(without.update(f[1], not_p0).empty());
  eval::ReactionOracle with(w.obstacles, w.def, {.window_s = 1.0});
  const std::vector<char> p0_only{1};  // shorter than the people: the others are no witnesses
  EXPECT_EQ(ids(with.update(f[0], p0_only)), (std::vector<std::uint64_t>{1}));
  EXPECT_EQ(ids(with.update(f[1], p0_only)), (std::vector<std::uint64_t>{1, 4}));
}

TEST(EvalReactionOracle, BatchVariantsScoreItsCellsAndRecallEveryEligibleInterval) {
  // The same frames through the batch's evaluator: every hidden cell the oracle marks is a positive (its
  // false-alarm area is 0), and it recalls both eligible intervals (o0 never seen, p1 hidden).
  const World w;
  eval::EvalDef def = w.def;
  def.max_range = 4.0;
  sim::Scenario sc;
  const auto variants = eval::make_variants({}, false);
  ASSERT_GE(variants.size(), 2u);
  const std::size_t remember = variants.size() - 2, window_only = variants.size() - 1;
  ASSERT_EQ(variants[remember].name, "reaction_oracle");
  ASSERT_EQ(variants[window_only].name, "reaction_oracle_window");
  eval::SeedEvaluator ev(sc, w.obstacles, variants, def, 0);
  for (auto f : w.frames()) {
    f.robot = {0.05, 0.05, 0.0};
    f.lidar.scan.angle_min = 0.0;
    f.lidar.scan.angle_increment = 2 * 3.14159265358979323846 / 360;
    f.lidar.scan.range_max = 4.0;
    f.lidar.scan.ranges.assign(360,
                               0.3f);  // a wall of returns 0.3 m round the robot: everything beyond hidden
    ev.add_frame(f);
  }
  const auto r = ev.finish();
  for (std::size_t v : {remember, window_only}) {
    const auto& occ = r.stats[v].occupancy;
    std::int64_t free_marked = 0, positive_marked = 0;
    for (const auto& band : occ.n) {
      free_marked += band[static_cast<std::size_t>(eval::CellTruth::Free)][254];
      positive_marked += band[static_cast<std::size_t>(eval::CellTruth::Static)][254] +
                         band[static_cast<std::size_t>(eval::CellTruth::Person)][254];
    }
    EXPECT_EQ(free_marked, 0) << r.variants[v];
    // p1's 9 cells at t = 0.5 and 1.4; o0's 5 cells at all 4 frames (remembered) or at t = 0 and 0.5 only.
    EXPECT_EQ(positive_marked, v == remember ? 5 * 4 + 9 * 2 : 5 * 2 + 9 * 2) << r.variants[v];
    EXPECT_EQ(r.stats[v].recall.eligible, 2) << r.variants[v];
    EXPECT_EQ(r.stats[v].recall.recalled, 2) << r.variants[v];
  }
}

TEST(EvalReactionOracle, ContactRadiusDrawsOnlyThePartNearTheWitness) {
  // A 2.1 x 0.3 m box (63 cell centres inside); p0 swerves from it at (1.55, 0.75), later at (2.55, 0.75).
  // The obstacle cell nearest to p0 is (1.55, 0.15); within 0.25 m of it and inside: 5 + 5 + 3 cells (rows
  // y = 0.15, 0.05, -0.05). The second contact adds 13 more; drawn whole, all 63.
  sim::Obstacle box;
  box.shape.type = sim::ShapeType::Box;
  box.shape.center = {2.05, 0.05};
  box.shape.half_extents = {1.05, 0.15};
  box.bound_center = box.shape.center;
  box.bound_radius = std::hypot(1.05, 0.15);
  const std::vector<sim::Obstacle> obstacles{box};
  eval::EvalDef def;
  auto frame = [](double t, double x) {
    sim::Frame f;
    f.time = t;
    f.people = {person(0, x, 0.75, 0)};
    f.person_visible = {true};
    f.obstacle_seen = {false};
    return f;
  };
  eval::ReactionOracle near(obstacles, def, {.window_s = 1.0, .contact_radius_m = 0.25});
  eval::ReactionOracle whole(obstacles, def, {.window_s = 1.0});
  std::vector<std::uint8_t> s;
  for (auto* o : {&near, &whole}) o->update(frame(0.0, 1.55));
  near.scores(window(), frame(0.0, 1.55), s);
  EXPECT_EQ(marked(s), 13);
  EXPECT_EQ(s[11 * 40 + 15], 254);  // the contact cell (1.55, 0.15)
  EXPECT_EQ(s[11 * 40 + 18], 0);    // (1.85, 0.15): inside, 0.3 m from the contact
  whole.scores(window(), frame(0.0, 1.55), s);
  EXPECT_EQ(marked(s), 63);
  near.update(frame(0.1, 2.55));
  near.scores(window(), frame(0.1, 2.55), s);
  EXPECT_EQ(marked(s), 26);
}

TEST(EvalReactionOracle, DisplacementTranslatesEveryPictureByAFixedOffsetPerEntity) {
  // crowdsight-diag-ceiling's "displaced" rows: the same oracle, each entity drawn displacement_m away in a
  // direction fixed per entity id (the golden angle apart: never the same for two consecutive ids).
  for (std::uint64_t id = 1; id <= 8; ++id) {
    const Eigen::Vector2d a = eval::ReactionOracle::offset(id, 0.5),
                          b = eval::ReactionOracle::offset(id + 1, 0.5);
    EXPECT_NEAR(a.norm(), 0.5, 1e-12) << id;
    EXPECT_NEAR(std::acos(a.dot(b) / 0.25), 2.399963229728653, 1e-9) << id;  // pi (3 - sqrt 5)
  }
  EXPECT_EQ(eval::ReactionOracle::offset(3, 0.0), Eigen::Vector2d::Zero());
  const World w;
  const auto f = w.frames();
  eval::ReactionOracle exact(w.obstacles, w.def, {.window_s = 1.0});
  eval::ReactionOracle moved(w.obstacles, w.def, {.window_s = 1.0, .displacement_m = 0.5});
  exact.update(f[0]);
  moved.update(f[0]);
  const auto e = exact.update(f[1]);
  const auto m = moved.update(f[1]);  // o0 (id 1) and p1 (id 4)
  ASSERT_EQ(ids(m), (std::vector<std::uint64_t>{1, 4}));
  for (std::size_t k = 0; k < m.size(); ++k)
    EXPECT_LT((m[k].mean - e[k].mean - eval::ReactionOracle::offset(m[k].id, 0.5)).norm(), 1e-12);
  std::vector<std::uint8_t> se, sm;
  exact.scores(window(), f[1], se);
  moved.scores(window(), f[1], sm);
  ASSERT_EQ(marked(se), 14);
  const Eigen::Vector2d o0 = Eigen::Vector2d(1.05, 0.05) + eval::ReactionOracle::offset(1, 0.5);
  const Eigen::Vector2d p1 = Eigen::Vector2d(2.05, 0.55) + eval::ReactionOracle::offset(4, 0.5);
  int n = 0;
  for (int r = 0; r < 20; ++r)
    for (int q = 0; q < 40; ++q) {
      const std::size_t i = static_cast<std::size_t>(r * 40 + q);
      if (sm[i] != 254) continue;
      ++n;
      EXPECT_NE(se[i], 254) << q << " " << r;  // 0.5 m is more than either entity's diameter
      const Eigen::Vector2d c(0.05 + 0.1 * q, -0.95 + 0.1 * r);
      EXPECT_TRUE((c - o0).norm() <= 0.12 + 1e-9 || (c - p1).norm() <= 0.15 + 1e-9) << q << " " << r;
    }
  EXPECT_GE(n, 2);  // a disc of radius >= 0.1 / sqrt 2 covers a cell centre of a 0.1 m grid wherever it is
}

TEST(EvalReactionOracle, RingPosteriorScoresEachCellByTheShareOfDirectionsThatCoverIt) {
  // A reader that knows its error is 0.5 m but not its direction (ring_directions 4: +x, +y, -x, -y).
  // p1 (id 4, at the cell centre (2.05, 0.55), radius 0.15) is drawn displaced by offset(4, 0.5) =
  // 0.5 (cos 3.3166, sin 3.3166) = (-0.4923, -0.0873); of the 4 translations offset - 0.5 u_k only
  // k = 2 (u = -x) brings the picture back within 0.15 m of p1 (it is (0.0077, -0.0873) away): p1's own
  // cell scores round(254 / 4) = 64. o0's pictures stay > 0.8 m from it.
  const World w;
  const auto f = w.frames();
  eval::ReactionOracle ring(w.obstacles, w.def,
                            {.window_s = 1.0, .displacement_m = 0.5, .ring_directions = 4});
  ring.update(f[0]);
  ring.update(f[1]);
  std::vector<std::uint8_t> s;
  ring.scores(window(), f[1], s);
  EXPECT_EQ(s[15 * 40 + 20], 64);
  for (const std::uint8_t v : s) EXPECT_TRUE(v == 0 || v == 64 || v == 127 || v == 191 || v == 254) << int(v);
  // Without the ring (ring_directions 0) the same displacement draws the crisp picture only: p1's cell is
  // 0.5 m from it.
  eval::ReactionOracle crisp(w.obstacles, w.def, {.window_s = 1.0, .displacement_m = 0.5});
  crisp.update(f[0]);
  crisp.update(f[1]);
  crisp.scores(window(), f[1], s);
  EXPECT_EQ(s[15 * 40 + 20], 0);
}
